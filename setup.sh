#!/usr/bin/env bash
# Installs what a fresh Debian 12 machine lacks, builds dqsd (Release) and runs the main job.
# Usage: ./setup.sh            install + build + run the main job
#        ./setup.sh --deps     install only
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev libompl-dev libfcl-dev coinor-libipopt-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libgeographiclib-dev libcairo2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
[ "${1:-}" = "--deps" ] && exit 0

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDQSD_BUILD_TESTS=ON -DDQSD_BUILD_BENCHMARKS=ON
cmake --build build -j"$(nproc)"
./build/dqsd domain --speed-kn 16 --rudder-deg 35   # the main job until planning exists (issue "planning")
