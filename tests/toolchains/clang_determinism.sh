#!/usr/bin/env bash
# The same bits from g++ and from clang++ (docs/TOOLCHAINS.md): the main build's rcac (g++) and the
# instrumented build's (clang++-14, instrumented_build.sh) make the same runs, and every
# trace.csv and sweep table must have the same SHA-256. Both builds compile with
# -ffp-contract=off; the sanitizers only check, they do not change a floating-point operation.
# Covered: the fast path (both systems), the reference path in long double (both systems), and a
# sweep table. mp50 is not built with clang here; its determinism across runs is tests/cli/determinism.sh.
# Usage: bash clang_determinism.sh GXX_RCAC SOURCE_DIR BUILD_DIR
set -uo pipefail
gxx=${1:?usage: clang_determinism.sh GXX_RCAC SOURCE_DIR BUILD_DIR}
src=${2:?usage}; build=${3:?usage}
bash "$src/tests/toolchains/instrumented_build.sh" "$src" "$build" rcac; rc=$?
[ $rc -eq 0 ] || exit $rc
clang_rcac=$build/cli/rcac
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
status=0
runs=(
  "fast-nominal|--path fast --scenario nominal"
  "fast-angle-sweep-noisy|--path fast --scenario angle-sweep"
  "fast-gimbal-lock-200s|--path fast --scenario gimbal-lock --set duration_s=200"
  "fast-thrusters|--path fast --scenario thrusters"
  "fast-M2R-arbitrary-averaged|--path fast --scenario M2R-arbitrary-averaged --set duration_s=11230"
  "fast-M2S-cylinder-decentralized|--path fast --scenario M2S-cylinder-decentralized --set duration_s=11230"
  "reference-long-double-nominal|--path reference --precision long-double --scenario nominal"
  "reference-long-double-M2R-600s|--path reference --precision long-double --scenario M2R-arbitrary-averaged --set duration_s=600"
)
for entry in "${runs[@]}"; do
  label=${entry%%|*}; args=${entry#*|}
  for c in gxx clang; do
    exe=$gxx; [ $c = clang ] && exe=$clang_rcac
    # shellcheck disable=SC2086
    if ! "$exe" run $args --out "$tmp/$c-$label" >"$tmp/$c-$label.log" 2>&1; then
      echo "FAIL: $c rcac run $args: exit $?"; cat "$tmp/$c-$label.log"; status=1
    fi
  done
  a=$(sha256sum <"$tmp/gxx-$label/trace.csv" | cut -d' ' -f1)
  b=$(sha256sum <"$tmp/clang-$label/trace.csv" | cut -d' ' -f1)
  if [ "$a" = "$b" ]; then
    echo "  same   $label trace.csv sha256 $a"
  else
    echo "  DIFFER $label trace.csv: g++ $a, clang++ $b; first differing lines:"
    diff <(cut -c1-160 "$tmp/gxx-$label/trace.csv") <(cut -c1-160 "$tmp/clang-$label/trace.csv") | head -6
    status=1
  fi
done
for c in gxx clang; do
  exe=$gxx; [ $c = clang ] && exe=$clang_rcac
  "$exe" sweep misalignment --step 10 --path fast --jobs 2 --out "$tmp/$c-sweep" >"$tmp/$c-sweep.log" 2>&1 ||
    { echo "FAIL: $c rcac sweep"; cat "$tmp/$c-sweep.log"; status=1; }
done
a=$(sha256sum <"$tmp/gxx-sweep/table.csv" | cut -d' ' -f1)
b=$(sha256sum <"$tmp/clang-sweep/table.csv" | cut -d' ' -f1)
if [ "$a" = "$b" ]; then echo "  same   sweep misalignment --step 10 table.csv sha256 $a"
else echo "  DIFFER sweep misalignment table.csv: g++ $a, clang++ $b"; status=1; fi
[ $status -eq 0 ] && echo "clang_determinism: ok (g++ and clang++-14 give the same bits)"
exit $status
