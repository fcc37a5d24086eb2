#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a running scene: installs the
# packages the build needs, configures, builds (2 jobs) and runs the
# flat-wall scene on the simulated device. Run as root (or with sudo).
set -euo pipefail
cd "$(dirname "$0")"
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# npm installs three.js for the browser view at build time; a machine with
# Node.js from elsewhere (NodeSource) already has it, and Debian's npm
# package would conflict with that.
node_packages=""; command -v npm >/dev/null || node_packages="nodejs npm"
$SUDO apt-get install -y -qq --no-install-recommends \
  cmake make g++ pkg-config ccache \
  libbullet-dev libeigen3-dev libboost-dev libboost-filesystem-dev \
  nlohmann-json3-dev catch2 libcli11-dev libtinyobjloader-dev gnuplot-nox parallel slurm-wlm munge \
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-pandas \
  chromium $node_packages
launcher=""; command -v ccache >/dev/null && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
# A unity build (sources compiled several to a file, docs/building.md "Build
# time"): the first build takes a third less; for editing one file at a time,
# reconfigure with -DCMAKE_UNITY_BUILD=OFF.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON $launcher
cmake --build build -j2
build/bin/haptic run scenes/flat_wall.json --fast
