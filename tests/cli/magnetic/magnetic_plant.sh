# System B through the command line: `rcac eval` component magnetic_plant against an independent
# evaluation of (B.1-B.2) in exact rational arithmetic, the two paths' fields against each other,
# runs of the built-in System B scenarios with their trace columns and manifest, a golden dataset
# that verifies, and each bad input named by its field.
# Usage: bash magnetic_plant.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

python3 - "$RCAC" <<'PY' || fail "eval magnetic_plant"
import json, subprocess, sys
from fractions import Fraction as F
rcac = sys.argv[1]

def ev(req, *args):
    p = subprocess.run([rcac, "eval", *args], input=json.dumps(req), capture_output=True, text=True)
    assert p.returncode == 0, (req, args, p.returncode, p.stderr)
    return json.loads(p.stdout.splitlines()[0])

# A rotation with exact rational entries (Cayley transform of q = (1, 2, 2)/3 ... as decimals it is
# inexact, so take the rotation by 90 deg about e3 composed with 90 deg about e1: entries 0, +-1).
R = [[0, 0, 1], [1, 0, 0], [0, 1, 0]]
omega = ["0.001", "-0.002", "0.0005"]
d = ["0.3", "-1.5", "2.25"]
# The scenario's inertia is given in doubles: its exact values are those doubles (-0.1 is not 1/10).
J = [[F(x) for x in row] for row in [[5.0, -0.1, -0.5], [-0.1, 2.0, 1.0], [-0.5, 1.0, 3.5]]]

def solve3(A, b):  # Cramer's rule, exact
    def det(M):
        return (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0])
                + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]))
    D = det(A)
    out = []
    for i in range(3):
        M = [row[:] for row in A]
        for r in range(3):
            M[r][i] = b[r]
        out.append(det(M) / D)
    return out

def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

results = {}
import os
for args, digits in [((), 17), (("--path", "fast"), 14)] + ([(("--precision", "mp50"), 45)] if os.environ["RCAC_HAVE_MP"] == "1" else []):
    for t in ["0", "1234.5"]:
        r = ev({"component": "magnetic_plant", "scenario": "orbit-uncontrolled", "t_s": t,
                "state": {"R": R, "omega": omega}, "dipole_Am2": d}, *args)
        assert r["precision"] in ("long-double", "mp50", "double"), r
        b = [F(str(x)) for x in r["b_nT"]]
        BI = [F(str(x)) for x in r["B_inertial_nT"]]
        # b = R^T B_I, exactly (R is a permutation)
        for i in range(3):
            assert abs(b[i] - sum(F(R[k][i]) * BI[k] for k in range(3))) <= F(10) ** -digits * 60000, (i, args)
        w = [F(x) for x in omega]
        tau = cross([F(x) for x in d], [x / 10**9 for x in b])
        for got, want in zip(r["torque_Nm"], tau):
            assert abs(F(str(got)) - want) <= F(10) ** -digits * 1e-4, (got, float(want), args)
        Jw = [sum(J[i][k] * w[k] for k in range(3)) for i in range(3)]
        rhs = [x + y for x, y in zip(cross(Jw, w), tau)]
        wdot = solve3(J, rhs)
        for got, want in zip(r["omega_dot"], wdot):
            assert abs(F(str(got)) - want) <= F(10) ** -digits * 1e-4, (got, float(want), args)
        Rdot = [[sum(F(R[i][k]) * [[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]][k][j] for k in range(3))
                 for j in range(3)] for i in range(3)]
        for i in range(3):
            for j in range(3):
                assert abs(F(str(r["R_dot"][i][j])) - Rdot[i][j]) <= F(10) ** -digits, (i, j, args)
        results[(args, t)] = [float(x) for x in r["b_nT"]]
# The two field evaluations (the reference recursion, the fast Cunningham recursion) agree to 1e-9 relative; the field changes along the orbit.
for t in ["0", "1234.5"]:
    a, f = results[((), t)], results[(("--path", "fast"), t)]
    n = sum(x * x for x in a) ** 0.5
    assert 15000 < n < 70000, n
    assert max(abs(x - y) for x, y in zip(a, f)) <= 1e-9 * n, (a, f)
assert max(abs(x - y) for x, y in zip(results[((), "0")], results[((), "1234.5")])) > 1000
PY

# Bad requests, each named.
P='"scenario":"orbit-uncontrolled","t_s":0,"state":{"R":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,0,0]}'
ev_bad() {  # ev_bad FIELD REQUEST
  printf '%s' "$2" > "$TMP/req.json"
  expect_error 2 "$1" "$RCAC" eval --request "$TMP/req.json"
}
ev_bad dipole_Am2 "{\"component\":\"magnetic_plant\",$P}"
ev_bad 'dipole_Am2[2]' "{\"component\":\"magnetic_plant\",$P,\"dipole_Am2\":[1,2,\"nan\"]}"
ev_bad 'state.omega[1]' '{"component":"magnetic_plant","scenario":"orbit-uncontrolled","t_s":0,"state":{"R":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,"inf",0]},"dipole_Am2":[0,0,0]}'
ev_bad state.R '{"component":"magnetic_plant","scenario":"orbit-uncontrolled","t_s":0,"state":{"R":[[1,0,0],[0,1,0]],"omega":[0,0,0]},"dipole_Am2":[0,0,0]}'
ev_bad state.gimbal_angle '{"component":"magnetic_plant","scenario":"orbit-uncontrolled","t_s":0,"state":{"R":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,0,0],"gimbal_angle":[0]},"dipole_Am2":[0,0,0]}'
ev_bad t_s '{"component":"magnetic_plant","scenario":"orbit-uncontrolled","state":{"R":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,0,0]},"dipole_Am2":[0,0,0]}'
ev_bad extra "{\"component\":\"magnetic_plant\",$P,\"dipole_Am2\":[0,0,0],\"extra\":1}"
ev_bad scenario '{"component":"magnetic_plant","t_s":0,"state":{"R":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,0,0]},"dipole_Am2":[0,0,0]}'
ev_bad scenario.J_kgm2 '{"component":"magnetic_plant","scenario":{"base":"orbit-uncontrolled","J_kgm2":[[1,0.5,0],[0,1,0],[0,0,1]]},"t_s":0,"state":{"R":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,0,0]},"dipole_Am2":[0,0,0]}'
# A component of System A asked of a System B scenario: the scenario is what is wrong.
ev_bad scenario '{"component":"plant","scenario":"orbit-uncontrolled"}'

# Runs: both paths, the System B trace columns, the manifest's system and errata block.
for path in fast reference; do
  expect_status 0 "$RCAC" run --scenario orbit-pd --path "$path" --set duration_s=600 --out "$TMP/run_$path" --json
  head -2 "$TMP/run_$path/trace.csv" | tail -1 | grep -q '^k,t_s,R_11,.*,b_1_nT,.*,d_1_Am2,.*,torque_3_Nm,phi_eig_deg,omega_tilde_norm_rad_s$' ||
    fail "System B trace header ($path): $(head -2 "$TMP/run_$path/trace.csv" | tail -1)"
  python3 - "$TMP/run_$path/manifest.json" <<'PY' || fail "System B manifest ($path)"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["system"] == "magnetic", m["system"]
assert m["scenario"]["epoch_utc"] == "2010-01-01T00:00:00"
for key in ("frames", "field", "allocation", "controller", "dipole_saturation", "epoch_utc"):
    assert key in m["errata"], key
assert "environment" in m["integrator"], m["integrator"]
assert m["rows"] == 61, m["rows"]
PY
done
# Bad scenario values through --set, named.
expect_error 2 epoch_utc "$RCAC" run --scenario orbit-uncontrolled --set epoch_utc=2031-01-01T00:00:00
expect_error 2 epoch_utc "$RCAC" run --scenario orbit-uncontrolled --set epoch_utc=yesterday
expect_error 2 J_kgm2 "$RCAC" run --scenario orbit-uncontrolled --set 'J_kgm2=[[1,0,0],[0,1,0],[0,0,-1]]'
expect_error 2 dipole_limit_Am2 "$RCAC" run --scenario orbit-uncontrolled --set dipole_limit_Am2=-1
expect_error 2 dipole_clip "$RCAC" run --scenario orbit-uncontrolled --set dipole_clip=wrap
expect_error 2 J_B_kgm2 "$RCAC" run --scenario orbit-uncontrolled --set 'J_B_kgm2=[[1,0,0],[0,1,0],[0,0,1]]'
# Every built-in scenario of System B runs in the fast path (shortened), with its controller named.
for n in M2R-sphere-averaged M2R-sphere-decentralized M2R-cylinder-averaged M2R-cylinder-decentralized \
         M2R-arbitrary-averaged M2R-arbitrary-decentralized M2S-sphere-averaged M2S-sphere-decentralized \
         M2S-cylinder-averaged M2S-cylinder-decentralized M2S-arbitrary-averaged M2S-arbitrary-decentralized; do
  expect_status 0 "$RCAC" run --scenario "$n" --path fast --set duration_s=600 --json
  case "$n" in *averaged) want=rcac_averaged ;; *) want=rcac_decentralized ;; esac
  printf '%s' "$OUT" | grep -q "rcac update *$want/retrospective-qr/rls-unit_term/q_g=1" || fail "$n: controller line: $OUT"
done
# The per-orbit report of a System B run: one entry per orbit (the last possibly partial), in the
# JSON summary and in the printed summary.
expect_status 0 "$RCAC" run --scenario M2R-sphere-averaged --path fast --set R_U=1e-4 --set duration_s=11240 --json
python3 - "$OUT" <<'PY' || fail "per-orbit report"
import json, sys
text = sys.argv[1]
j = json.loads(text.splitlines()[-1])
p = j["per_orbit"]
assert [r["orbit"] for r in p] == [1, 2, 3], p
assert p[0]["t_end_s"] == 5610 and p[1]["t_end_s"] == 11230 and p[2]["t_end_s"] == 11240, p
assert all(r["max_dipole_Am2"] > 0.01 and r["max_omega_tilde_rad_s"] > 0 for r in p), p
assert all(r["max_phi_eig_deg"] >= r["phi_eig_deg_at_end"] for r in p), p
assert "per orbit" in text and "orbit 2" in text, text
# Settling to the stated bound: never within 2 orbits at the default 3 deg (phi_eig 4.1 deg at the
# end of orbit 2), so null; the report names the bound.
s = j["settling"]
assert s["bound_deg"] == 3 and s["time_s"] is None and s["orbits"] is None, s
assert "never within 3 deg" in text, text
PY
# With a bound it meets (settling_bound_deg = 10): the time is the first sample from which phi_eig
# stays within it, in seconds and orbits, and the trace agrees.
expect_status 0 "$RCAC" run --scenario M2R-sphere-averaged --path fast --set R_U=1e-4 --set duration_s=11240 \
  --set settling_bound_deg=10 --out "$TMP/settle" --json
python3 - "$OUT" "$TMP/settle/trace.csv" <<'PY' || fail "settling to settling_bound_deg"
import csv, json, sys
s = json.loads(sys.argv[1].splitlines()[-1])["settling"]
rows = list(csv.DictReader(l for l in open(sys.argv[2]) if not l.startswith("#")))
t = [float(r["t_s"]) for r in rows]; phi = [float(r["phi_eig_deg"]) for r in rows]
first = next(i for i in range(len(t)) if all(p <= 10 for p in phi[i:]))
assert s["bound_deg"] == 10 and s["time_s"] == t[first] and abs(s["orbits"] - t[first] / 5615) < 1e-12, (s, t[first])
assert first > 0 and phi[first - 1] > 10, first
PY
expect_error 2 settling_bound_deg "$RCAC" run --scenario M2R-sphere-averaged --set settling_bound_deg=0
# --orbits N: the run length in orbits, rounded up to whole samples (1 orbit of 5615 s: 562 samples).
for n in 1:5620 2.5:14040 10:56150; do
  expect_status 0 "$RCAC" run --scenario M2R-sphere-averaged --path fast --orbits "${n%%:*}" --json
  pyjson "$(json_last_line "$OUT")" 'j["t_end_s"] if "t_end_s" in j else j["per_orbit"][-1]["t_end_s"]' | grep -qx "${n##*:}\(\.0\)\?" ||
    fail "--orbits ${n%%:*}: expected t_end ${n##*:}: $(json_last_line "$OUT" | cut -c1-200)"
done
expect_error 2 orbits "$RCAC" run --scenario nominal --orbits 1
expect_error 2 orbits "$RCAC" run --scenario M2R-sphere-averaged --orbits 0
expect_error 2 orbits "$RCAC" run --scenario M2R-sphere-averaged --orbits ten
# B-3: refit_all runs (fast path and long double, shortened), is named in the summary and the manifest.
for path in fast reference; do
  expect_status 0 "$RCAC" run --scenario M2R-sphere-averaged --path "$path" --set R_U=1e-4 --set retrospective_fit=refit_all \
    --set horizon_samples=30 --set duration_s=400 --out "$TMP/refit_$path" --json
  printf '%s' "$OUT" | grep -q "rcac update *rcac_averaged/retrospective-qr/refit_all-batch-qr/q_g=1" || fail "refit_all summary ($path): $OUT"
  python3 - "$TMP/refit_$path/manifest.json" <<'PY' || fail "refit_all manifest ($path)"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["scenario"]["retrospective_fit"] == "refit_all" and m["scenario"]["horizon_samples"] == 30, m["scenario"]
assert "refit_all: the last 30 retrospective controls" in m["errata"]["B-3"], m["errata"]["B-3"]
PY
done
expect_error 2 horizon_samples "$RCAC" run --scenario M2R-sphere-averaged --set horizon_samples=-1
expect_error 2 retrospective_fit "$RCAC" run --scenario M2R-sphere-averaged --set retrospective_fit=all
# Theta snapshots of System B: 270 entries (averaged, n_c = 10), 90 (decentralized).
for n in M2R-sphere-averaged:270 M2R-sphere-decentralized:90; do
  expect_status 0 "$RCAC" golden generate --scenario "${n%%:*}" --set R_U=1e-4 --set duration_s=100 --precision double \
    --Theta-steps 5,10 --out "$TMP/theta_${n%%:*}"
  head -3 "$TMP/theta_${n%%:*}/Theta.csv" | sed -n 2p | tr ',' '\n' | grep -c Theta_ | grep -qx "${n##*:}" || fail "Theta columns of $n"
  grep -q "row k holds vec Theta after the update at sample k" "$TMP/theta_${n%%:*}/Theta.csv" || fail "Theta.csv header of $n"
done
# A golden dataset of System B generates and verifies (short run, long double).
expect_status 0 "$RCAC" golden generate --scenario orbit-pd --set duration_s=200 --precision long-double --out "$TMP/golden"
expect_status 0 "$RCAC" golden verify --precision double "$TMP/golden"
echo "magnetic_plant.sh: ok"
