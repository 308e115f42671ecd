# rcac sweep: the table is the same bit for bit whatever --jobs; an interrupted sweep (SIGKILL)
# leaves whole point files only and the same command resumes it to the same table; a second
# process on the same directory is refused; a different sweep in the same directory is refused;
# bad input is refused before anything is written; the manifest carries the provenance.
# Usage: bash sweep.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

# Small grids (a coarse step) so that the test takes seconds.
for j in 1 2 3; do
  expect_status 0 "$RCAC" sweep misalignment --step 5 --jobs $j --out "$TMP/mis$j"
done
rows=$(grep -vc '^#' "$TMP/mis1/table.csv")
[ "$rows" -eq 57 ] || fail "misalignment --step 5: expected 56 points + header, got $rows lines"
cmp -s "$TMP/mis1/table.csv" "$TMP/mis2/table.csv" || fail "table.csv differs between --jobs 1 and 2"
cmp -s "$TMP/mis1/table.csv" "$TMP/mis3/table.csv" || fail "table.csv differs between --jobs 1 and 3"
# Written by the trace CSV codec: rcac compare reads two tables (numeric columns).
expect_status 0 "$RCAC" compare "$TMP/mis1/table.csv" "$TMP/mis2/table.csv" --columns settling_time_s,final_error_deg,min_singular_value
head -2 "$TMP/mis1/table.csv" | tail -1 | grep -q '^point,axis,misalignment_angle_deg,settling_time_s,final_error_deg,min_singular_value,min_singular_value_time_s,diverged,divergence_reason$' ||
  fail "table header: $(head -2 "$TMP/mis1/table.csv")"
# Each point is the run of its scenario: point 0 is axis [1 1 1] at -40 deg.
run_json=$("$RCAC" run --scenario misalignment --path fast --set 'misalignment.axis=[1,1,1]' --set misalignment.angle_deg=-40 --json | tail -n 1)
want=$(pyjson "$run_json" 'repr(j["settling_time_s"])')
got=$(python3 -c 'import csv,sys; r=[l for l in open(sys.argv[1]) if not l.startswith("#")]; row=list(csv.DictReader(r))[0]; print(repr(float(row["settling_time_s"])))' "$TMP/mis1/table.csv")
[ "$want" = "$got" ] || fail "point 0 settling time $got, rcac run gives $want"

# Manifest: provenance and the table's checksum.
python3 - "$TMP/mis1" <<'EOF' || fail "manifest"
import hashlib, json, sys
d = sys.argv[1]
m = json.load(open(d + "/manifest.json"))
for k in ["format", "kind", "version", "command_line", "scenario", "errata", "path", "precision", "integrator", "seed", "sweep", "results", "files"]:
    assert k in m, k
assert m["format"] == "rcac-sweep/1" and m["kind"] == "sweep"
assert m["sweep"]["sweep"] == "misalignment" and m["sweep"]["step"] == "5" and m["sweep"]["points"] == 56
assert m["files"]["table.csv"]["sha256"] == hashlib.sha256(open(d + "/table.csv", "rb").read()).hexdigest()
assert m["results"]["points"] == 56 and m["results"]["computed"] == 56
EOF

# Resume after SIGKILL: the same table as an uninterrupted sweep, only the missing points computed.
expect_status 0 "$RCAC" sweep angle-sweep --step 2 --jobs 2 --out "$TMP/whole"
"$RCAC" sweep angle-sweep --step 2 --jobs 1 --out "$TMP/killed" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do  # until some points are done
  [ "$(ls "$TMP/killed/points" 2>/dev/null | grep -c json)" -ge 20 ] && break
  sleep 0.05
done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
done_before=$(ls "$TMP/killed/points" | grep -c '\.json$')
[ "$done_before" -ge 1 ] && [ "$done_before" -lt 724 ] || fail "kill: expected a partial sweep, $done_before points done"
[ ! -e "$TMP/killed/table.csv" ] || fail "kill: table.csv written by an interrupted sweep"
for f in "$TMP"/killed/points/*.json; do
  python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert len(j["metrics"]) == 6' "$f" || fail "kill: $f is not a whole point"
done
expect_status 0 "$RCAC" sweep angle-sweep --step 2 --jobs 2 --out "$TMP/killed"
printf '%s' "$OUT" | grep -q "resumed" || fail "resume: $OUT"
resumed=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["results"]["resumed"])' "$TMP/killed/manifest.json")
[ "$resumed" -ge "$done_before" ] || fail "resume: $resumed points resumed, $done_before were done"
cmp -s "$TMP/whole/table.csv" "$TMP/killed/table.csv" || fail "resumed table.csv differs from the uninterrupted one"
# Run again: everything resumed, nothing computed, the same table.
expect_status 0 "$RCAC" sweep angle-sweep --step 2 --jobs 2 --out "$TMP/killed"
printf '%s' "$OUT" | grep -q "(724 resumed, 0 computed)" || fail "second resume: $OUT"
cmp -s "$TMP/whole/table.csv" "$TMP/killed/table.csv" || fail "table.csv changed on a full resume"

# A different sweep into the same directory is refused, and so is a second process at the same time.
expect_error 2 out "$RCAC" sweep angle-sweep --step 3 --out "$TMP/killed"
"$RCAC" sweep angle-sweep --step 1 --jobs 1 --out "$TMP/busy" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [ -e "$TMP/busy/.lock" ] && break; sleep 0.02; done
sleep 0.1
expect_error 2 out "$RCAC" sweep angle-sweep --step 1 --jobs 1 --out "$TMP/busy"
printf '%s' "$ERR" | grep -q "in use by another rcac sweep" || fail "lock: $ERR"
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null

# Bad input: exit 2, one line naming the field, nothing written.
bad_sweep() {
  local field=$1; shift
  expect_error 2 "$field" "$RCAC" sweep "$@" --out "$TMP/bad"
  [ ! -e "$TMP/bad" ] || fail "output left in $TMP/bad for: $*"
}
bad_sweep sweep no-such-sweep
bad_sweep step angle-sweep --step 0
bad_sweep step angle-sweep --step -1
bad_sweep step angle-sweep --step nan
bad_sweep step angle-sweep --step 1e-9
bad_sweep jobs angle-sweep --jobs 0
bad_sweep nosuch_key angle-sweep --set nosuch_key=1
bad_sweep path angle-sweep --path nowhere
bad_sweep J_B_kgm2 angle-sweep --set 'J_B_kgm2=[[1,0,0],[0,-1,0],[0,0,1]]'

# Passthrough: the runs with min sv below 0.1 and the smallest are reported.
expect_status 0 "$RCAC" sweep passthrough --step 3 --jobs 2 --out "$TMP/pass"
python3 - "$TMP/pass" <<'EOF' || fail "passthrough report"
import csv, json, sys
d = sys.argv[1]
m = json.load(open(d + "/manifest.json"))["results"]
rows = list(csv.DictReader(l for l in open(d + "/table.csv") if not l.startswith("#")))
low = [int(r["point"]) for r in rows if float(r["min_singular_value"]) < 0.1]
assert [p["point"] for p in m["min_singular_value_below_0.1"]] == low, (low, m["min_singular_value_below_0.1"])
best = min(rows, key=lambda r: float(r["min_singular_value"]))
assert m["smallest_min_singular_value"]["point"] == int(best["point"])
EOF
echo "sweep.sh: ok"
