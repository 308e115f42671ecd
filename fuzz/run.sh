#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/CMakeLists.txt, in the instrumented clang-14 build) and runs each for SECONDS seconds on a
# copy of its seed corpus, after running every input of fuzz/regressions/<target>/ once.
# Usage: bash fuzz/run.sh SECONDS [TARGET ...]     (fuzz/README.md)
# Prints exec/s and coverage (cov, ft) of each target from libFuzzer's final stats. Exits 1 on any
# crash, sanitizer report, leak or timeout, leaving the input in build/instrumented/crashes/<target>/;
# exits 77 (CTest's skip) when clang-14 or libFuzzer is not installed.
# Environment: RCAC_FUZZ_BUILD (default <repo>/build/instrumented), RCAC_FUZZ_STRICT=1 (a nlohmann::json or
# std::invalid_argument exception is a finding too).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:?usage: bash fuzz/run.sh SECONDS [TARGET ...]}
shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scenario_json fuzz_trace_csv fuzz_theta_csv fuzz_eval_request fuzz_golden_manifest)
build=${RCAC_FUZZ_BUILD:-$root/build/instrumented}

# The fuzz targets live in the instrumented build the toolchain tests share (tests/toolchains/).
bash "$root/tests/toolchains/instrumented_build.sh" "$root" "$build" "${targets[@]}" || exit $?
mkdir -p "$build/crashes" "$build/logs"

status=0
printf '%-20s %8s %10s %8s %8s %8s  %s\n' target seconds execs exec/s cov ft result
for t in "${targets[@]}"; do
  bin=$build/fuzz/$t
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
