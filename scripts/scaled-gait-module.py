#!/usr/bin/env python3
"""Write a module weight set that scales a base gait's amplitude by (1 - C).

usage: scaled-gait-module.py BASE.json OUT.json C BEHAVIOUR

A module adds W_m . RBF to the base's motor output, so per joint group g (BC, CF, FT: 20 weights
each, core/weight_set.h) W_m = C * (mean_g(W_b) - W_b) gives base + module = mean_g + (1 - C) *
(W_b - mean_g): C = 1 is the base's constant stance, C = 0 the base gait unchanged. Used as the
starting point of a PI^BB module job whose behaviour needs the robot to keep a hold first (wall).
"""
import json
import sys

KERNELS = 20
GROUPS = 3


def scaled_module(base, c):
    weights = base["weights"]
    if len(weights) != KERNELS * GROUPS:
        raise ValueError(f"weights: expected {KERNELS * GROUPS} numbers, found {len(weights)}")
    out = []
    for g in range(GROUPS):
        group = weights[g * KERNELS:(g + 1) * KERNELS]
        mean = sum(group) / KERNELS
        out += [c * (mean - w) for w in group]
    return out


def main(argv):
    if len(argv) != 5:
        sys.exit(__doc__.strip().splitlines()[2])
    base_path, out_path, c_text, behaviour = argv[1:]
    with open(base_path) as f:
        base = json.load(f)
    for key in ("format", "kernels", "encoding", "weights"):
        if key not in base:
            sys.exit(f"{base_path}: missing field '{key}'")
    if base["format"] != "locomod.weights" or base["kernels"] != KERNELS or base["encoding"] != "indirect":
        sys.exit(f"{base_path}: field 'format'/'kernels'/'encoding': need a {KERNELS}-kernel indirect locomod.weights set")
    try:
        c = float(c_text)
    except ValueError:
        sys.exit(f"C: not a number: {c_text}")
    try:
        weights = scaled_module(base, c)
    except ValueError as e:
        sys.exit(f"{base_path}: {e}")
    module = {
        "format": "locomod.weights",
        "version": 1,
        "behaviour": behaviour,
        "robot": base.get("robot", "morf"),
        "kernels": KERNELS,
        "encoding": "indirect",
        "weights": weights,
        "provenance": {
            "job": f"scripts/scaled-gait-module.py {base_path} {out_path} {c_text} {behaviour}",
            "iteration": -1,
            "reward": 0,
            "seed": 0,
            "locomod_version": base.get("provenance", {}).get("locomod_version", "0.1.0"),
        },
    }
    with open(out_path, "w") as f:
        json.dump(module, f, indent=2, sort_keys=True)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv)
