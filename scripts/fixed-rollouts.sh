#!/usr/bin/env bash
# A fixed set of rollouts (MORF in every scene, with and without modules, a module removed online,
# both courses, one recording; quad and hexa with each of their modules), printed as one JSON line
# each. Run it with two builds and diff the outputs to show that a change keeps every committed
# weight set's rollouts byte for byte:
#   scripts/fixed-rollouts.sh OLD/locomod > old.txt; scripts/fixed-rollouts.sh build/locomod > new.txt
#   diff old.txt new.txt
# LOCOMOD_HOME must point at the tree whose robots/, environments/ and weights/ the build reads.
set -euo pipefail
bin=${1:?usage: scripts/fixed-rollouts.sh LOCOMOD_BINARY}
w=weights/morf
rollout() { echo "$*"; "$bin" rollout --json "$@"; }
for scene in base obstacle posture direction high low narrow pipe pipe_crossing pipe_entry pipe_switch wall; do
  rollout --scene "$scene" --controller "$w/base.json" --seed 3
done
for module in obstacle posture direction high low narrow pipe wall; do
  rollout --scene "$module" --controller "$w/base.json" --module "$w/$module.json" --seed 5
done
rollout --scene base --controller "$w/base-from-stance.json" --seed 1
rollout --scene obstacle --controller "$w/base.json" --module "$w/obstacle.json" --module "$w/posture.json" \
  --remove-module obstacle@3 --seed 7
rollout --scene primitive_course --controller "$w/primitive.json" --seconds 30 --stop-at-goal --seed 2
rollout --scene advanced_course --controller "$w/advanced.json" --seconds 40 --stop-at-goal --seed 2
for robot in quad hexa; do
  rollout --robot "$robot" --scene base --controller "weights/$robot/base.json" --seed 3
  for module in obstacle posture direction; do
    rollout --robot "$robot" --scene "$module" --controller "weights/$robot/base.json" \
      --module "weights/$robot/$module.json" --seed 5
  done
done
record=$(mktemp)
"$bin" rollout --scene posture --controller "$w/base.json" --module "$w/posture.json" --seconds 3 --record "$record" >/dev/null
echo "recording sha256 $(sha256sum < "$record" | cut -d' ' -f1)"
rm -f "$record"
