#!/usr/bin/env bash
# Installs every Debian package that building and testing locomod needs. Idempotent and
# non-interactive: packages already present are not touched, so a second run costs a second.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbullet-dev libeigen3-dev liburdfdom-dev libtinyxml-dev
  nlohmann-json3-dev libspdlog-dev libcli11-dev catch2
  libcpp-httplib-dev libsqlite3-dev libhiredis-dev redis-server zlib1g-dev
  universal-ctags python3  # scripts/check_function_length.py (a ctest)
  chromium
  # The Python module (docs/python.md) and its tests; CPack's Debian package needs dpkg-dev's
  # dpkg-shlibdeps (in build-essential).
  python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pytest
  # ROS 1 for `locomod run --bridge ros` and `locomod sim-robot` (docs/deploy.md); the build
  # leaves the bridge out where these are missing.
  ros-core libroscpp-dev libsensor-msgs-dev libros-rosgraph-msgs-dev libstd-msgs-dev
  libnav-msgs-dev libtrajectory-msgs-dev python3-sensor-msgs python3-roslaunch
)

# npm folders: the libraries that `locomod eval`, `locomod view` and the dashboard inline into
# their pages (uPlot for plots, three.js for the 3-D replay), and the browser tests' driver
# (playwright-core, which drives Debian's chromium). Optional: without them pages have tables
# but no plots or 3-D view and the browser tests say "skipped", so a failure here does not stop
# the build.
root="$(cd "$(dirname "$0")/.." && pwd)"
for folder in server/evaluation/web tests/browser; do
  dir="$root/$folder"
  if [ -d "$dir/node_modules" ] && [ "$dir/node_modules/.package-lock.json" -nt "$dir/package-lock.json" ]; then
    continue
  elif command -v npm >/dev/null; then
    npm ci --prefix "$dir" --no-audit --no-fund --loglevel=error || echo "install-deps: npm ci failed in $folder"
  else
    echo "install-deps: npm not found: nothing installed in $folder"
  fi
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
