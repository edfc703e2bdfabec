#!/usr/bin/env bash
# Benchmark, not a test: the simulator's speed before and after a change, which must not change
# results. First checks that both binaries give byte-identical rollouts and training weights
# (sim_outputs_identical.sh); then runs them alternately, ROUNDS times each, on the same machine:
#   - `locomod bench --threads 1`: MORF walking on flat ground in 6 s rollouts, physics steps per
#     wall second and per CPU second (CPU time is robust to other processes on the cores);
#   - a short training job (jobs/morf/obstacle.json, 4 iterations x 8 rollouts of 14 s): CPU
#     seconds, the cost per rollout a campaign pays.
# With --campaign it also times the whole MORF campaign once per binary (about 20 min each on 2
# cores). BEFORE and AFTER are locomod binaries or git revisions (built with ccache into
# build-rev-REV/ beside this tree). Both read robots, scenes and weights from this tree.
#
#   tests/bench/bench_sim_speed.sh [BEFORE] [AFTER] [ROUNDS] [--campaign]
#       (defaults: b34ab3e, the last commit without the speed work (db3a65d + tilt_max_deg); build/locomod; 5)
set -euo pipefail
home=$(cd "$(dirname "$0")/../.." && pwd)
before=${1:-b34ab3e}
after=${2:-$home/build/locomod}
rounds=${3:-5}
campaign=${4:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

binary() {  # a locomod binary, or a revision built into build-rev-REV/
  if [ -x "$1" ] && [ -f "$1" ]; then
    realpath "$1"
    return
  fi
  local rev src
  rev=$(git -C "$home" rev-parse --short "$1")
  src=$home/build-rev-$rev
  if [ ! -x "$src/build/locomod" ]; then
    mkdir -p "$src"
    git -C "$home" archive "$rev" | tar -x -C "$src"
    cmake -S "$src" -B "$src/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
      -DCMAKE_C_COMPILER_LAUNCHER=ccache -DBUILD_TESTING=OFF > "$tmp/build.log" 2>&1 &&
    cmake --build "$src/build" -j 2 --target locomod locomod_plugins > "$tmp/build.log" 2>&1 ||
      { cat "$tmp/build.log" >&2; exit 1; }
  fi
  echo "$src/build/locomod"
}
before=$(binary "$before")
after=$(binary "$after")
export LOCOMOD_HOME=$home
cd "$home"

echo "before: $before"
echo "after:  $after"
"$home/tests/bench/sim_outputs_identical.sh" "$before" "$after" ||
  { echo "outputs differ: not timing two different simulations"; exit 1; }

cat > "$tmp/job.json" <<'EOF'
{"name": "obstacle", "behaviour": "obstacle", "base": "weights/morf/base.json", "seed": 1,
 "iterations": 4, "rollouts": 8}
EOF
cpu_of() {  # command... -> user + system seconds
  /usr/bin/time -f '%U %S' -o "$tmp/time" "$@" > /dev/null 2> "$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
  awk '{print $1 + $2}' "$tmp/time"
}
for round in $(seq "$rounds"); do
  for which in before after; do
    bin=${!which}
    "$bin" bench --threads 1 --seconds 60 --json > "$tmp/bench.json"
    python3 - "$tmp/bench.json" "$which" >> "$tmp/bench.txt" <<'EOF'
import json, sys
b = json.load(open(sys.argv[1]))
print(sys.argv[2], b["physics_steps_per_s"], b["sim_s_per_cpu_s_single"] * b["physics_rate_hz"])
EOF
    echo "$which $(cpu_of "$bin" train "$tmp/job.json" --out "$tmp/train-$which" --workers 1 --quiet)" >> "$tmp/train.txt"
  done
  echo "round $round of $rounds done (load average $(cut -d' ' -f1 /proc/loadavg))"
done
if [ "$campaign" = --campaign ]; then
  for which in before after; do
    /usr/bin/time -f '%e %U %S' -o "$tmp/time" "${!which}" campaign jobs/morf/campaign.json \
      --out "$tmp/campaign-$which" > /dev/null 2>&1
    echo "$which $(cat "$tmp/time")" >> "$tmp/campaign.txt"
  done
fi

python3 - "$tmp" <<'EOF'
import os, statistics as st, sys
tmp = sys.argv[1]
def table(name):
    rows = [line.split() for line in open(os.path.join(tmp, name))]
    return {w: [[float(x) for x in r[1:]] for r in rows if r[0] == w] for w in ("before", "after")}
def med(rows, i):
    return st.median(r[i] for r in rows)
b = table("bench.txt")
t = table("train.txt")
# Paired ratios (round by round) say how steady the machine was; the ratio of medians is the result.
pairs = [a[1] / x[1] for x, a in zip(b["before"], b["after"])]
print("MORF flat ground, 1 thread, %d alternating rounds of 60 simulated s per binary:" % len(pairs))
for w in ("before", "after"):
    print("  %-6s physics steps/s %6.0f wall, %6.0f per CPU s (medians)" % (w, med(b[w], 0), med(b[w], 1)))
print("  after/before per CPU s: %.3fx (rounds: %s)" % (med(b["after"], 1) / med(b["before"], 1),
                                                         " ".join("%.3f" % p for p in pairs)))
tb, ta = med(t["before"], 0), med(t["after"], 0)
print("short training job (obstacle, 4 x 8 rollouts of 14 s): %.2f CPU s before, %.2f after: %.3fx"
      % (tb, ta, tb / ta))
if os.path.exists(os.path.join(tmp, "campaign.txt")):
    c = table("campaign.txt")
    (bw, bu, bs), (aw, au, asys) = c["before"][0], c["after"][0]
    print("MORF campaign: %.0f s wall / %.0f CPU s before, %.0f s / %.0f CPU s after: %.3fx per CPU s"
          % (bw, bu + bs, aw, au + asys, (bu + bs) / (au + asys)))
EOF
