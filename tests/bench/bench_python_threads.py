#!/usr/bin/env python3
"""Rollouts from two Python threads against one (docs/python.md): the GIL is released while a
rollout runs, so two threads on two cores should reach close to twice the rollouts per second.
Usage: PYTHONPATH=build/python bench_python_threads.py [ROLLOUTS]  (run from the repository root)."""
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import locomod

n = int(sys.argv[1]) if len(sys.argv) > 1 else 8


def one(seed):
    return locomod.rollout("weights/morf/base.json", "base", seconds=6, seed=seed)["distance_m"]


def rate(threads):
    start = time.perf_counter()
    with ThreadPoolExecutor(threads) as pool:
        distances = list(pool.map(one, range(n)))
    return n / (time.perf_counter() - start), distances


one(0)  # loads the robot and the plugins once
single, d1 = rate(1)
double, d2 = rate(2)
assert d1 == d2, "the same seeds gave other distances on two threads"
print(f"python rollouts: 1 thread {single:.2f}/s, 2 threads {double:.2f}/s, ratio {double / single:.2f}x "
      f"({n} rollouts of 6 s each)")
