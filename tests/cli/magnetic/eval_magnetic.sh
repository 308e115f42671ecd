# `rcac eval` for System B's components `igrf` and `orbit` (engine/src/systems/magnetic/field_components.hpp):
# the published IGRF-14 check values (data/magnetic/igrf/CHECK_VALUES.md) to 0.01 nT in both paths and every
# eval precision, reference against fast, the frames, the Table 1 orbit (radius, period, Earth
# rotation), mp50 decimal strings, and each bad request.
# Usage: bash eval_magnetic.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

python3 - "$RCAC" "$SRC/data/magnetic/igrf/CHECK_VALUES.md" <<'PY' || fail "eval igrf/orbit"
import json, math, random, subprocess, sys
from decimal import Decimal, getcontext
rcac, check_file = sys.argv[1], sys.argv[2]
getcontext().prec = 80
PATHS = [(), ("--path", "fast"), ("--precision", "mp50"), ("--precision", "double")]

def ev(req, *args):
    p = subprocess.run([rcac, "eval", *args], input=json.dumps(req), capture_output=True, text=True)
    assert p.returncode == 0, (req, args, p.returncode, p.stderr)
    lines = p.stdout.splitlines()
    assert len(lines) == 1, "one line of output"
    return json.loads(lines[0])

def vec(v):
    return [float(x) for x in v]

def norm(v):
    return math.sqrt(sum(x * x for x in v))

# ---- the published check values, to their 0.01 nT, through both paths
rows = []
for line in open(check_file):
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) == 7 and cells[0][:1].isdigit():
        rows.append(cells)
assert len(rows) == 3, rows
worst = {a: 0.0 for a in PATHS}
for year, colat, lon, rad, X, Y, Z in rows:
    for a in PATHS:
        # the table's numbers as printed, as decimal strings
        r = ev({"component": "igrf", "decimal_year": year,
                "geocentric": {"colatitude_deg": colat, "longitude_deg": lon, "radius_km": rad}}, *a)
        assert r["frame"] == "geocentric" and r["component"] == "igrf"
        d = max(float(abs(Decimal(r[k + "_nT"]) - Decimal(v))) for k, v in zip("XYZ", (X, Y, Z)))
        worst[a] = max(worst[a], d)
        assert d <= 0.01 + 1e-9, (year, colat, a, r, d)
        F = norm([float(r[k + "_nT"]) for k in "XYZ"])
        assert abs(float(r["F_nT"]) - F) <= 1e-9 * F
        assert abs(norm(vec(r["earth_fixed_nT"])) - F) <= 1e-9 * F
print("check values, max |difference| (nT):", {(" ".join(a) or "reference long-double"): round(v, 5) for a, v in worst.items()})

# ---- reference against fast, and long-double against mp50, at points over the globe and the dates
def geodetic_to_geocentric(lat_deg, lon_deg, h_km):
    a, f = 6378.137, 1 / 298.257223563
    e2 = f * (2 - f)
    lat = math.radians(lat_deg)
    N = a / math.sqrt(1 - e2 * math.sin(lat) ** 2)
    p, z = (N + h_km) * math.cos(lat), (N * (1 - e2) + h_km) * math.sin(lat)
    return math.hypot(p, z), math.degrees(math.atan2(p, z))

random.seed(20240611)
rel_fast = rel_mp = frame = 0.0
for i in range(40):
    year = random.choice([1900.0, 1957.3, 1995.5, 2000.0, 2010.5, 2024.99, 2025.0, 2027.4, 2030.0])
    lon = random.uniform(-180, 360)
    if i % 2 == 0:
        q = {"geocentric": {"colatitude_deg": random.choice([0.0, 180.0, random.uniform(0, 180)]), "longitude_deg": lon,
                            "radius_km": random.uniform(6300, 20000)}}
    else:
        q = {"geodetic": {"latitude_deg": random.choice([90.0, -90.0, random.uniform(-90, 90)]), "longitude_deg": lon,
                          "height_km": random.uniform(-10, 2000)}}
    req = {"component": "igrf", "decimal_year": year, **q}
    ref, fst, mp = ev(req), ev(req, "--path", "fast"), ev(req, "--precision", "mp50")
    F = float(ref["F_nT"])
    for k in ["X_nT", "Y_nT", "Z_nT", "F_nT"]:
        rel_fast = max(rel_fast, abs(float(ref[k]) - fst[k]) / F)
        rel_mp = max(rel_mp, float(abs(Decimal(ref[k]) - Decimal(mp[k]))) / F)
    for x, y in zip(vec(ref["earth_fixed_nT"]), fst["earth_fixed_nT"]):
        rel_fast = max(rel_fast, abs(x - y) / F)
    if "geodetic" in q and abs(q["geodetic"]["latitude_deg"]) < 89:
        # the same point given geocentrically: the same Earth-fixed vector (the frames differ by δ)
        g = q["geodetic"]
        r_km, colat = geodetic_to_geocentric(g["latitude_deg"], g["longitude_deg"], g["height_km"])
        gc = ev({"component": "igrf", "decimal_year": year,
                 "geocentric": {"colatitude_deg": colat, "longitude_deg": lon, "radius_km": r_km}})
        frame = max(frame, max(abs(x - y) for x, y in zip(vec(gc["earth_fixed_nT"]), vec(ref["earth_fixed_nT"]))) / F)
        assert abs(float(gc["Y_nT"]) - float(ref["Y_nT"])) <= 1e-9 * F  # east is east in both frames
assert rel_fast < 1e-12, rel_fast
assert 0 < rel_mp < 1e-16, rel_mp
assert frame < 1e-9, frame
print("reference long-double vs fast, max |difference| / F: %.2e; vs mp50: %.2e; geodetic vs geocentric input: %.2e"
      % (rel_fast, rel_mp, frame))

# Independent of the scenario, echoes id.
req = {"component": "igrf", "decimal_year": 2010.5, "scenario": "thrusters", "id": 7,
       "geodetic": {"latitude_deg": 45, "longitude_deg": 10, "height_km": 400}}
for a in [(), ("--path", "fast")]:
    r = ev(req, *a)
    assert r["id"] == 7 and r["frame"] == "geodetic"
    assert 30000 < float(r["F_nT"]) < 50000
assert isinstance(ev(req, "--path", "fast")["X_nT"], float)
assert isinstance(ev(req)["X_nT"], str)

# ---- orbit
mu, T_orb = 3.986004418e14, 5615.0
n = 2 * math.pi / T_orb
a = (mu / n ** 2) ** (1 / 3)
assert abs(a - 6827.98e3) < 10, a
w_E = 2 * math.pi * 1.00273781191135448 / 86400

def era(jd, t):  # IERS 2003, as earth_rotation.hpp (in Decimal: 25 digits are plenty)
    D = Decimal(jd) - Decimal(2451545) + Decimal(t) / Decimal(86400)
    turns = Decimal("0.7790572732640") + Decimal("1.00273781191135448") * D
    return float((turns % 1) * Decimal(2 * math.pi))

def rot(e, v):  # R3(ERA) v
    c, s = math.cos(e), math.sin(e)
    return [c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]]

orb_rel = 0.0
for t in [0.0, 1000.0, 5615.0 / 3, 86400.0, 1e6]:
    out = {arg: ev({"component": "orbit", "t_s": t}, *arg) for arg in PATHS}
    for arg, r in out.items():
        ri, vi = vec(r["position_inertial_m"]), vec(r["velocity_inertial_m_s"])
        re, ve = vec(r["position_earth_fixed_m"]), vec(r["velocity_earth_fixed_m_s"])
        assert abs(norm(ri) - a) < 1e-6 * a and abs(norm(re) - a) < 1e-6 * a, (arg, t, norm(ri))
        assert abs(norm(vi) - a * n) < 1e-9 * a * n
        assert abs(sum(x * y for x, y in zip(ri, vi))) < 1e-6 * a * a * n  # circular
        u = n * t  # inclination 87 deg, RAAN 0: z = a sin u sin i
        assert abs(ri[2] - a * math.sin(u) * math.sin(math.radians(87))) < 1e-6 * a
        e = float(r["era_rad"])
        assert 0 <= e < 2 * math.pi and abs(e - era(2455197.5, t)) < 1e-9, (arg, t, e)
        assert abs(float(r["earth_rotation_rate_rad_s"]) - w_E) < 1e-18
        cr = [-w_E * ri[1], w_E * ri[0], 0.0]  # w x r, w = w_E z
        for x, y in zip(re, rot(e, ri)):
            assert abs(x - y) < 1e-6, (arg, t, re)
        for x, y in zip(ve, rot(e, [vi[k] - cr[k] for k in range(3)])):
            assert abs(x - y) < 1e-6, (arg, t, ve)
    for k in ["position_inertial_m", "velocity_inertial_m_s", "position_earth_fixed_m", "velocity_earth_fixed_m_s"]:
        ref, fst = vec(out[()][k]), out[("--path", "fast")][k]
        orb_rel = max(orb_rel, max(abs(x - y) for x, y in zip(ref, fst)) / norm(ref))
assert orb_rel < 1e-9, orb_rel
print("orbit: a = %.3f m, reference vs fast max relative difference %.2e" % (a, orb_rel))

# The period: r(t + 5615 s) = r(t) inertially (mp50, to its digits); Earth-fixed the Earth has turned.
r0 = ev({"component": "orbit", "t_s": "123.25"}, "--precision", "mp50")
r1 = ev({"component": "orbit", "t_s": "5738.25"}, "--precision", "mp50")
for x, y in zip(r0["position_inertial_m"], r1["position_inertial_m"]):
    assert abs(Decimal(x) - Decimal(y)) < Decimal("1e-35"), (x, y)
d = float(r1["era_rad"]) - float(r0["era_rad"])
assert abs((d % (2 * math.pi)) - (w_E * 5615) % (2 * math.pi)) < 1e-12

# epoch_jd: the default is JD 2455197.5; another epoch shifts only the Earth rotation angle.
for arg in [(), ("--path", "fast")]:
    r0 = ev({"component": "orbit", "t_s": 100}, *arg)
    r1 = ev({"component": "orbit", "t_s": 100, "epoch_jd": 2455197.5}, *arg)
    assert r0 == r1, (r0, r1)
    r2 = ev({"component": "orbit", "t_s": 100, "epoch_jd": "2460000.25"}, *arg)
    assert r2["position_inertial_m"] == r0["position_inertial_m"]
    assert abs(float(r2["era_rad"]) - era("2460000.25", 100)) < 1e-9

# v_EF is the derivative of r_EF: central difference in mp50 with h = 1e-20 s.
h = Decimal("1e-20")
t = Decimal("777.5")
rp = ev({"component": "orbit", "t_s": str(t + h)}, "--precision", "mp50")["position_earth_fixed_m"]
rm = ev({"component": "orbit", "t_s": str(t - h)}, "--precision", "mp50")["position_earth_fixed_m"]
v = ev({"component": "orbit", "t_s": str(t)}, "--precision", "mp50")["velocity_earth_fixed_m_s"]
for p_, m_, v_ in zip(rp, rm, v):
    fd = (Decimal(p_) - Decimal(m_)) / (2 * h)
    assert abs(fd - Decimal(v_)) < Decimal("1e-20"), (fd, v_)

# ---- mp50: decimal strings keep their 50 digits in and out
x = "2010.1234567890123456789012345678901234567890123456789"
y = str(Decimal(x) - Decimal("1e-40"))  # 1e-40 yr earlier
q = {"component": "igrf", "geocentric": {"colatitude_deg": "56", "longitude_deg": "-3", "radius_km": "6375"}}
rx = ev({**q, "decimal_year": x}, "--precision", "mp50")
ry = ev({**q, "decimal_year": y}, "--precision", "mp50")
assert all(len(rx[k].lstrip("-").replace(".", "").lstrip("0")) >= 50 for k in ["X_nT", "Y_nT", "Z_nT", "F_nT"])
assert rx["X_nT"] != ry["X_nT"], "mp50 resolves 1e-40 yr"
# dX/dyear from the 1e-40 step agrees with the secular change over 1e-6 yr (the field is linear in t here)
z = ev({**q, "decimal_year": str(Decimal(x) + Decimal("1e-6"))}, "--precision", "mp50")
slope_tiny = (Decimal(rx["X_nT"]) - Decimal(ry["X_nT"])) / Decimal("1e-40")
slope = (Decimal(z["X_nT"]) - Decimal(rx["X_nT"])) / Decimal("1e-6")
assert abs(slope_tiny - slope) < Decimal("1e-3") * abs(slope), (slope_tiny, slope)
# long double cannot: the same two strings give the same field
assert ev({**q, "decimal_year": x})["X_nT"] == ev({**q, "decimal_year": y})["X_nT"]
print("eval_magnetic python ok")
PY

# Bad requests: exit 2, one line naming the field, nothing on stdout; in both paths.
ev_bad() {  # ev_bad FIELD REQUEST
  local field=$1 req=$2 args
  printf '%s' "$req" > "$TMP/req.json"
  for args in "" "--path fast" "--precision mp50"; do
    # shellcheck disable=SC2086
    expect_error 2 "$field" "$RCAC" eval --request "$TMP/req.json" $args
    [ -z "$OUT" ] || fail "stdout not empty for $req"
  done
}
GC='"geocentric":{"colatitude_deg":56,"longitude_deg":-3,"radius_km":6375}'
GD='"geodetic":{"latitude_deg":45,"longitude_deg":10,"height_km":400}'
ev_bad decimal_year "{\"component\":\"igrf\",\"decimal_year\":1899.99,$GC}"
ev_bad decimal_year "{\"component\":\"igrf\",\"decimal_year\":2030.01,$GC}"
ev_bad decimal_year "{\"component\":\"igrf\",\"decimal_year\":\"nan\",$GC}"
ev_bad decimal_year "{\"component\":\"igrf\",\"decimal_year\":\"2010x\",$GC}"
ev_bad decimal_year "{\"component\":\"igrf\",\"decimal_year\":null,$GC}"
ev_bad decimal_year "{\"component\":\"igrf\",$GC}"
ev_bad geocentric "{\"component\":\"igrf\",\"decimal_year\":2010,$GC,$GD}"
ev_bad geocentric '{"component":"igrf","decimal_year":2010}'
ev_bad geocentric '{"component":"igrf","decimal_year":2010,"geocentric":[1,2,3]}'
ev_bad extra "{\"component\":\"igrf\",\"decimal_year\":2010,$GC,\"extra\":1}"
ev_bad geocentric.altitude_km '{"component":"igrf","decimal_year":2010,"geocentric":{"colatitude_deg":56,"longitude_deg":-3,"radius_km":6375,"altitude_km":1}}'
ev_bad geocentric.radius_km '{"component":"igrf","decimal_year":2010,"geocentric":{"colatitude_deg":56,"longitude_deg":-3}}'
ev_bad geocentric.radius_km '{"component":"igrf","decimal_year":2010,"geocentric":{"colatitude_deg":56,"longitude_deg":-3,"radius_km":0}}'
ev_bad geocentric.radius_km '{"component":"igrf","decimal_year":2010,"geocentric":{"colatitude_deg":56,"longitude_deg":-3,"radius_km":-6371}}'
ev_bad geocentric.radius_km '{"component":"igrf","decimal_year":2010,"geocentric":{"colatitude_deg":56,"longitude_deg":-3,"radius_km":"nan"}}'
ev_bad geocentric.colatitude_deg '{"component":"igrf","decimal_year":2010,"geocentric":{"colatitude_deg":-0.5,"longitude_deg":-3,"radius_km":6375}}'
ev_bad geocentric.colatitude_deg '{"component":"igrf","decimal_year":2010,"geocentric":{"colatitude_deg":180.5,"longitude_deg":-3,"radius_km":6375}}'
ev_bad geocentric.colatitude_deg '{"component":"igrf","decimal_year":2010,"geocentric":{"colatitude_deg":"inf","longitude_deg":-3,"radius_km":6375}}'
ev_bad geocentric.longitude_deg '{"component":"igrf","decimal_year":2010,"geocentric":{"colatitude_deg":56,"longitude_deg":"west","radius_km":6375}}'
ev_bad geocentric.longitude_deg '{"component":"igrf","decimal_year":2010,"geocentric":{"colatitude_deg":56,"longitude_deg":1e999,"radius_km":6375}}'
ev_bad geodetic.latitude_deg '{"component":"igrf","decimal_year":2010,"geodetic":{"latitude_deg":90.01,"longitude_deg":10,"height_km":400}}'
ev_bad geodetic.latitude_deg '{"component":"igrf","decimal_year":2010,"geodetic":{"latitude_deg":-91,"longitude_deg":10,"height_km":400}}'
ev_bad geodetic.latitude_deg '{"component":"igrf","decimal_year":2010,"geodetic":{"latitude_deg":true,"longitude_deg":10,"height_km":400}}'
ev_bad geodetic.height_km '{"component":"igrf","decimal_year":2010,"geodetic":{"latitude_deg":45,"longitude_deg":10}}'
ev_bad geodetic.height_km '{"component":"igrf","decimal_year":2010,"geodetic":{"latitude_deg":45,"longitude_deg":10,"height_km":-7000}}'
ev_bad geodetic.radius_km '{"component":"igrf","decimal_year":2010,"geodetic":{"latitude_deg":45,"longitude_deg":10,"height_km":400,"radius_km":1}}'
ev_bad t_s '{"component":"orbit"}'
ev_bad t_s '{"component":"orbit","t_s":"nan"}'
ev_bad t_s '{"component":"orbit","t_s":[1]}'
ev_bad epoch_jd '{"component":"orbit","t_s":0,"epoch_jd":"J2000"}'
ev_bad epoch_jd '{"component":"orbit","t_s":0,"epoch_jd":-1}'
ev_bad epoch '{"component":"orbit","t_s":0,"epoch":2455197.5}'
# dipole_allocation (B.51-B.55): the applied torque is the projection of u onto the plane normal to b.
for path in "--path fast" "--path reference" "--path reference --precision mp50"; do
  # shellcheck disable=SC2086
  expect_status 0 "$RCAC" eval $path <<<'{"component":"dipole_allocation","u":["1e-6","2e-6","-3e-6"],"b":["2e-5","-1e-5","3e-5"]}'
  python3 - "$OUT" <<'PY' || fail "dipole_allocation ($path)"
import json, sys
from fractions import Fraction as F
r = json.loads(sys.argv[1])
u = [F("1e-6"), F("2e-6"), F("-3e-6")]; b = [F("2e-5"), F("-1e-5"), F("3e-5")]
bb = sum(x * x for x in b)
ub = sum(x * y for x, y in zip(u, b))
exact_tau = [u[i] - ub / bb * b[i] for i in range(3)]            # projection of u onto b-perp
exact_d = [(b[1] * u[2] - b[2] * u[1]) / bb, (b[2] * u[0] - b[0] * u[2]) / bb, (b[0] * u[1] - b[1] * u[0]) / bb]
digits = 45 if r["precision"] == "mp50" else 15
for got, want in zip(r["torque_Nm"], exact_tau):
    assert abs(F(str(got)) - want) <= F(10) ** -digits * 4e-6, (got, float(want))
for got, want in zip(r["d_Am2"], exact_d):
    assert abs(F(str(got)) - want) <= F(10) ** -digits * 1, (got, float(want))
B = [[F(str(x)) for x in row] for row in r["B_SC"]]
assert all(abs(B[i][j] - B[j][i]) <= F(10) ** -digits for i in range(3) for j in range(3))
assert abs(sum(B[i][i] for i in range(3)) - 2) <= F(10) ** -digits
PY
done
ev_bad b '{"component":"dipole_allocation","u":[1,2,3],"b":[0,0,0]}'
ev_bad b '{"component":"dipole_allocation","u":[1,2,3]}'
ev_bad u '{"component":"dipole_allocation","u":[1,2],"b":[1,0,0]}'
ev_bad 'b[1]' '{"component":"dipole_allocation","u":[1,2,3],"b":[1,"nan",0]}'
ev_bad extra '{"component":"dipole_allocation","u":[1,2,3],"b":[1,0,0],"extra":1}'
# magnetic_retrospective_control and magnetic_rls_step (B.21-B.26, B.32-B.33): small cases whose
# answers are exact in binary, in every path and precision.
for path in "--path fast" "--path reference" "--path reference --precision mp50"; do
  # shellcheck disable=SC2086
  expect_status 0 "$RCAC" eval $path <<<'{"component":"magnetic_retrospective_control","H":[[2]],"z":[1],"u_prev":[0],"R_Z":[1],"R_U":[1]}'
  # u_hat = -(H^T R_Z H + R_U)^-1 H^T R_Z z = -2/5; z_hat = 1 + 2 u_hat = 1/5; cost = 1/25 + 4/25.
  python3 - "$OUT" <<'PY' || fail "magnetic_retrospective_control ($path)"
import json, sys
from fractions import Fraction as F
r = json.loads(sys.argv[1])
for got, want in ((r["u_hat"][0], F(-2, 5)), (r["z_hat"][0], F(1, 5)), (r["cost"], F(1, 5))):
    assert abs(F(str(got)) - want) <= F(1, 10**14), (got, want)
PY
  # shellcheck disable=SC2086
  expect_status 0 "$RCAC" eval $path <<<'{"component":"magnetic_rls_step","Theta":[[0,0]],"P":[[1,0],[0,1]],"phi":[1,0],"u_hat":[1]}'
  # g = 1 + phi^T P phi = 2: Theta = [1/2, 0], P = diag(1/2, 1), exact in binary.
  pyjson "$OUT" '[float(x) for x in j["Theta_next"][0]] == [0.5, 0.0]' | grep -qx True ||
    fail "magnetic_rls_step Theta ($path): $OUT"
  pyjson "$OUT" '[[float(x) for x in row] for row in j["P_next"]] == [[0.5, 0.0], [0.0, 1.0]]' | grep -qx True ||
    fail "magnetic_rls_step P ($path): $OUT"
  # shellcheck disable=SC2086
  expect_status 0 "$RCAC" eval $path <<<'{"component":"magnetic_rls_step","Theta":[[0,0]],"P":[[1,0],[0,1]],"phi":[1,0],"u_hat":[1],"normalization":"printed"}'
  pyjson "$OUT" '[float(x) for x in j["Theta_next"][0]] == [1.0, 0.0] and [[float(x) for x in r] for r in j["P_next"]] == [[0.0, 0.0], [0.0, 1.0]]' |
    grep -qx True || fail "magnetic_rls_step printed ($path): $OUT"
done
ev_bad 'R_U[0]' '{"component":"magnetic_retrospective_control","H":[[2]],"z":[1],"u_prev":[0],"R_Z":[1],"R_U":[0]}'
ev_bad z '{"component":"magnetic_retrospective_control","H":[[2],[1]],"z":[1],"u_prev":[0],"R_Z":[1,1],"R_U":[1]}'
ev_bad H '{"component":"magnetic_retrospective_control","H":[],"z":[1],"u_prev":[0],"R_Z":[1],"R_U":[1]}'
ev_bad 'H[1]' '{"component":"magnetic_retrospective_control","H":[[2],[1,3]],"z":[1,1],"u_prev":[0],"R_Z":[1,1],"R_U":[1]}'
ev_bad P '{"component":"magnetic_rls_step","Theta":[[0,0]],"P":[[1,0]],"phi":[1,0],"u_hat":[1]}'
ev_bad normalization '{"component":"magnetic_rls_step","Theta":[[0,0]],"P":[[1,0],[0,1]],"phi":[1,0],"u_hat":[1],"normalization":"literal"}'
# The unknown-component error lists every component.
printf '%s' '{"component":"nope"}' > "$TMP/req.json"
expect_error 2 component "$RCAC" eval --request "$TMP/req.json"
case "$ERR" in *"plant, performance, rcac_step, igrf, orbit, dipole_allocation"*) ;; *) fail "unknown component message: $ERR" ;; esac
# --help lists the components.
expect_status 0 "$RCAC" eval --help
for word in plant performance rcac_step igrf orbit dipole_allocation magnetic_plant magnetic_retrospective_control magnetic_rls_step decimal_year geodetic epoch_jd dipole_Am2; do
  printf '%s' "$OUT" | grep -q -- "$word" || fail "rcac eval --help lacks '$word'"
done
echo "eval_magnetic.sh: ok"
