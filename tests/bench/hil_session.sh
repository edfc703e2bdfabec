#!/usr/bin/env bash
# One hardware-in-the-loop session: a private roscore on PORT, `locomod sim-robot` in SCENE and
# `locomod run CONTROLLER` against it over ROS, each in its own process. Writes OUT.sim.json (the
# simulated robot's result), OUT.run.json (the runtime's summary) and OUT.log.
# Usage: hil_session.sh LOCOMOD PORT OUT ROBOT SCENE SEED CONTROLLER [sim-robot options...] [-- run options...]
# HIL_SIM_CPU and HIL_RUN_CPU, when set, pin the simulator and the runtime to those cores.
set -euo pipefail
locomod="$1" port="$2" out="$3" robot="$4" scene="$5" seed="$6" controller="$7"
shift 7
sim_args=() run_args=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do sim_args+=("$1"); shift; done
[ $# -gt 0 ] && shift
run_args=("$@")
pin() {  # pin CPU COMMAND...: on that core where asked and taskset is there
  local cpu="$1"
  shift
  if [ -n "$cpu" ] && command -v taskset > /dev/null; then taskset -c "$cpu" "$@"; else "$@"; fi
}
master="http://127.0.0.1:$port"
export ROS_MASTER_URI="$master"
# The roscore is kept only for this session: a killed session leaves no master behind.
: > "$out.log"  # both processes append to it, so neither writes over the other
roscore -p "$port" > "$out.roscore.log" 2>&1 &
core=$!
trap 'kill "$core" 2>/dev/null; wait "$core" 2>/dev/null || true' EXIT
pin "${HIL_SIM_CPU:-}" "$locomod" sim-robot --robot "$robot" --scene "$scene" --seed "$seed" --stop-runtime --ros-master "$master" \
  --out "$out.sim.json" "${sim_args[@]}" > /dev/null 2>> "$out.log" &
sim=$!
pin "${HIL_RUN_CPU:-}" "$locomod" run "$controller" --robot "$robot" --seed "$seed" --ros-master "$master" --quiet --no-keys \
  --summary "$out.run.json" "${run_args[@]}" < /dev/null >> "$out.log" 2>&1
wait "$sim"
