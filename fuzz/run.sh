#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/CMakeLists.txt, clang-14) and runs each for SECONDS seconds on a
# copy of its seed corpus, after running every input of fuzz/regressions/<target>/ once.
# Usage: bash fuzz/run.sh SECONDS [TARGET ...]     (fuzz/README.md)
# Prints exec/s and coverage (cov, ft) of each target from libFuzzer's final stats. Exits 1 on any
# crash, sanitizer report, leak or timeout, leaving the input in build-fuzz/crashes/<target>/;
# exits 77 (CTest's skip) when clang-14 or libFuzzer is not installed.
# Environment: RCAC_FUZZ_BUILD (default <repo>/build-fuzz), RCAC_FUZZ_STRICT=1 (a nlohmann::json or
# std::invalid_argument exception is a finding too).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:?usage: bash fuzz/run.sh SECONDS [TARGET ...]}
shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scenario_json fuzz_trace_csv fuzz_theta_csv)
build=${RCAC_FUZZ_BUILD:-$root/build-fuzz}

if ! command -v clang++-14 >/dev/null 2>&1; then
  echo "fuzz: clang++-14 not installed (apt-get install clang-14 libfuzzer-14-dev); skipped"; exit 77
fi
if [ ! -f "$(clang++-14 -print-resource-dir)/lib/linux/libclang_rt.fuzzer-x86_64.a" ]; then
  echo "fuzz: libFuzzer not installed (apt-get install libfuzzer-14-dev); skipped"; exit 77
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang-14 CXX=clang++-14 nice -n 10 cmake -S "$root/fuzz" -B "$build" >"$build.configure.log" 2>&1 ||
    { cat "$build.configure.log"; exit 1; }
  mv "$build.configure.log" "$build/configure.log"
fi
nice -n 10 cmake --build "$build" -j 1 >"$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }

status=0
printf '%-20s %8s %10s %8s %8s %8s  %s\n' target seconds execs exec/s cov ft result
for t in "${targets[@]}"; do
  bin=$build/$t
  crashes=$build/crashes/$t
  work=$build/work/$t
  mkdir -p "$crashes" "$build/logs"
  rm -rf "$work"; mkdir -p "$work"
  cp -r "$root/fuzz/corpus/$t" "$work/corpus"
  log=$build/logs/$t.log

  # Every regression input once (libFuzzer runs the files it is given as arguments once each).
  regressions=()
  if [ -d "$root/fuzz/regressions/$t" ]; then
    while IFS= read -r -d '' f; do regressions+=("$f"); done < <(find "$root/fuzz/regressions/$t" -type f ! -name '*.md' -print0 | sort -z)
  fi
  if [ ${#regressions[@]} -gt 0 ]; then
    if ! nice -n 10 "$bin" -timeout=10 -rss_limit_mb=2048 "${regressions[@]}" >"$build/logs/$t.regressions.log" 2>&1; then
      echo "$t: a regression input fails again:"; tail -40 "$build/logs/$t.regressions.log"; status=1; continue
    fi
  fi

  nice -n 10 "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$crashes/" "$work/corpus" >"$log" 2>&1
  rc=$?
  done_line=$(grep -E '^#[0-9]+.*(DONE|cov:)' "$log" | tail -1)
  cov=$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<<"$done_line")
  ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$done_line")
  execs=$(sed -nE 's/^stat::number_of_executed_units: *([0-9]+).*/\1/p' "$log")
  eps=$(sed -nE 's/^stat::average_exec_per_sec: *([0-9]+).*/\1/p' "$log")
  result=ok
  if [ $rc -ne 0 ]; then result="FAILED (rc $rc; input in $crashes, log $log)"; status=1; fi
  printf '%-20s %8s %10s %8s %8s %8s  %s\n' "$t" "$seconds" "${execs:-?}" "${eps:-?}" "${cov:-?}" "${ft:-?}" "$result"
  if [ $rc -ne 0 ]; then grep -E 'ERROR|SUMMARY|rcac_fuzz:|terminate|runtime error' "$log" | head -20; fi
done
exit $status
