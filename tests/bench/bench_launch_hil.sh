#!/usr/bin/env bash
# roslaunch of the shipped HIL launch file (launch/morf_hil.launch, docs/deploy.md "Launch
# files"): MORF on the primitive course through sim-robot and run as two ROS nodes, on a private
# master roslaunch starts. Prints sim-robot's result: the goal reached, the time, the path.
# Usage: bench_launch_hil.sh LOCOMOD [SEED] [PORT]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
export LOCOMOD="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
seed="${2:-101}" port="${3:-11641}"
out="$(mktemp -d)"
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_PACKAGE_PATH="$root/launch${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
export ROS_LOG_DIR="$out/ros-log"
start=$(date +%s)
roslaunch -p "$port" locomod_launch morf_hil.launch seed:="$seed" out:="$out/sim.json" > "$out/launch.log" 2>&1 || true
python3 - "$out/sim.json" "$(( $(date +%s) - start ))" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"roslaunch morf_hil.launch seed {r['seed']}: {'reached the goal' if r['reached_goal'] else 'did NOT reach the goal'} "
      f"in {r['duration_s']:.2f} s simulated ({sys.argv[2]} s wall), path {r['path']}, failure '{r['failure']}', "
      f"{r['targets_received']} targets received")
sys.exit(0 if r['reached_goal'] else 1)
PY
