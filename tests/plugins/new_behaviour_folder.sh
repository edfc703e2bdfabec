#!/usr/bin/env bash
# A behaviour folder is a package and needs no edit elsewhere: docs/plugins.md's complete example
# (the fenced block after each "`yaw_hold/FILE`" line: manifest, filter, scene, plan) is written
# into a temporary folder outside the tree, its filter compiled there against nothing but
# core/plugin_api.h, the folder put on LOCOMOD_PLUGIN_PATH and listed with --strict (scene and
# plan found beside the manifest), trained for two iterations, run as a module and evaluated with
# its plan. Then its scene is broken, and `locomod plugins` must name the manifest's field.
# Usage: new_behaviour_folder.sh LOCOMOD SOURCE_DIR C_COMPILER
set -euo pipefail
locomod=$1 src=$2 cc=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
dir="$tmp/yaw_hold"
mkdir "$dir"
doc_file() {
  awk -v marker="\`yaw_hold/$1\`" 'index($0, marker) == 1 && !found { found = 1; next }
    found && !inside && /^```/ { inside = 1; next } inside && /^```/ { exit } inside' "$src/docs/plugins.md"
}
for file in manifest.json yaw_hold.c yaw_field.json yaw_plan.json; do
  doc_file "$file" > "$dir/$file"
  test -s "$dir/$file" || { echo "docs/plugins.md: no block for yaw_hold/$file"; exit 1; }
done
"$cc" -std=c11 -O2 -Wall -Wextra -Werror -shared -fPIC -I "$src/core" "$dir/yaw_hold.c" -o "$dir/libyaw_hold.so"

export LOCOMOD_PLUGIN_PATH="$tmp"
"$locomod" plugins --strict --json > "$tmp/plugins.json"
python3 - "$tmp/plugins.json" "$dir" <<'PY'
import json, sys
listing, folder = json.load(open(sys.argv[1])), sys.argv[2]
assert listing["diagnostics"] == [], listing["diagnostics"]
found = [p for p in listing["plugins"] if p["name"] == "yaw_hold"]
assert found and found[0]["filter"] == "code" and found[0]["library"].endswith("yaw_hold/libyaw_hold.so"), found
assert found[0]["scene"] == folder + "/yaw_field.json", found[0]["scene"]
assert found[0]["plans"] == [folder + "/yaw_plan.json"], found[0]["plans"]
PY

cd "$dir"
echo '{"behaviour": "yaw_hold", "iterations": 2, "rollouts": 4, "seed": 1}' > job.json
"$locomod" train job.json --out run --quiet
grep -q '"behaviour": "yaw_hold"' run/best_mean.json
"$locomod" rollout --scene yaw_field.json --controller "$src/weights/morf/base.json" --module run/best_mean.json \
  --seconds 2 --json > "$tmp/rollout.json"
grep -q '"distance_m"' "$tmp/rollout.json"
"$locomod" eval yaw_plan.json --out "$tmp/eval" --json > "$tmp/eval.json"
python3 - "$tmp/eval/report.json" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
assert report["cases"][0]["scene"] == "yaw_field.json", report["cases"]
assert report["controllers"][0]["modules"] == ["run/best_mean.json"], report["controllers"]
rollouts = report["rollouts"]  # 2 frictions x 3 seeds, each walked
assert len(rollouts) == 6 and all(r["failure"] == "" for r in rollouts), rollouts
PY

sed -i 's/"bodies"/"bodys"/' yaw_field.json
"$locomod" plugins > /dev/null 2> "$tmp/broken.txt"
grep -q "plugin not loaded: $dir/manifest.json: training.scene: .*yaw_field.json.*bodys" "$tmp/broken.txt" ||
  { cat "$tmp/broken.txt"; exit 1; }
if "$locomod" plugins --strict > /dev/null 2>&1; then echo "plugins --strict passed a broken scene"; exit 1; fi
echo "behaviour package yaw_hold: built, listed, trained, run, evaluated and its broken scene reported from $tmp"
