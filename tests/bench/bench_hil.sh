#!/usr/bin/env bash
# Hardware in the loop against in-process evaluation (docs/deploy.md, "Measured"): MORF's primitive
# course on seeds 101-110 with every module, and with the obstacle module disabled online by a
# command at 5 s (before plate 1), each seed once through `locomod sim-robot` + `locomod run` over
# a loopback roscore in real time and once in-process (`locomod rollout`, which is what
# `locomod eval plans/primitive_course.json` runs). The two cases run side by side, each on
# its own roscore. Then a short session of every robot in robots/ with its own weights.
# Usage: bench_hil.sh LOCOMOD [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
# A copy: a rebuild during the run must not change the binary under it.
locomod="$(mktemp -d)/locomod"
cp "$1" "$locomod"
out="${2:-$root/out/bench-hil}"
mkdir -p "$out"
seeds=$(seq 101 110)

case_all() {
  for s in $seeds; do
    "$here/hil_session.sh" "$locomod" 11611 "$out/all-$s" morf primitive_course "$s" \
      "$root/weights/morf/primitive.json" --seconds 90 -- --realtime
  done
}
case_fault() {
  for s in $seeds; do
    "$here/hil_session.sh" "$locomod" 11612 "$out/fault-$s" morf primitive_course "$s" \
      "$root/weights/morf/primitive.json" --seconds 90 --at "5:disable obstacle" -- --realtime
  done
}
start=$(date +%s)
case_all & a=$!
case_fault & f=$!
for s in $seeds; do
  "$locomod" rollout --scene primitive_course --controller "$root/weights/morf/primitive.json" --seconds 90 \
    --stop-at-goal --seed "$s" --json > "$out/all-$s.inproc.json"
  "$locomod" rollout --scene primitive_course --controller "$root/weights/morf/primitive.json" --seconds 90 \
    --stop-at-goal --seed "$s" --remove-module obstacle@5 --json > "$out/fault-$s.inproc.json"
done
wait "$a" "$f"
echo "bench_hil: primitive course, $(( $(date +%s) - start )) s wall"

# Every robot of robots/: the same runtime and simulator, its own weights, 20 s on its base scene.
for robot in "$root"/robots/*.json; do
  name="$(basename "$robot" .json)"
  w="$root/weights/$name"
  modules=()
  for m in obstacle posture direction; do [ -f "$w/$m.json" ] && modules+=(--module "$w/$m.json"); done
  "$here/hil_session.sh" "$locomod" 11613 "$out/robot-$name" "$name" base 101 "$w/base.json" \
    --seconds 20 --run-on -- --realtime "${modules[@]}"
  "$locomod" rollout --robot "$name" --scene base --controller "$w/base.json" "${modules[@]}" --seconds 20 \
    --seed 101 --json > "$out/robot-$name.inproc.json"
done

python3 - "$out" <<'PY'
import json, sys, os
out = sys.argv[1]
def load(p):
    with open(p) as f: return json.load(f)
print("\ncase    seed  in-process            hardware in the loop")
for case in ("all", "fault"):
    ok_in = ok_hil = 0
    for s in range(101, 111):
        i = load(f"{out}/{case}-{s}.inproc.json"); h = load(f"{out}/{case}-{s}.sim.json")
        r = load(f"{out}/{case}-{s}.run.json")
        ok_in += bool(i["reached_goal"]); ok_hil += bool(h["reached_goal"])
        print(f"{case:6} {s:5}  {'goal' if i['reached_goal'] else 'no  '} {i['duration_s']:6.2f} s        "
              f"{'goal' if h['reached_goal'] else 'no  '} {h['duration_s']:6.2f} s  path {h['path']}, "
              f"misses {r['deadline_misses']}, holds {r['holds']}, stale steps {h['steps_without_new_targets']}")
    need = ok_in - 1
    print(f"{case}: in-process {ok_in}/10, hardware in the loop {ok_hil}/10 (needed {need}): "
          f"{'met' if ok_hil >= need else 'NOT MET'}")
print("\nrobot   in-process distance   HIL distance   HIL targets/steps")
for robot in sorted(os.listdir(out)):
    if not (robot.startswith("robot-") and robot.endswith(".sim.json")): continue
    name = robot[len("robot-"):-len(".sim.json")]
    i = load(f"{out}/robot-{name}.inproc.json"); h = load(f"{out}/{robot}")
    print(f"{name:6}  {i['distance_m']:8.3f} m            {h['distance_m']:8.3f} m     "
          f"{h['targets_received']}/{h['steps']}{'  FAILED ' + h['failure'] if h['failure'] else ''}")
PY
