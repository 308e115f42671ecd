#!/usr/bin/env bash
# ASan + UBSan: the unit and property tests of common/, scenario/, reference/ (long double),
# fast/ and cli/, the long-double proof check, and the command-line tests listed below, all run in
# the instrumented build (instrumented_build.sh). A sanitizer report aborts its test
# (-fno-sanitize-recover=all), so any report fails this one. Not here: the mp50/mp100 units
# (not built; docs/TOOLCHAINS.md says how they are covered) and the tests that need them.
# Usage: bash sanitize.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src=${1:?usage: sanitize.sh SOURCE_DIR BUILD_DIR}
build=${2:?usage: sanitize.sh SOURCE_DIR BUILD_DIR}
bash "$src/tests/toolchains/instrumented_build.sh" "$src" "$build"; rc=$?
[ $rc -eq 0 ] || exit $rc
# Leaks are findings too; the reports name the source line.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
# For the one test that runs mpirun: whole allocation stacks, through libraries built without frame
# pointers, so that the suppressions below can see Open MPI's frames. (For every test it made the
# run 520 s instead of 314 s.)
mpi_tests="cli_determinism"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Open MPI's own leaks (the MPI sweeps of cli_determinism and cli_sweep) are not ours: suppressed
# by library (lsan_mpi.supp), with its components kept loaded so that their frames have names.
export LSAN_OPTIONS=suppressions=$src/tests/toolchains/lsan_mpi.supp:print_suppressions=0
export OMPI_MCA_mca_base_component_disable_dlclose=1
# The command-line tests of single runs, eval, compare, golden files, bad inputs, limits, divergence
# and determinism (MPI included). Not here: kill9 and sweep (6 min and more each under the
# sanitizers: hundreds of runs; their runs are the fast path of cli_run, and they are about
# processes and files, which the main build's run checks), and the tests that need mp50.
cli_tests="cli_common|cli_run|cli_scenario|cli_eval|cli_compare|cli_bad_input|cli_limits|cli_diverge|cli_golden|cli_magnetic_plant"
start=$(date +%s)
: >"$build/sanitize.log"
# Left out: one unit test that takes 84 s at -O2 (the printed control term's diverging long-double
# run, with ever smaller steps) and about 15 min under the sanitizers; the same closed-loop code
# runs in the shorter ReferenceClosedLoop tests.
slow='ReferenceClosedLoop.TheUnfilteredControlTermAsPrintedDivergesTheNominalScenario'
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -L unit -E "$slow" >>"$build/sanitize.log" 2>&1; rc_unit=$?
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -R "^(${cli_tests}|proof_structured_rls)$" \
  >>"$build/sanitize.log" 2>&1; rc_cli=$?
ASAN_OPTIONS=$ASAN_OPTIONS:fast_unwind_on_malloc=0 ctest --test-dir "$build" --output-on-failure -R "^(${mpi_tests})$" \
  >>"$build/sanitize.log" 2>&1; rc_mpi=$?
ran=$(grep -cE "Test +#[0-9]+: " "$build/sanitize.log")
grep -E "tests passed|tests failed|\*\*\*Failed|Failed|Timeout" "$build/sanitize.log" | tail -n 30
echo "sanitize: $ran tests under ASan + UBSan in $(( $(date +%s) - start )) s (log $build/sanitize.log)"
[ $rc_unit -eq 0 ] && [ $rc_cli -eq 0 ] && [ $rc_mpi -eq 0 ]
