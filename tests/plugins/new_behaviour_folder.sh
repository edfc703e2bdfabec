#!/usr/bin/env bash
# A new behaviour is one folder and needs no edit elsewhere: docs/plugins.md's example (its first
# ```json and ```c blocks) is written into a temporary folder, compiled there against nothing but
# core/plugin_api.h, put on LOCOMOD_PLUGIN_PATH, listed without diagnostics, trained for two
# iterations and run as a module.
# Usage: new_behaviour_folder.sh LOCOMOD SOURCE_DIR C_COMPILER
set -euo pipefail
locomod=$1 src=$2 cc=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/yaw_hold"
block() { awk -v fence="\`\`\`$1" '$0 == fence && !done { inside = 1; next } inside && /^```/ { inside = 0; done = 1 } inside' "$src/docs/plugins.md"; }
block json > "$tmp/yaw_hold/manifest.json"
block c > "$tmp/yaw_hold/yaw_hold.c"
"$cc" -std=c11 -O2 -Wall -Wextra -Werror -shared -fPIC -I "$src/core" "$tmp/yaw_hold/yaw_hold.c" -o "$tmp/yaw_hold/libyaw_hold.so"

export LOCOMOD_PLUGIN_PATH="$tmp"
"$locomod" plugins --json > "$tmp/plugins.json"
python3 - "$tmp/plugins.json" <<'PY'
import json, sys
listing = json.load(open(sys.argv[1]))
assert listing["diagnostics"] == [], listing["diagnostics"]
found = [p for p in listing["plugins"] if p["name"] == "yaw_hold"]
assert found and found[0]["filter"] == "code" and found[0]["library"].endswith("yaw_hold/libyaw_hold.so"), found
PY

echo '{"behaviour": "yaw_hold", "iterations": 2, "rollouts": 4, "seed": 1}' > "$tmp/job.json"
"$locomod" train "$tmp/job.json" --out "$tmp/run" --quiet
grep -q '"behaviour": "yaw_hold"' "$tmp/run/best_mean.json"
"$locomod" rollout --scene base --controller "$src/weights/morf/base.json" --module "$tmp/run/best_mean.json" \
  --seconds 2 --json > "$tmp/rollout.json"
grep -q '"distance_m"' "$tmp/rollout.json"
echo "new behaviour yaw_hold: built, listed, trained and run from $tmp"
