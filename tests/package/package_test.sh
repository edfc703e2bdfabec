#!/usr/bin/env bash
# The Debian package as a user gets it (docs/install.md): built with CPack from this build,
# unpacked into an empty root, and run from a folder outside the tree with nothing of the tree in
# reach: `robot check`, the README's main job (train base-from-stance, eval), `serve` answering
# /health, and a behaviour built from an empty folder with find_package(locomod) +
# locomod_add_behaviour that `plugins` lists and `train` trains; the systemd units verified.
# Usage: package_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
scratch="$(mktemp -d)"
trap 'kill $(jobs -p) 2>/dev/null; wait 2>/dev/null; rm -rf "$scratch"' EXIT
step() { echo "== $*"; }

step "cpack"
cpack --config "$build/CPackConfig.cmake" -B "$scratch/pkg" > "$scratch/cpack.log" 2>&1 || { cat "$scratch/cpack.log"; exit 1; }
deb="$(ls "$scratch"/pkg/locomod_*.deb)"
dpkg-deb -I "$deb" | grep -E "Package|Version|Depends"
dpkg-deb -x "$deb" "$scratch/root"
prefix="$scratch/root/usr"
L="$prefix/bin/locomod"

mkdir "$scratch/work"
cd "$scratch/work"
unset LOCOMOD_HOME LOCOMOD_PATH LOCOMOD_PLUGIN_PATH XDG_DATA_HOME
export HOME="$scratch/home"

step "home"
"$L" --version
"$L" home | tee home.txt
grep -q "installed under $prefix" home.txt
grep -q "$prefix/share/locomod" home.txt
grep -q "$prefix/lib/locomod/plugins: base" home.txt

step "systemd units"
# As installed they name /usr/bin/locomod, which `systemd-analyze verify` wants to exist: checked
# with the unpacked binary's path in its place (the only difference).
if command -v systemd-analyze > /dev/null; then
  mkdir units
  for unit in locomod-serve.service locomod-worker@.service; do
    sed "s#/usr/bin/locomod#$L#" "$prefix/lib/systemd/system/$unit" > "units/$unit"
  done
  cp units/locomod-worker@.service units/locomod-worker@1.service
  systemd-analyze verify units/locomod-serve.service units/locomod-worker@1.service
fi

step "docs/install.md"
# Every command of the page's sh blocks is run here, or stands for a step this script runs in
# its place: the build is the suite's, the package this script's cpack, `apt-get install` the
# unpacking, `systemctl enable` the units' verification. A command of another kind fails the test.
awk '/^```sh$/ {inside = 1; next} /^```$/ {inside = 0; next} inside { sub(/[[:space:]]+#.*$/, ""); print }' \
    "$src/docs/install.md" > install-commands.txt
while IFS= read -r cmd; do
  case "$cmd" in
    "cmake -S . -B build"* | "cmake --build build"*) echo "as the suite's build: $cmd" ;;
    "cd build && cpack"*) echo "as this script's cpack: $cmd" ;;
    "sudo apt-get install ./build/locomod_"*.deb) echo "as the unpacking into $scratch/root: $cmd" ;;
    "sudo systemctl enable --now "*) echo "as the units' verification: $cmd" ;;
    "locomod "*) echo "run: $cmd"; eval "\"\$L\" ${cmd#locomod }" > /dev/null ;;
    *) echo "docs/install.md: a command this test neither runs nor stands in for: $cmd"; exit 1 ;;
  esac
done < install-commands.txt

step "robot check"
"$L" robot check quad

step "main job"
"$L" train jobs/morf/base-from-stance.json --out out/base --quiet
"$L" eval plans/base.json --out out/eval/base > eval.txt
cat eval.txt
test -s out/eval/base/report.html
# The page inlines uPlot wherever npm installed it into the tree the package was built from.
if [ -f "$src/server/evaluation/web/node_modules/uplot/dist/uPlot.iife.min.js" ] &&
   grep -q "No plots" out/eval/base/report.html; then
  echo "report.html lacks the plotting library the package should carry"; exit 1
fi

step "serve"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
"$L" serve --data "$scratch/data" --listen "127.0.0.1:$port" > serve.log 2>&1 &
for _ in $(seq 300); do curl -sf "http://127.0.0.1:$port/health" > health.json && break; sleep 0.1; done
cat health.json; echo
grep -q '"status":"ok"' health.json

step "a behaviour built out of tree"
mkdir -p sway/sway
cat > sway/CMakeLists.txt <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(sway C)
find_package(locomod REQUIRED)
locomod_add_behaviour(sway ${CMAKE_CURRENT_SOURCE_DIR}/sway)
CMAKE
cat > sway/sway/manifest.json <<'JSON'
{
  "format": "locomod.behaviour", "version": 1, "name": "sway", "kind": "primitive",
  "description": "Leans against the body's roll: the roll drives the two sides with opposite signs.",
  "training": {"scene": "base.json", "rollout_seconds": 4.0, "noise_sigma": 0.02},
  "inhibits": [], "sensors": ["imu"], "filter": "code",
  "parameters": [{"name": "gain", "value": 2.0, "doc": "signal per radian of roll"},
                 {"name": "w_distance", "value": 1.0, "doc": "reward per metre walked"}],
  "reward": [{"term": "distance", "formula": "w_distance * distance_m"},
             {"term": "roll", "formula": "-roll_abs_mean_deg / 10"}]
}
JSON
cat > sway/sway/sway.c <<'C'
#include "plugin_api.h"
#include "plugin_kit.h"

typedef struct { double gain; } State;

static int filter_reset(void* state, const LocomodParams* p, const LocomodRobot* robot, LocomodMessage* refusal) {
  (void)robot;
  (void)refusal;
  LK_READ((State*)state, p, gain);
  return 0;
}

static void filter_step(void* state, const LocomodRobot* robot, const LocomodSensorFrame* frame, double activation,
                        double* signal) {
  const State* s = (const State*)state;
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg)
    signal[leg] = activation * lk_clip(s->gain * frame->roll * robot->legs[leg].side, -0.5, 0.5);
}

static const LocomodPlugin plugin = {LOCOMOD_PLUGIN_HEADER, .name = "sway", .filter_state_size = sizeof(State),
                                     .filter_reset = filter_reset, .filter_step = filter_step};

LK_EXPORT const LocomodPlugin* LOCOMOD_PLUGIN_ENTRY(void) { return &plugin; }
C
cmake -S sway -B sway/build -DCMAKE_PREFIX_PATH="$prefix" > cmake.log 2>&1 || { cat cmake.log; exit 1; }
cmake --build sway/build > build.log 2>&1 || { cat build.log; exit 1; }
export LOCOMOD_PLUGIN_PATH="$PWD/sway/build/behaviours"
"$L" plugins > plugins.txt
grep -q "^sway (primitive)" plugins.txt
echo '{"behaviour": "sway", "base": "weights/morf/base.json", "iterations": 2, "rollouts": 4}' > sway.json
"$L" train sway.json --out out/sway --quiet
test -s out/sway/best_mean.json
echo "package test: passed"
