#!/usr/bin/env bash
# Installs every Debian package that building and testing locomod needs. Idempotent and
# non-interactive: packages already present are not touched, so a second run costs a second.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbullet-dev libeigen3-dev liburdfdom-dev libtinyxml-dev
  nlohmann-json3-dev libspdlog-dev libcli11-dev catch2
  libcpp-httplib-dev libsqlite3-dev libhiredis-dev redis-server zlib1g-dev
)

# The libraries that `locomod eval` and `locomod view` inline into their pages (uPlot for the
# plots, three.js for the 3-D replay). Optional: without them pages have tables but no plots
# or no 3-D view, so a failure here does not stop the build.
web="$(dirname "$0")/../server/evaluation/web"
installed() { [ -f "$web/node_modules/$1/package.json" ] && [ "$web/node_modules/$1/package.json" -nt "$web/package-lock.json" ]; }
if installed uplot && installed three; then
  :
elif command -v npm >/dev/null; then
  npm ci --prefix "$web" --no-audit --no-fund --loglevel=error || echo "install-deps: npm ci failed: eval reports will have no plots"
else
  echo "install-deps: npm not found: eval reports will have no plots"
fi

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
