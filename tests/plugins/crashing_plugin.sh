#!/usr/bin/env bash
# A plugin whose filter_reset writes through NULL takes nothing down: `locomod plugins` names it
# with its file and signal and lists the shipped ones, `plugins --strict` fails, `train` of a
# shipped behaviour works and `train` of the broken one quotes its load error, and `serve` comes
# up, lists the shipped plugins and answers a job of the broken one with its load error.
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
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
"$locomod" serve --listen "127.0.0.1:$port" --data "$tmp/data" --workers 1 > "$tmp/serve.log" 2>&1 &
server=$!
trap 'kill "$server" 2> /dev/null; wait "$server" 2> /dev/null; rm -rf "$tmp"' EXIT
python3 - "$port" <<'PY' || fail "serve did not list the plugins or did not quote the load error" "$tmp/serve.log"
import json, sys, time, urllib.error, urllib.request
base = "http://127.0.0.1:%s" % sys.argv[1]
deadline = time.monotonic() + 60
while True:
    try:
        plugins = json.load(urllib.request.urlopen(base + "/plugins", timeout=5))
        break
    except (urllib.error.URLError, ConnectionError):
        assert time.monotonic() < deadline, "serve did not come up within 60 s"
        time.sleep(0.1)
names = [p["name"] for p in plugins["plugins"]]
assert "obstacle" in names and "fixture_crash" not in names, names
request = urllib.request.Request(base + "/jobs", data=json.dumps({"behaviour": "fixture_crash"}).encode(),
                                 headers={"Content-Type": "application/json"})
try:
    urllib.request.urlopen(request, timeout=10)
    raise AssertionError("the job of the crashing plugin was accepted")
except urllib.error.HTTPError as e:
    body = e.read().decode()
    assert e.code == 400 and "behaviour 'fixture_crash' did not load" in body and "SIGSEGV" in body, (e.code, body)
PY
echo "crashing plugin: reported, skipped, --strict failed, the others trained and served"
