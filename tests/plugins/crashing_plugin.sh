#!/usr/bin/env bash
# A plugin whose filter_reset writes through NULL takes nothing down: `locomod plugins` names it
# with its file and signal and lists the shipped ones, `plugins --strict` fails, `train` of a
# shipped behaviour works and `train` of the broken one quotes its load error.
# Usage: crashing_plugin.sh LOCOMOD FIXTURE_DIR
set -euo pipefail
locomod=$1 fixtures=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export LOCOMOD_PLUGIN_PATH="$fixtures/crashing"
fail() { echo "$1"; cat "${2:-/dev/null}"; exit 1; }

"$locomod" plugins > "$tmp/list.txt" 2> "$tmp/list.err" || fail "plugins exited non-zero" "$tmp/list.err"
grep -q "^obstacle (primitive)" "$tmp/list.txt" || fail "obstacle not listed" "$tmp/list.txt"
grep -q "^base (base)" "$tmp/list.txt" || fail "base not listed" "$tmp/list.txt"
grep -q "plugin not loaded: .*fixture_crash/manifest.json: code: .* crashed with SIGSEGV .* in .*/libfixture_crash.so" \
  "$tmp/list.err" || fail "no crash diagnostic" "$tmp/list.err"

if "$locomod" plugins --strict > /dev/null 2> "$tmp/strict.err"; then fail "plugins --strict exited 0"; fi
grep -q "1 behaviour folder did not load (--strict)" "$tmp/strict.err" || fail "no --strict message" "$tmp/strict.err"

echo '{"behaviour": "posture", "iterations": 1, "rollouts": 2, "rollout_seconds": 1, "seed": 1}' > "$tmp/ok.json"
"$locomod" train "$tmp/ok.json" --out "$tmp/ok" --quiet 2> "$tmp/ok.err" || fail "train of posture failed" "$tmp/ok.err"
grep -q '"behaviour": "posture"' "$tmp/ok/best_mean.json"

echo '{"behaviour": "fixture_crash", "iterations": 1, "rollouts": 2}' > "$tmp/bad.json"
if "$locomod" train "$tmp/bad.json" --out "$tmp/bad" 2> "$tmp/bad.err"; then fail "train of the crashing plugin passed"; fi
grep -q "behaviour 'fixture_crash' did not load: .*crashed with SIGSEGV" "$tmp/bad.err" ||
  fail "train did not quote the load error" "$tmp/bad.err"
echo "crashing plugin: reported, skipped, --strict failed, the others trained"
