#!/usr/bin/env bash
# Benchmark, not a test: one full base learning run (jobs/morf/base-from-stance.json: 100 iterations x 8
# rollouts x 6 s) timed end to end, the way a user runs it. Issue 4 asks for <= 60 s wall on the
# 2-core machine; the machine is shared, so the load average is printed with the result.
#
#   tests/bench/bench_training.sh [LOCOMOD] [WORKERS]     (WORKERS 0 = one per core)
set -euo pipefail
home=$(cd "$(dirname "$0")/../.." && pwd)
locomod=${1:-$home/build/locomod}
workers=${2:-0}
job=$home/jobs/morf/base-from-stance.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
/usr/bin/time -f '%e %U %S %M' -o "$tmp/time" \
  "$locomod" train "$job" --out "$tmp/run" --workers "$workers" --quiet
read -r wall user sys rss_kb < "$tmp/time"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

# The resolved job says what was simulated: iterations x rollouts x rollout seconds.
simulated=$(awk -F'[:,]' '/"iterations"/ {i = $2} /"rollouts"/ {k = $2} /"rollout_seconds"/ {s = $2}
                          END {print i * k * s}' "$tmp/run/job.json")
final=$(awk -F, 'END {print $3}' "$tmp/run/log.csv")

awk -v wall="$wall" -v user="$user" -v sys="$sys" -v sim="$simulated" -v rss="$rss_kb" \
    -v lb="$load_before" -v la="$load_after" -v final="$final" -v workers="$workers" 'BEGIN {
  printf "base learning run: %g simulated s in %.1f s wall (%s)\n", sim, wall, wall <= 60 ? "<= 60 s" : "OVER 60 s"
  printf "  simulated s per wall s %.0f, per CPU s %.0f (user %.1f s + sys %.1f s), workers %s\n",
         sim / wall, sim / (user + sys), user, sys, workers == 0 ? "one per core" : workers
  printf "  peak RSS %.1f MB, final mean reward %s, load average before %s, after %s\n",
         rss / 1024, final, lb, la
}'
