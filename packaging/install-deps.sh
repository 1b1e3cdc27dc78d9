#!/usr/bin/env bash
# Installs every Debian 12 package Davit needs to build, test, run and package. Idempotent:
# does nothing (and needs no network) when everything is present.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # core
  libeigen3-dev libsqlite3-dev libopenblas-dev liblapack-dev nlohmann-json3-dev
  # GUI (notes/vtk-in-qt6.md)
  qt6-base-dev qt6-charts-dev qt6-svg-dev libqt6opengl6-dev libqt6sql6-sqlite libqt6svg6
  qt6-qpa-plugins libvtk9-dev libgl1-mesa-dri
  # tests: 3D tests under a virtual X server; benchmarks
  xvfb xauth libbenchmark-dev
  # make fuzz: clang with its libFuzzer/sanitizer runtimes and OpenMP runtime (tests/fuzz)
  clang libclang-rt-14-dev libomp-14-dev
  # packaging and docs checks
  dpkg-dev file appstream desktop-file-utils
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
