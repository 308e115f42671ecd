#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (as root) and builds it in ./build.
# Used by both README commands and by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(build-essential cmake libeigen3-dev libboost-dev librapidcheck-dev libgtest-dev libgmock-dev
          libcli11-dev nlohmann-json3-dev libbenchmark-dev python3
          libgeographiclib-dev liberfa-dev pkg-config
          libopenmpi-dev openmpi-bin  # mpirun -n N rcac sweep (docs/SWEEPS.md)
          octave                      # the MATLAB/Octave example of docs/CROSS_CHECK.md, tested in CI
          python3-numpy python3-scipy python3-matplotlib  # the independent cross-check (tests/cli) and the figures of tools/
          clang-14 libfuzzer-14-dev   # the libFuzzer targets of fuzz/ (fuzz/README.md)
          python3-dev pybind11-dev python3-hypothesis)  # the Python module rcac and its tests (docs/CROSS_CHECK.md)
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
# Two jobs: the multiprecision translation units need ~1.5 GB each.
cmake --build build -j "$(nproc)"
