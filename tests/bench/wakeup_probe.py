#!/usr/bin/env python3
"""The machine's own wake-up stalls (docs/deploy.md, "Timing"): sleeps to every 1 ms deadline on
CLOCK_MONOTONIC for SECONDS and prints the worst lateness and how many wake-ups were over 5 ms late.
Run it as the runtime runs (`chrt -f 99 taskset -c 1 wakeup_probe.py 90`): a stall it sees at
SCHED_FIFO 99, doing nothing else, is the kernel's or the hypervisor's, not the runtime's."""
import sys
import time

seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 60
worst, late, wakeups = 0.0, 0, 0
start = time.monotonic()
due = start
while time.monotonic() - start < seconds:
    due += 0.001
    wait = due - time.monotonic()
    if wait > 0:
        time.sleep(wait)
    now = time.monotonic()
    wakeups += 1
    worst = max(worst, now - due)
    if now - due > 0.005:
        late += 1
        due = now  # a stall is one late wake-up, not a run of them
print(f"wake-up probe: {wakeups} wake-ups in {seconds:.0f} s, worst lateness {worst * 1e3:.1f} ms, {late} over 5 ms")
