#!/usr/bin/env bash
# The runtime's timing (docs/deploy.md, "Timing"): `locomod run weights/morf/primitive.json
# --realtime` at 60 Hz for 120 s against `locomod sim-robot` in the primitive course over a
# loopback roscore, the runtime on core 1 and the simulator on core 0 (hil_session.sh). Prints
# deadline misses, wake-up lateness and compute per step (p50, p99, max).
# Usage: bench_deploy_timing.sh LOCOMOD [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
locomod="$(mktemp -d)/locomod"
cp "$1" "$locomod"
out="${2:-$root/out/bench-deploy-timing}"
mkdir -p "$out"
[ "$(nproc)" -ge 2 ] && export HIL_SIM_CPU=0 HIL_RUN_CPU=1
"$here/hil_session.sh" "$locomod" 11621 "$out/timing" morf primitive_course 101 "$root/weights/morf/primitive.json" \
  --seconds 125 --run-on -- --seconds 120 --realtime
grep "realtime" "$out/timing.log" || true
python3 - "$out/timing.run.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"{s['steps']} steps at {s['rate_hz']:.0f} Hz: {s['deadline_misses']} deadline misses, {s['holds']} holds")
for name in ("lateness", "compute"):
    t = s[name]
    print(f"{name:9} p50 {t['p50_ms']:.3f} ms  p99 {t['p99_ms']:.3f} ms  max {t['max_ms']:.3f} ms")
PY
