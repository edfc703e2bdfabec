#!/usr/bin/env bash
# The runtime's timing under load (docs/deploy.md, "Timing"): `locomod run
# weights/morf/primitive.json --realtime` at 60 Hz for BENCH_SECONDS (default 600) against
# `locomod sim-robot --realtime` on flat ground (base) over a loopback roscore, the runtime on
# core 1 and the simulator on core 0 (hil_session.sh), with two busy processes (`yes`) beside
# them, one per core. Prints deadline misses, wake-up lateness and compute per step (p50, p99,
# max) and says whether it passes: 0 misses and a max lateness under 5 ms; then probes the
# machine's own wake-up stalls under the same load (wakeup_probe.py at SCHED_FIFO 99).
# Usage: bench_deploy_timing.sh LOCOMOD [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
locomod="$(mktemp -d)/locomod"
cp "$1" "$locomod"
out="${2:-$root/out/bench-deploy-timing}"
seconds="${BENCH_SECONDS:-600}"
mkdir -p "$out"
[ "$(nproc)" -ge 2 ] && export HIL_SIM_CPU=0 HIL_RUN_CPU=1
busy=()
for cpu in 0 1; do
  if command -v taskset > /dev/null; then taskset -c "$cpu" yes > /dev/null & else yes > /dev/null & fi
  busy+=($!)
done
trap 'kill "${busy[@]}" 2>/dev/null || true' EXIT
pin() {  # pin CPU COMMAND...: on that core where asked and taskset is there
  local cpu="$1"
  shift
  if [ -n "$cpu" ] && command -v taskset > /dev/null; then taskset -c "$cpu" "$@"; else "$@"; fi
}
# The simulator runs on past the goal (--run-on) for as long as the runtime does; the operator
# turns the robot round every minute, or in 10 minutes it would walk past the simulator's 50 m
# blow-up bound.
turns=()
for ((t = 60; t < seconds; t += 60)); do turns+=(--at "$t:turn 180"); done
"$here/hil_session.sh" "$locomod" 11621 "$out/timing" morf base 101 "$root/weights/morf/primitive.json" \
  --seconds "$((seconds + 5))" --run-on --realtime "${turns[@]}" -- --seconds "$seconds" --realtime
grep "realtime" "$out/timing.log" || true
# The machine's own stalls, under the same load: a probe at SCHED_FIFO 99 on the runtime's core.
if command -v chrt > /dev/null; then
  pin "${HIL_RUN_CPU:-}" chrt -f 99 python3 "$here/wakeup_probe.py" "${PROBE_SECONDS:-90}" || true
fi
python3 - "$out/timing.run.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"{s['timed_steps']} timed steps at {s['rate_hz']:.0f} Hz with two busy processes: "
      f"{s['deadline_misses']} deadline misses, {s['holds']} holds")
for name in ("lateness", "compute"):
    t = s[name]
    print(f"{name:9} p50 {t['p50_ms']:.3f} ms  p99 {t['p99_ms']:.3f} ms  max {t['max_ms']:.3f} ms")
ok = s['deadline_misses'] == 0 and s['lateness']['max_ms'] < 5
print("PASS" if ok else "FAIL", "(needed: 0 misses, max lateness < 5 ms)")
sys.exit(0 if ok else 1)
PY
