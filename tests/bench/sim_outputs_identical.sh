#!/usr/bin/env bash
# Checks that two locomod binaries simulate bit for bit alike: `rollout --json` and `--record` of
# morf, quad and hexa on flat ground, obstacle, pipe, wall and the advanced course, and the
# weight files and log of short training jobs (one with randomisation), compared byte by byte.
# Both binaries read robots, scenes and weights from this tree (LOCOMOD_HOME), so only their code
# differs. Used by bench_sim_speed.sh before it times anything.
#
#   tests/bench/sim_outputs_identical.sh BEFORE AFTER      (exit 1 and the differing files if not)
set -euo pipefail
before=$(realpath "$1")
after=$(realpath "$2")
home=$(cd "$(dirname "$0")/../.." && pwd)
export LOCOMOD_HOME=${LOCOMOD_HOME:-$home}
cd "$LOCOMOD_HOME"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# robot | scene | controller | seconds | seed | extra options
rollouts=(
  "morf|base|weights/morf/base.json|6|3|"
  "morf|obstacle|weights/morf/primitive.json|14|7|"
  "morf|pipe|weights/morf/advanced.json|12|2|"
  "morf|wall|weights/morf/advanced.json|12|5|"
  "morf|advanced_course|weights/morf/advanced.json|20|1|"
  "morf|posture|weights/morf/primitive.json|6|4|--remove-module posture@3"
  "quad|base|weights/quad/base.json|6|3|"
  "quad|obstacle|weights/quad/base.json|8|1|--module weights/quad/obstacle.json"
  "hexa|base|weights/hexa/base.json|6|3|"
  "hexa|obstacle|weights/hexa/base.json|8|1|--module weights/hexa/obstacle.json"
)
# Short jobs: few iterations, but every path of a training rollout (modules, randomisation).
cat > "$tmp/obstacle.json" <<'EOF'
{"name": "obstacle", "behaviour": "obstacle", "base": "weights/morf/base.json", "seed": 1,
 "iterations": 3, "rollouts": 4}
EOF
cat > "$tmp/quad-base.json" <<'EOF'
{"name": "quad-base", "robot": "quad", "behaviour": "base", "seed": 2, "iterations": 3, "rollouts": 4,
 "rollout_seconds": 4,
 "randomise": {"start_yaw_deg": 10, "friction_scale": [0.8, 1.2], "mass_scale": [0.9, 1.1],
               "com_offset_m": 0.01, "servo_gain_scale": [0.8, 1.2]}}
EOF

run_all() {  # binary, output folder
  local bin=$1 out=$2 i=0
  mkdir -p "$out"
  for spec in "${rollouts[@]}"; do
    IFS='|' read -r robot scene controller seconds seed extra <<< "$spec"
    # shellcheck disable=SC2086  # extra is a list of options
    "$bin" rollout --robot "$robot" --scene "$scene" --controller "$controller" --seconds "$seconds" \
      --seed "$seed" $extra --json --record "$out/record-$i.json" > "$out/rollout-$i.json"
    i=$((i + 1))
  done
  for job in obstacle quad-base; do
    "$bin" train "$tmp/$job.json" --out "$out/train-$job" --workers 2 --quiet > "$tmp/train.log" 2>&1 ||
      { cat "$tmp/train.log"; exit 1; }
  done
}

run_all "$before" "$tmp/before"
run_all "$after" "$tmp/after"
status=0
compared=0
while IFS= read -r -d '' file; do
  rel=${file#"$tmp/before/"}
  case $rel in */job.json | */summary.json) continue ;; esac  # name the output folder and timings
  compared=$((compared + 1))
  cmp -s "$file" "$tmp/after/$rel" || { echo "DIFFERENT: $rel"; status=1; }
done < <(find "$tmp/before" -type f -print0)
echo "compared $compared files of ${#rollouts[@]} rollouts and 2 training jobs: $([ $status = 0 ] && echo identical || echo NOT identical)"
exit $status
