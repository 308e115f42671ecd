# Bit-for-bit determinism, by SHA-256 of the files: the same run twice gives the same
# trace (fast path for both systems; reference path in long double and in 50 digits), and a sweep's
# table is the same for --jobs 1, 2 and 3 and for 1 and 2 MPI processes. The sums are printed, so
# that two machines can be compared by hand. The g++/clang++ comparison is the toolchain test
# toolchain_clang_determinism (tests/toolchains/clang_determinism.sh, docs/TOOLCHAINS.md).
# Usage: bash determinism.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"
sum() { sha256sum "$1" | cut -d' ' -f1; }
same_twice() {  # same_twice LABEL ARGS...: two runs with --out, the same trace.csv bytes
  local label=$1; shift
  expect_status 0 "$RCAC" run "$@" --out "$TMP/$label-1"
  expect_status 0 "$RCAC" run "$@" --out "$TMP/$label-2"
  local a b
  a=$(sum "$TMP/$label-1/trace.csv"); b=$(sum "$TMP/$label-2/trace.csv")
  [ "$a" = "$b" ] || fail "$label: two runs differ: $a $b"
  echo "  $label trace.csv sha256 $a"
}
same_twice fast-nominal --path fast --scenario nominal
same_twice fast-angle-sweep-noisy --path fast --scenario angle-sweep
same_twice fast-M2R-averaged --path fast --scenario M2R-arbitrary-averaged --set duration_s=11230
same_twice reference-long-double --path reference --precision long-double --set duration_s=2
if have_mp; then same_twice reference-mp50 --path reference --precision mp50 --set duration_s=0.3; fi

for j in 1 2 3; do expect_status 0 "$RCAC" sweep misalignment --step 10 --jobs $j --out "$TMP/sweep-j$j"; done
t1=$(sum "$TMP/sweep-j1/table.csv")
for j in 2 3; do [ "$(sum "$TMP/sweep-j$j/table.csv")" = "$t1" ] || fail "sweep table differs for --jobs $j"; done
# The manifest's provenance too (not which point finished first): scenario, errata, integrator.
provenance() { python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); print(json.dumps([m[k] for k in ("scenario","errata","integrator","path","precision","noise")], sort_keys=True))' "$1"; }
p1=$(provenance "$TMP/sweep-j1/manifest.json")
for j in 2 3; do [ "$(provenance "$TMP/sweep-j$j/manifest.json")" = "$p1" ] || fail "sweep manifest provenance differs for --jobs $j"; done
if command -v mpirun >/dev/null; then
  for n in 1 2; do
    expect_status 0 mpirun --allow-run-as-root --oversubscribe -n $n "$RCAC" sweep misalignment --step 10 --out "$TMP/sweep-mpi$n"
    [ "$(sum "$TMP/sweep-mpi$n/table.csv")" = "$t1" ] || fail "sweep table differs for mpirun -n $n"
  done
fi
echo "  misalignment --step 10 table.csv sha256 $t1 (--jobs 1, 2, 3 and MPI)"
echo "determinism: ok"
