# `rcac run`: the embedded nominal scenario, --json, --out (trace and manifest), both paths.
# Usage: bash run.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

# No arguments: nominal, reference path, long double; it settles at 21.6 s (docs/MODEL.md §6 metric).
expect_status 0 "$RCAC" run
printf '%s\n' "$OUT" | grep -q "settling time *21.6 s" || fail "nominal settling time 21.6 s not printed: $OUT"
printf '%s\n' "$OUT" | grep -q "reference path, long-double" || fail "default path/precision: $OUT"
printf '%s\n' "$OUT" | grep -q "diverged *no" || fail "diverged line: $OUT"

# --json: one JSON object on the last line with the required keys.
expect_status 0 "$RCAC" run --path fast --json --set duration_s=30
LAST=$(json_last_line "$OUT")
python3 -c '
import json, sys
j = json.loads(sys.argv[1])
for k in ["settling_time_s", "final_error_deg", "min_singular_value", "min_singular_value_time_s", "steps",
          "diverged", "divergence_reason", "path", "precision", "integrator", "tolerance", "wall_time_s", "version"]:
    assert k in j, k
assert j["path"] == "fast" and j["precision"] == "double", j
assert j["steps"] == 301, j["steps"]
assert j["diverged"] is False and j["divergence_reason"] is None
assert j["settling_time_s"] is not None and 10 < j["settling_time_s"] < 30, j["settling_time_s"]
assert j["final_error_deg"] < 3
assert 0 < j["min_singular_value"] and 0 <= j["min_singular_value_time_s"] <= 30
' "$LAST" || fail "run --json last line: $LAST"

# Never settles within 5 s: settling_time_s is null.
expect_status 0 "$RCAC" run --path fast --json --set duration_s=5
pyjson "$(json_last_line "$OUT")" 'j["settling_time_s"] is None or sys.exit(1)' >/dev/null || fail "settling_time_s not null"

# --out: trace.csv with the documented columns and max_digits10 digits, manifest with checksum.
expect_status 0 "$RCAC" run --set duration_s=1 --out "$TMP/new/dir" --json
[ -f "$TMP/new/dir/trace.csv" ] && [ -f "$TMP/new/dir/manifest.json" ] || fail "--out files missing"
[ -z "$(ls -A "$TMP/new/dir" | grep -v -e '^trace.csv$' -e '^manifest.json$')" ] || fail "stray files in out dir"
python3 - "$TMP/new/dir" <<'PY' || fail "trace/manifest content"
import csv, hashlib, json, sys
d = sys.argv[1]
raw = open(d + "/trace.csv", "rb").read()
m = json.load(open(d + "/manifest.json"))
assert m["files"]["trace.csv"]["sha256"] == hashlib.sha256(raw).hexdigest()
for k in ["scenario", "errata", "path", "precision", "integrator", "noise", "seed", "version", "command_line", "results"]:
    assert k in m, k
assert m["precision"] == "long-double" and m["path"] == "reference"
for a in ["A-1", "A-2", "A-3", "A-4", "A-5", "A-6", "A-7", "A-8", "A-11"]:
    assert isinstance(m["errata"][a], str), a
assert m["scenario"]["options"]["covariance_update"] == "symmetric"
assert "xoshiro256" in m["noise"]["algorithm"]
assert m["integrator"]["stats"]["accepted_steps"] > 0
assert "run" in m["command_line"] and "--out" in m["command_line"]
lines = [l for l in raw.decode().splitlines() if l and not l.startswith("#")]
rows = list(csv.reader(lines))
cols = rows[0]
want = ["k", "t_s"] + ["R_B_%d%d" % (i, j) for i in (1, 2, 3) for j in (1, 2, 3)] + \
       ["omega_%d_rad_s" % i for i in (1, 2, 3)] + ["gimbal_angle_%d_rad" % i for i in (1, 2, 3, 4)] + \
       ["omega_meas_%d_rad_s" % i for i in (1, 2, 3)] + ["z_%d" % i for i in range(1, 8)] + \
       ["u_%d" % i for i in (1, 2, 3, 4)] + ["phi_eig_deg", "min_sv_B_cmg"]
assert cols == want, cols
assert len(rows) == 1 + 11, len(rows)
assert [r[0] for r in rows[1:]] == [str(k) for k in range(11)]
# long double: 21 significant digits for a generic value
v = rows[11][cols.index("R_B_12")]
digits = len(v.replace("-", "").split("e")[0].replace(".", "").lstrip("0"))
assert digits >= 19, v
PY

# Overwriting an existing output directory works and leaves no temporary files.
expect_status 0 "$RCAC" run --path fast --set duration_s=1 --out "$TMP/new/dir"
[ "$(ls -A "$TMP/new/dir" | wc -l)" -eq 2 ] || fail "temporary files left: $(ls -A "$TMP/new/dir")"

# mp50 over a few samples: 50-digit values.
if have_mp; then
  expect_status 0 "$RCAC" run --precision mp50 --set duration_s=1 --out "$TMP/mp50" --json
  pyjson "$(json_last_line "$OUT")" 'j["precision"] == "mp50" and j["steps"] == 11 or sys.exit(1)' >/dev/null || fail "mp50 json"
  V=$(grep -v '^#' "$TMP/mp50/trace.csv" | tail -n 1 | cut -d, -f4)
  [ "${#V}" -ge 50 ] || fail "mp50 value has too few digits: $V"
fi

# Thrusters: no gimbal columns, min singular value null.
expect_status 0 "$RCAC" run --scenario thrusters --path fast --set duration_s=2 --json --out "$TMP/thr"
pyjson "$(json_last_line "$OUT")" 'j["min_singular_value"] is None or sys.exit(1)' >/dev/null || fail "thrusters min sv"
head -2 "$TMP/thr/trace.csv" | tail -1 | grep -q gimbal_angle_1 && fail "thruster trace has gimbal columns"
head -2 "$TMP/thr/trace.csv" | tail -1 | grep -q ',u_3,phi_eig_deg' || fail "thruster trace columns"

# Reference double is available too (the A-1 finding in the reference code itself).
expect_status 0 "$RCAC" run --precision double --set duration_s=1 --json
echo "run.sh: ok"
