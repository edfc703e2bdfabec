#!/usr/bin/env bash
# The runtime's timing (docs/deploy.md, "Timing"): `locomod run weights/morf/primitive.json` at
# 60 Hz for 120 s against `locomod sim-robot` in the primitive course over a loopback roscore,
# the runtime on core 1 and the simulator on core 0. Prints the summary: deadline misses, wake-up
# lateness and compute per step (p50, p99, max).
# Usage: bench_deploy_timing.sh LOCOMOD [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
locomod="$(mktemp -d)/locomod"
cp "$1" "$locomod"
out="${2:-$root/out/bench-deploy-timing}"
mkdir -p "$out"
pin() { if command -v taskset > /dev/null && [ "$(nproc)" -ge 2 ]; then taskset -c "$1" "${@:2}"; else "${@:2}"; fi; }
export ROS_MASTER_URI="http://127.0.0.1:11621"
roscore -p 11621 > "$out/roscore.log" 2>&1 &
core=$!
trap 'kill "$core" 2>/dev/null; wait "$core" 2>/dev/null || true' EXIT
pin 0 "$locomod" sim-robot --scene primitive_course --seed 101 --seconds 125 --run-on --out "$out/sim.json" \
  > /dev/null 2> "$out/sim.log" &
sim=$!
pin 1 "$locomod" run "$root/weights/morf/primitive.json" --seed 101 --seconds 120 --realtime --quiet --no-keys \
  --summary "$out/run.json" < /dev/null 2> "$out/run.log" | tee "$out/summary.txt"
kill "$sim" 2>/dev/null || true
wait "$sim" 2>/dev/null || true
grep -i "realtime\|SCHED" "$out/run.log" || true
