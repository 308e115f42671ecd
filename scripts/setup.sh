#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (as root) and builds it in ./build.
#
#   bash scripts/setup.sh run    what `rcac run` needs: the compiler, the libraries it links, and the
#                                one target rcac (README command 1)
#   bash scripts/setup.sh test   everything the test tiers need, and every target the default suite
#                                runs: tests, proof checks, the Python module (README command 2);
#                                also the packages of the toolchain tier (clang-14, libFuzzer)
#
# Both configure the same tree (build/, Ninja); `test` after `run` adds to it. Used by the README's
# commands and by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-test}
run_packages=(build-essential cmake ninja-build pkg-config
              libeigen3-dev libboost-dev libcli11-dev nlohmann-json3-dev
              libgeographiclib-dev liberfa-dev)  # System B's field and Earth rotation (fast path)
test_packages=(librapidcheck-dev libgtest-dev libgmock-dev libbenchmark-dev python3
               libopenmpi-dev openmpi-bin  # mpirun -n N rcac sweep (docs/SWEEPS.md)
               octave                      # the MATLAB/Octave example of docs/CROSS_CHECK.md, tested in CI
               python3-numpy python3-scipy python3-matplotlib  # the independent cross-checks (tests/cli), figures
               python3-dev pybind11-dev python3-hypothesis  # the Python module rcac and its tests
               libmpfi-dev                 # rcac eval --precision interval (left out of `run`: not the main job)
               clang-14 libfuzzer-14-dev)  # the toolchain tier: instrumented clang build, fuzz targets
case "$mode" in
  run) packages=("${run_packages[@]}"); tests=OFF; targets=(--target rcac) ;;
  test) packages=("${run_packages[@]}" "${test_packages[@]}"); tests=ON; targets=() ;;
  *) echo "usage: bash scripts/setup.sh run|test" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
# A tree configured by an older version of this script (Unix Makefiles) is reconfigured for Ninja.
if [ -f build/CMakeCache.txt ] && ! grep -q "^CMAKE_GENERATOR:INTERNAL=Ninja$" build/CMakeCache.txt; then
  rm -rf build/CMakeCache.txt build/CMakeFiles
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DRCAC_BUILD_TESTS=$tests
# Two jobs on the 2-core machine: the multiprecision translation units need ~1.5 GB each.
cmake --build build -j "$(nproc)" "${targets[@]}"
