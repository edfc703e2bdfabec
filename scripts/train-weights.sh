#!/usr/bin/env bash
# Re-learns every committed weight set that this repository alone can re-learn, in dependency
# order, exactly as weights/<robot>/*.json were made. A name is ROBOT/JOB: each run is
# `locomod train jobs/ROBOT/JOB.json` (seeds in the job files), and its best_mean.json becomes
# weights/ROBOT/JOB.json. MORF: each module on top of weights/morf/base.json (pipe-top,
# pipe-entry, then pipe; wall-hold before wall), and base-from-stance; weights/morf/base.json
# itself started from the original implementation's published weights, which are not part of
# this repository (docs/results.md, "How the weights were made", gives its job). quad and hexa:
# the base from the neutral stance, then obstacle, posture and direction on it.
# Usage: scripts/train-weights.sh [LOCOMOD] [OUT] [ROBOT/JOB ...]
set -euo pipefail
cd "$(dirname "$0")/.."
locomod="${1:-build/locomod}"
out="${2:-out/weights}"
shift $(( $# > 2 ? 2 : $# ))
names=("$@")
[ ${#names[@]} -gt 0 ] ||
  names=(morf/base-from-stance morf/obstacle morf/posture morf/direction morf/high morf/low morf/narrow
         morf/pipe-top morf/pipe-entry morf/pipe morf/wall-hold morf/wall
         quad/base quad/obstacle quad/posture quad/direction hexa/base hexa/obstacle hexa/posture hexa/direction)
for name in "${names[@]}"; do
  case "$name" in */*) ;; *) name="morf/$name" ;; esac
  echo "train-weights: $name" >&2
  # The wall module is learned in two stages (docs/results-advanced.md, "Wall"): wall-hold starts
  # from the base gait scaled down, so its starting point follows whichever base was just learned;
  # wall continues from wall-hold's weights.
  if [ "$name" = morf/wall-hold ]; then
    python3 scripts/scaled-gait-module.py weights/morf/base.json jobs/morf/wall-initial.json 0.7 wall
  fi
  "$locomod" train "jobs/$name.json" --out "$out/$name" --quiet
  mkdir -p "weights/$(dirname "$name")"
  cp "$out/$name/best_mean.json" "weights/$name.json"
done
