#!/usr/bin/env bash
# Configures and builds the instrumented clang build that the toolchain tests share
# (docs/TOOLCHAINS.md): clang++-14, AddressSanitizer + UndefinedBehaviorSanitizer at -O1 with
# libFuzzer's coverage hooks (-DRCAC_SANITIZE=ON), without the 50- and 100-digit units
# (-DRCAC_MULTIPRECISION=OFF: they take most of the build time and are covered by the g++ build).
# Usage: bash instrumented_build.sh SOURCE_DIR BUILD_DIR [TARGET ...]
# Exits 77 (CTest's skip) without clang-14 or libFuzzer, 1 if the build fails (log printed).
# Several tests call it at once under ctest -j: a lock makes the later ones wait for the first.
set -uo pipefail
src=${1:?usage: instrumented_build.sh SOURCE_DIR BUILD_DIR [TARGET ...]}
build=${2:?usage: instrumented_build.sh SOURCE_DIR BUILD_DIR [TARGET ...]}
shift 2
if ! command -v clang++-14 >/dev/null 2>&1; then
  echo "toolchains: clang++-14 not installed (apt-get install clang-14 libfuzzer-14-dev); skipped"; exit 77
fi
if [ ! -f "$(clang++-14 -print-resource-dir)/lib/linux/libclang_rt.fuzzer-x86_64.a" ]; then
  echo "toolchains: libFuzzer not installed (apt-get install libfuzzer-14-dev); skipped"; exit 77
fi
mkdir -p "$build"
exec 9>"$build/.build.lock"
flock 9
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DRCAC_SANITIZE=ON \
    -DRCAC_MULTIPRECISION=OFF >"$build/configure.log" 2>&1 || { cat "$build/configure.log"; rm -f "$build/CMakeCache.txt"; exit 1; }
fi
targets=()
for t in "$@"; do targets+=(--target "$t"); done
start=$(date +%s)
if ! nice -n 5 cmake --build "$build" -j "$(nproc)" "${targets[@]}" >"$build/build.log" 2>&1; then
  grep -E "error|Error" "$build/build.log" | head -40; tail -20 "$build/build.log"; exit 1
fi
echo "toolchains: instrumented build in $build up to date ($(( $(date +%s) - start )) s)"
