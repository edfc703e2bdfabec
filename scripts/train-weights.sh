#!/usr/bin/env bash
# Re-learns every committed weight set that this repository alone can re-learn, in dependency
# order: each module on top of weights/morf/base.json (pipe-top, pipe-entry, then pipe;
# wall-hold before wall), and base-from-stance, exactly as weights/morf/*.json were made. Each
# run is `locomod train jobs/morf/<name>.json` (seeds in the job files); its best_mean.json
# becomes weights/morf/<name>.json. weights/morf/base.json itself started from the original
# implementation's published weights, which are not part of this repository: docs/results.md,
# "How the weights were made", gives its job.
# Usage: scripts/train-weights.sh [LOCOMOD] [OUT] [name ...]
set -euo pipefail
cd "$(dirname "$0")/.."
locomod="${1:-build/locomod}"
out="${2:-out/weights}"
shift $(( $# > 2 ? 2 : $# ))
names=("$@")
[ ${#names[@]} -gt 0 ] ||
  names=(base-from-stance obstacle posture direction high low narrow pipe-top pipe-entry pipe wall-hold wall)
for name in "${names[@]}"; do
  echo "train-weights: $name" >&2
  # The wall module is learned in two stages (docs/results-advanced.md, "Wall"): wall-hold starts
  # from the base gait scaled down, so its starting point follows whichever base was just learned;
  # wall continues from wall-hold's weights.
  if [ "$name" = wall-hold ]; then
    python3 scripts/scaled-gait-module.py weights/morf/base.json jobs/morf/wall-initial.json 0.7 wall
  fi
  "$locomod" train "jobs/morf/$name.json" --out "$out/$name" --quiet
  cp "$out/$name/best_mean.json" "weights/morf/$name.json"
done
