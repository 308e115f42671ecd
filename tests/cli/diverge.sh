# A diverging run reports diverged, exits 3 and keeps its trace so far.
# Two real divergences of docs/ERRATA.md: the unfiltered control term (A-2 as printed) in the nominal scenario
# blows up within about 4 s, and the printed thruster target-model sign (A-7) drives |omega| past the
# divergence bound.
# Usage: bash diverge.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

expect_status 3 "$RCAC" run --path fast --set options.control_term=unfiltered --set duration_s=20 --json --out "$TMP/div"
printf '%s\n' "$OUT" | grep -q "diverged *yes" || fail "summary does not say diverged: $OUT"
printf '%s\n' "$OUT" | grep -q "settling time *never" || fail "summary settling time: $OUT"
LAST=$(json_last_line "$OUT")
python3 - "$LAST" "$TMP/div" <<'PY' || fail "diverged run: $LAST"
import hashlib, json, sys
j = json.loads(sys.argv[1])
assert j["diverged"] is True and j["divergence_reason"], j
assert j["settling_time_s"] is None
assert 1 < j["steps"] < 201, j["steps"]
d = sys.argv[2]
raw = open(d + "/trace.csv", "rb").read()
rows = [l for l in raw.decode().splitlines() if l.strip() and not l.startswith("#")]
assert len(rows) == 1 + j["steps"], (len(rows), j["steps"])
m = json.load(open(d + "/manifest.json"))
assert m["results"]["diverged"] is True
assert m["scenario"]["options"]["control_term"] == "unfiltered"
assert m["files"]["trace.csv"]["sha256"] == hashlib.sha256(raw).hexdigest()
PY
# The printed thruster H sign (A-7), reference path in long double.
expect_status 3 "$RCAC" run --scenario thrusters --set options.thruster_h_sign=printed --set duration_s=100 --json
pyjson "$(json_last_line "$OUT")" '"omega_divergence_bound_rad_s" in j["divergence_reason"] or sys.exit(1)' >/dev/null \
  || fail "thrusters printed sign: $(json_last_line "$OUT")"
# The corrected sign (default) does not diverge.
expect_status 0 "$RCAC" run --scenario thrusters --path fast --set duration_s=100 --json
# A tighter divergence bound stops the nominal run early.
expect_status 3 "$RCAC" run --path fast --set omega_divergence_bound_rad_s=0.01 --set duration_s=20 --json
pyjson "$(json_last_line "$OUT")" '"omega_divergence_bound_rad_s" in j["divergence_reason"] or sys.exit(1)' >/dev/null || fail "bound reason"
echo "diverge.sh: ok"
