#!/usr/bin/env bash
# Installs shipfit's Debian 12 build dependencies (when missing) and builds it in Release into build/.
# Usage: scripts/setup.sh            (idempotent; re-running only rebuilds what changed)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config libceres-dev libeigen3-dev libtinyxml2-dev libgtest-dev libgmock-dev
          libcli11-dev libgeographiclib-dev libbenchmark-dev fonts-dejavu-core libimgui-dev libglfw3-dev libstb-dev xvfb xauth libgl1-mesa-dri mesa-utils chromium
          pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas python3-distributed libxml2-utils)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if (( ${#missing[@]} )); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"${jobs}"
