#!/usr/bin/env bash
# Benchmark, not a test: the whole MORF campaign (jobs/morf/campaign.json) run by `locomod
# campaign`, against the same jobs run one after another by `locomod train` (what the script
# scripts/train-weights.sh did before campaigns replaced it), on the same machine in the same run. Both must reproduce every
# committed set bit for bit; the campaign should keep every core busy between jobs (>= 95 % of
# the sequential rate) and be faster in wall time where jobs are independent.
#
#   tests/bench/bench_campaign.sh [LOCOMOD] [CAMPAIGN]
set -euo pipefail
home=$(cd "$(dirname "$0")/../.." && pwd)
locomod=${1:-$home/build/locomod}
campaign=${2:-$home/jobs/morf/campaign.json}
robot_dir=$(dirname "$campaign")
weights="$home/weights/$(basename "$robot_dir")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$home"

# The campaign's job steps in file order (an order in which each follows the steps it needs) and
# the job file of each.
steps=$(python3 -c '
import json, sys
for s in json.load(open(sys.argv[1]))["steps"]:
    if "job" in s: print(s["id"], s["job"])' "$campaign")

timed() {  # timed NAME COMMAND...: wall, user and sys seconds into $tmp/NAME.time
  local name=$1; shift
  /usr/bin/time -f '%e %U %S' -o "$tmp/$name.time" "$@"
}

echo "bench_campaign: sequential, one locomod train after another" >&2
sequential() {
  while read -r id job; do
    "$locomod" train "$robot_dir/$job" --out "$tmp/sequential/$id" --quiet 2>/dev/null
  done <<< "$steps"
}
export -f sequential; export locomod robot_dir tmp steps
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
timed sequential bash -c sequential
echo "bench_campaign: locomod campaign" >&2
timed campaign "$locomod" campaign "$campaign" --out "$tmp/campaign" --quiet 2>"$tmp/campaign.log"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

# What was simulated: iterations x rollouts x rollout seconds of every job (rollouts that end early
# make it an upper bound, the same one for both runs).
simulated=$(python3 -c '
import json, sys
print(sum(j["iterations"] * j["rollouts"] * j["rollout_seconds"]
          for j in (json.load(open(f)) for f in sys.argv[1:])))' "$tmp"/campaign/*/job.json)

same=0 differ=0
while read -r id job; do
  for run in sequential campaign; do
    if cmp -s "$tmp/$run/$id/best_mean.json" "$weights/$id.json"; then same=$((same + 1))
    else differ=$((differ + 1)); echo "  $run $id: differs from $weights/$id.json" >&2; fi
  done
done <<< "$steps"

read -r sw su ss < "$tmp/sequential.time"
read -r cw cu cs < "$tmp/campaign.time"
cores=$(nproc)
awk -v sw="$sw" -v su="$su" -v ss="$ss" -v cw="$cw" -v cu="$cu" -v cs="$cs" -v sim="$simulated" -v cores="$cores" \
    -v same="$same" -v differ="$differ" -v lb="$load_before" -v la="$load_after" 'BEGIN {
  printf "MORF campaign, %g simulated s of rollouts, %d cores\n", sim, cores
  printf "  sequential train: %7.1f s wall, %6.1f simulated s per wall s, cores busy %3.0f %%\n", sw, sim / sw, 100 * (su + ss) / (sw * cores)
  printf "  locomod campaign: %7.1f s wall, %6.1f simulated s per wall s, cores busy %3.0f %%\n", cw, sim / cw, 100 * (cu + cs) / (cw * cores)
  printf "  campaign / sequential rate: %.3f (goal >= 0.95), wall time saved %.1f s (%.1f %%)\n", sw / cw, sw - cw, 100 * (sw - cw) / sw
  printf "  weight sets identical to the committed ones: %d of %d\n", same, same + differ
  printf "  load average before %s, after %s\n", lb, la
}'
[ "$differ" -eq 0 ]
