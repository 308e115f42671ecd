# mpirun -n N rcac sweep: the table is the same bit for bit for 1, 2 and 3 processes (and --jobs 2
# inside each) as for one process without MPI; the other ranks really compute points; an MPI sweep
# interrupted (SIGTERM to mpirun, SIGKILL to rank 0) resumes to the same table; bad input and a busy
# directory end every rank with exit 2 and no hang. Skipped (77) if OpenMPI is not installed.
# Usage: bash sweep_mpi.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"
command -v mpirun >/dev/null || { echo "SKIP: no mpirun (scripts/setup.sh installs openmpi-bin)"; exit 77; }
[ -e "$(dirname "$RCAC")/librcac_mpi.so" ] || fail "mpirun is installed but rcac was built without its MPI plugin (reconfigure with libopenmpi-dev)"
# As root (CI) OpenMPI needs --allow-run-as-root; --oversubscribe lets 3 processes share 2 cores.
MPIRUN=(mpirun --allow-run-as-root --oversubscribe)
export OMPI_MCA_btl_vader_single_copy_mechanism=none  # no CMA: containers often forbid ptrace

expect_status 0 "$RCAC" sweep angle-sweep --step 10 --jobs 1 --out "$TMP/plain"
for n in 1 2 3; do
  expect_status 0 timeout 300 "${MPIRUN[@]}" -n $n "$RCAC" sweep angle-sweep --step 10 --jobs 1 --out "$TMP/mpi$n"
  cmp -s "$TMP/plain/table.csv" "$TMP/mpi$n/table.csv" || fail "table.csv differs between no MPI and mpirun -n $n"
  python3 - "$TMP/mpi$n/manifest.json" $n <<'PY' || fail "manifest of mpirun -n $n"
import json, sys
r = json.load(open(sys.argv[1]))["results"]
n = int(sys.argv[2])
assert r["mpi_processes"] == n, r
by_rank = r["computed_by_mpi_rank"]
assert len(by_rank) == n and sum(by_rank) == r["computed"] == 148, by_rank
# Dynamic distribution: every rank other than 0 computed points (rank 0 also computes with its threads).
assert all(k > 0 for k in by_rank[1:]), by_rank
PY
done
expect_status 0 timeout 300 "${MPIRUN[@]}" -n 2 "$RCAC" sweep angle-sweep --step 10 --jobs 2 --out "$TMP/mpi2j2"
cmp -s "$TMP/plain/table.csv" "$TMP/mpi2j2/table.csv" || fail "table.csv differs with mpirun -n 2 --jobs 2"

# Interrupted, then resumed by the same command (without MPI and with it): the same table. The grid
# is large (2884 points, about 3.6 s on two idle cores) because mpirun takes about 1 s after a SIGTERM
# to end its ranks: a grid that an idle machine finishes in that time (step 2: 724 points, 0.9 s)
# would never be partial. The delay, measured on the project's machine (1.02 s, 1.04 s):
#   mpirun --allow-run-as-root -n 2 build/cli/rcac sweep angle-sweep --step 0.25 --out /tmp/d >/dev/null 2>&1 &
#   pid=$!; sleep 2; kill -TERM $pid; time wait $pid
expect_status 0 "$RCAC" sweep angle-sweep --step 0.5 --jobs 2 --out "$TMP/whole"
for signal in TERM KILL; do
  out="$TMP/killed-$signal"
  "${MPIRUN[@]}" -n 2 "$RCAC" sweep angle-sweep --step 0.5 --jobs 1 --out "$out" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 200); do  # until some points are done
    [ "$(ls "$out/points" 2>/dev/null | grep -c json)" -ge 20 ] && break
    sleep 0.05
  done
  if [ $signal = TERM ]; then
    kill -TERM $pid  # mpirun forwards it to every rank
  else
    rank0=$(pgrep -P $pid -f "rcac sweep" | head -n 1)
    [ -n "$rank0" ] || fail "no rank process under mpirun"
    kill -KILL "$rank0"  # one rank killed: mpirun ends the others
  fi
  wait $pid 2>/dev/null
  for _ in $(seq 100); do pgrep -f -- "--out $out" >/dev/null || break; sleep 0.1; done
  pgrep -f -- "--out $out" >/dev/null && fail "$signal: rank processes left running"
  done_before=$(ls "$out/points" | grep -c '\.json$')
  [ "$done_before" -ge 1 ] && [ "$done_before" -lt 2884 ] || fail "$signal: expected a partial sweep, $done_before points done"
  [ ! -e "$out/table.csv" ] || fail "$signal: table.csv written by an interrupted sweep"
  expect_status 0 timeout 300 "${MPIRUN[@]}" -n 3 "$RCAC" sweep angle-sweep --step 0.5 --jobs 1 --out "$out"
  printf '%s' "$OUT" | grep -q "resumed" || fail "$signal resume: $OUT"
  cmp -s "$TMP/whole/table.csv" "$out/table.csv" || fail "$signal: resumed table.csv differs from the uninterrupted one"
done

# Bad input: every rank refuses it (exit 2, the field named), nothing written, no hang.
expect_status 2 timeout 120 "${MPIRUN[@]}" -n 3 "$RCAC" sweep angle-sweep --step 10 --set J_B_kgm2=nan --out "$TMP/bad"
printf '%s' "$ERR" | grep -q "rcac: error: J_B_kgm2: " || fail "bad input under MPI: $ERR"
[ ! -e "$TMP/bad" ] || fail "bad input under MPI: $TMP/bad was created"
# A busy directory: rank 0 refuses, the other ranks are released.
# The holder is the reference path (1444 closed loops, minutes), so that it still holds the lock however
# long mpirun takes to start on a loaded machine; it is killed below.
"$RCAC" sweep angle-sweep --step 1 --jobs 1 --path reference --out "$TMP/busy" >/dev/null 2>&1 &
pid=$!
trap 'kill -9 $pid 2>/dev/null; rm -rf "$TMP"' EXIT  # the holder never outlives this test, even when a check fails
for _ in $(seq 1500); do [ -e "$TMP/busy/.lock" ] && break; sleep 0.02; done
[ -e "$TMP/busy/.lock" ] || fail "busy directory: the first sweep did not take $TMP/busy within 30 s"
expect_status 2 timeout 120 "${MPIRUN[@]}" -n 2 "$RCAC" sweep angle-sweep --step 1 --out "$TMP/busy"
printf '%s' "$ERR" | grep -q "rcac: error: out: .* is in use" || fail "busy directory under MPI: $ERR"
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
trap 'rm -rf "$TMP"' EXIT
# Started by a launcher but without the plugin: refused (field mpi), not N independent copies of the sweep.
cp "$RCAC" "$TMP/rcac-alone"
expect_error 2 mpi env OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=0 "$TMP/rcac-alone" sweep angle-sweep --step 10 --out "$TMP/alone"
[ ! -e "$TMP/alone" ] || fail "no plugin: $TMP/alone was created"
echo "sweep_mpi: ok"
