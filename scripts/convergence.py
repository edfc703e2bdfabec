#!/usr/bin/env python3
"""Iterations to 90 % of the final improvement of the original's stored learning runs.

The measure is core/learning_curve.h's iterations_to_fraction (final = mean of the last 5
values), applied to the mean-reward column of reference/learning-logs/<module>_t<k>.tsv, so that
these numbers compare directly with the summary.json of `locomod train --runs 5`.
The reference data's own summary used a 10-iteration tail (`--tail 10` reproduces it).

    scripts/convergence.py [--tail N] REFERENCE/learning-logs locomotion tilt ...
"""
import csv
import os
import statistics
import sys


def iterations_to_fraction(curve, fraction=0.9, tail=5):
    """Mirror of locomod::iterations_to_fraction; -1 when the curve never improved."""
    if not curve:
        return -1
    tail = max(1, min(tail, len(curve)))
    final = sum(curve[-tail:]) / tail
    improvement = final - curve[0]
    if not improvement > 0:
        return -1
    threshold = curve[0] + fraction * improvement
    return next(i for i, v in enumerate(curve) if v >= threshold)


def mean_reward_curve(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    if not rows or "fitness_arr_avg" not in rows[0]:
        sys.exit(f"{path}: column 'fitness_arr_avg' missing")
    return [float(r["fitness_arr_avg"]) for r in rows]


def main(argv):
    tail = 5
    if len(argv) > 2 and argv[1] == "--tail":
        tail = int(argv[2])
        argv = argv[:1] + argv[3:]
    if len(argv) < 3:
        sys.exit(__doc__)
    folder = argv[1]
    for module in argv[2:]:
        runs = sorted(f for f in os.listdir(folder) if f.startswith(module + "_t") and f.endswith(".tsv"))
        if not runs:
            sys.exit(f"{folder}: no {module}_t*.tsv")
        its = [iterations_to_fraction(mean_reward_curve(os.path.join(folder, r)), 0.9, tail) for r in runs]
        # The same median as locomod's summary.json: the upper middle of the sorted values.
        median = sorted(its)[len(its) // 2]
        print(f"{module}\t{'/'.join(map(str, its))}\tmedian {median}\t"
              f"(mean {statistics.mean(its):.1f}, {len(its)} runs)")


if __name__ == "__main__":
    main(sys.argv)
