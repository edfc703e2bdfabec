#!/usr/bin/env bash
# One hardware-in-the-loop session: a private roscore on PORT, `locomod sim-robot` in SCENE and
# `locomod run CONTROLLER` against it over ROS, each in its own process. Writes OUT.sim.json (the
# simulated robot's result), OUT.run.json (the runtime's summary) and OUT.log.
# Usage: hil_session.sh LOCOMOD PORT OUT ROBOT SCENE SEED CONTROLLER [sim-robot options...] [-- run options...]
set -euo pipefail
locomod="$1" port="$2" out="$3" robot="$4" scene="$5" seed="$6" controller="$7"
shift 7
sim_args=() run_args=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do sim_args+=("$1"); shift; done
[ $# -gt 0 ] && shift
run_args=("$@")
master="http://127.0.0.1:$port"
export ROS_MASTER_URI="$master"
# The roscore is kept only for this session: a killed session leaves no master behind.
roscore -p "$port" > "$out.roscore.log" 2>&1 &
core=$!
trap 'kill "$core" 2>/dev/null; wait "$core" 2>/dev/null || true' EXIT
"$locomod" sim-robot --robot "$robot" --scene "$scene" --seed "$seed" --stop-runtime --ros-master "$master" \
  --out "$out.sim.json" "${sim_args[@]}" > /dev/null 2> "$out.log" &
sim=$!
"$locomod" run "$controller" --robot "$robot" --seed "$seed" --ros-master "$master" --quiet --no-keys \
  --summary "$out.run.json" "${run_args[@]}" < /dev/null >> "$out.log" 2>&1
wait "$sim"
