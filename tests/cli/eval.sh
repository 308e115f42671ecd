# `rcac eval`: the three components, in both paths and three precisions, and bad requests.
# Round trip: the RCAC steps re-evaluated through `rcac eval` from the z_k of a trace reproduce the
# u_k of that trace exactly (same code, same precision, decimal strings that round-trip).
# Usage: bash eval.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

expect_status 0 "$RCAC" run --set duration_s=0.8 --out "$TMP/tr"
python3 - "$RCAC" "$TMP/tr/trace.csv" <<'PY' || fail "eval round trips"
import json, math, os, subprocess, sys
rcac, trace = sys.argv[1], sys.argv[2]
MP50 = [("--precision", "mp50")] if os.environ["RCAC_HAVE_MP"] == "1" else []  # not in a -DRCAC_MULTIPRECISION=OFF build

def ev(req, *args):
    p = subprocess.run([rcac, "eval", *args], input=json.dumps(req), capture_output=True, text=True)
    assert p.returncode == 0, (p.returncode, p.stderr)
    lines = p.stdout.splitlines()
    assert len(lines) == 1, "one line of output"
    return json.loads(lines[0])

def close(a, b, rtol=1e-12, atol=1e-14):
    if isinstance(a, list):
        assert len(a) == len(b)
        for x, y in zip(a, b):
            close(x, y, rtol, atol)
        return
    a, b = float(a), float(b)
    assert abs(a - b) <= atol + rtol * abs(b), (a, b)

I = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
c, s = math.cos(0.3), math.sin(0.3)
Rz = [[c, -s, 0], [s, c, 0], [0, 0, 1]]

# ---- plant: R_dot = R omega^x, gimbal_angle_dot = u, J symmetric, B_cmg = omega^x B1 - B2
plant = {"component": "plant", "state": {"R": Rz, "omega": [0.1, -0.2, 0.3], "gimbal_angle": [0.1, 0.2, 0.3, 0.4]},
         "u": [0.01, 0.02, 0.03, 0.04]}
out = {}
for args in [(), ("--path", "fast"), ("--precision", "double")] + MP50:
    r = ev(plant, *args)
    for k in ["R_dot", "omega_dot", "gimbal_angle_dot", "J", "B1", "B2", "B_cmg"]:
        assert k in r, k
    out[args] = r
ref = out[()]
w = [0.1, -0.2, 0.3]
wx = [[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]
Rdot = [[sum(Rz[i][k] * wx[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
close(ref["R_dot"], Rdot)
close(ref["gimbal_angle_dot"], plant["u"])
J = [[float(x) for x in row] for row in ref["J"]]
assert all(abs(J[i][j] - J[j][i]) < 1e-15 for i in range(3) for j in range(3))
B1 = [[float(x) for x in row] for row in ref["B1"]]
B2 = [[float(x) for x in row] for row in ref["B2"]]
Bc = [[sum(wx[i][k] * B1[k][j] for k in range(3)) - B2[i][j] for j in range(4)] for i in range(3)]
close(ref["B_cmg"], Bc)
for args, r in out.items():  # every path and precision agrees
    for k in ref:
        if k in ("path", "precision", "component"):
            continue
        close(r[k], ref[k], 1e-12, 1e-15)
assert isinstance(out[("--path", "fast")]["omega_dot"][0], float)       # double: JSON numbers
assert isinstance(ref["omega_dot"][0], str)                             # long double: strings
assert not MP50 or len(out[("--precision", "mp50")]["omega_dot"][0].lstrip("-0.")) >= 45  # mp50: ~53 digits

# Thruster scenario: no gimbals.
r = ev({"component": "plant", "scenario": "thrusters", "state": {"R": I, "omega": [0.1, -0.2, 0.3]}, "u": [1, 2, 3]})
assert "gimbal_angle_dot" not in r and "B_cmg" not in r and "J" in r
# J omega_dot + omega x J omega = tau with J = diag(10, 25/3, 5)
Jd = [10, 25 / 3, 5]
Jw = [Jd[i] * w[i] for i in range(3)]
cr = [w[1] * Jw[2] - w[2] * Jw[1], w[2] * Jw[0] - w[0] * Jw[2], w[0] * Jw[1] - w[1] * Jw[0]]
close(r["omega_dot"], [(t - x) / j for t, x, j in zip([1, 2, 3], cr, Jd)])

# ---- performance
perf = {"component": "performance", "R_B": Rz, "omega": [0.1, -0.2, 0.3], "R_C": I, "omega_C": [0, 0, 0.1], "id": "p1"}
for args in [(), ("--path", "fast")] + MP50:
    r = ev(perf, *args)
    assert r["id"] == "p1"
    close(r["eigenangle_deg"], 0.3 * 180 / math.pi)
    # a = (1,2,3): S = [a3 R32 - a2 R23, a1 R13 - a3 R31, a2 R21 - a1 R12], s = sum a_i (1 - R_ii)
    close(r["S"], [0, 0, 2 * s - 1 * (-s)])
    close(r["s"], 1 * (1 - c) + 2 * (1 - c))
    close(r["z"], [0.1, -0.2, 0.3 - 0.1, 0, 0, 3 * s, 3 * (1 - c)])
    close(r["R_tilde"], Rz)

# ---- rcac_step, chained from Theta_0 = 0, P_0 = I / eta_Theta over the z_k of the trace
rows = [l.strip().split(",") for l in open(trace) if l.strip() and not l.startswith("#")]
cols, data = rows[0], rows[1:]
zc = [cols.index("z_%d" % i) for i in range(1, 8)]
uc = [cols.index("u_%d" % i) for i in range(1, 5)]
n_th, n_phi = 88, 22
Theta = ["0"] * n_th
# P_0 = I / eta_Theta with eta_Theta the double 0.01 (not exactly 1/100): 1/0.01 to 40 digits, which
# strtold rounds to the long double the simulation computed.
import decimal
decimal.getcontext().prec = 40
p0 = str(1 / decimal.Decimal(0.01))
P = [[p0 if i == j else "0" for j in range(n_th)] for i in range(n_th)]
u_hist = [["0"] * 4, ["0"] * 4]
z_hist = [["0"] * 7, ["0"] * 7]
phi_prev = ["0"] * n_phi
u_prev = ["0"] * 4
for k, row in enumerate(data):
    z = [row[i] for i in zc]
    phi = u_hist[0] + u_hist[1] + z_hist[0] + z_hist[1]
    req = {"component": "rcac_step", "k": k, "Theta": Theta, "P": P, "phi_prev": phi_prev, "u_prev": u_prev,
           "z": z, "phi": phi}
    r = ev(req)
    assert r["u"] == [row[i] for i in uc], (k, r["u"], [row[i] for i in uc])   # bit for bit
    if k == len(data) - 1:  # the fast path's dense update agrees to double precision
        f = ev(req, "--path", "fast")
        close(f["u"], r["u"], 1e-12, 1e-15)
        close(f["Theta_next"], r["Theta_next"], 1e-9, 1e-12)
        close(f["P_next"][3], r["P_next"][3], 1e-9, 1e-9)
        if MP50:
            m = ev(req, "--precision", "mp50")
            close(m["Theta_next"], r["Theta_next"], 1e-12, 1e-14)
    Theta, P = r["Theta_next"], r["P_next"]
    u_prev = r["u"]
    phi_prev = phi
    u_hist = [r["u"], u_hist[0]]
    z_hist = [z, z_hist[0]]
assert any(float(x) != 0 for x in u_prev), "the chain reached k >= k_w"

# mp50: decimal strings are read in 50 digits (not through a double) and written back to 50 digits.
x = "0.12345678901234567890123456789012345678901234567891"
if MP50:
    r = ev({"component": "performance", "R_B": I, "omega": [x, 0, 0], "R_C": I, "omega_C": [0, 0, 0]}, "--precision", "mp50")
    decimal.getcontext().prec = 80
    assert abs(decimal.Decimal(r["omega_tilde"][0]) - decimal.Decimal(x)) < decimal.Decimal("1e-50"), r["omega_tilde"][0]
print("eval ok")
PY

# Bad requests: exit 2, one line naming the field, nothing on stdout.
ev_bad() {  # ev_bad FIELD REQUEST [ARGS...]
  local field=$1 req=$2; shift 2
  printf '%s' "$req" > "$TMP/req.json"
  expect_error 2 "$field" "$RCAC" eval --request "$TMP/req.json" "$@"
  [ -z "$OUT" ] || fail "stdout not empty for $req"
}
P='"state":{"R":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,0,0],"gimbal_angle":[0,0,0,0]}'
ev_bad request ''
ev_bad request '{"component":"plant",'
ev_bad request '[1,2]'
ev_bad component '{"state":{}}'
ev_bad component '{"component":"nope"}'
ev_bad component '{"component":7}'
ev_bad u "{\"component\":\"plant\",$P}"
ev_bad u "{\"component\":\"plant\",$P,\"u\":[1,2,3]}"
ev_bad 'u[1]' "{\"component\":\"plant\",$P,\"u\":[1,\"nan\",3,4]}"
ev_bad 'u[1]' "{\"component\":\"plant\",$P,\"u\":[1,\"inf\",3,4]}"
ev_bad 'u[1]' "{\"component\":\"plant\",$P,\"u\":[1,1e999,3,4]}"
ev_bad 'u[0]' "{\"component\":\"plant\",$P,\"u\":[true,0,3,4]}"
ev_bad 'u[0]' "{\"component\":\"plant\",$P,\"u\":[\"1e5000\",0,3,4]}" --precision long-double
ev_bad 'state.R[2]' '{"component":"plant","state":{"R":[[1,0,0],[0,1,0],[0,0]],"omega":[0,0,0],"gimbal_angle":[0,0,0,0]},"u":[0,0,0,0]}'
ev_bad 'state.R' '{"component":"plant","state":{"R":[[1,0,0],[0,1,0]],"omega":[0,0,0],"gimbal_angle":[0,0,0,0]},"u":[0,0,0,0]}'
ev_bad 'state.gimbal_angle' '{"component":"plant","state":{"R":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,0,0]},"u":[0,0,0,0]}'
ev_bad 'state.gimbal_angle' '{"component":"plant","scenario":"thrusters","state":{"R":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,0,0],"gimbal_angle":[0,0,0,0]},"u":[0,0,0]}'
ev_bad extra "{\"component\":\"plant\",$P,\"u\":[0,0,0,0],\"extra\":1}"
ev_bad u "{\"component\":\"plant\",$P,\"u\":[0,0,0,0],\"u\":[0,0,0,0]}"
ev_bad scenario "{\"component\":\"plant\",\"scenario\":\"nope\",$P,\"u\":[0,0,0,0]}"
ev_bad scenario.n_c "{\"component\":\"plant\",\"scenario\":{\"n_c\":0},$P,\"u\":[0,0,0,0]}"
ev_bad scenario.J_B_kgm2 "{\"component\":\"plant\",\"scenario\":{\"J_B_kgm2\":[[1,0,0],[0,1,0],[0,0,-1]]},$P,\"u\":[0,0,0,0]}"
ev_bad scenario "{\"component\":\"plant\",\"scenario\":5,$P,\"u\":[0,0,0,0]}"
ev_bad R_C '{"component":"performance","R_B":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,0,0],"R_C":"I","omega_C":[0,0,0]}'
ev_bad k '{"component":"rcac_step","k":-1}'
ev_bad k '{"component":"rcac_step","k":1.5}'
ev_bad Theta '{"component":"rcac_step","k":1,"Theta":[0,0]}'
ev_bad precision '{"component":"plant"}' --path fast --precision mp50
ev_bad precision '{"component":"plant"}' --precision mp25
# --lines: every bad request above and good ones between them, one process; each line answered in
# order, a bad one by {"line": N, "error": {"field", "reason"}} naming the same field; exit 2.
timeout 300 python3 - "$RCAC" <<'PY' || fail "eval --lines (or it hung: a streaming answer that never came)"
import json, subprocess, sys
rcac = sys.argv[1]
P = '"state":{"R":[[1,0,0],[0,1,0],[0,0,1]],"omega":[0,0,0],"gimbal_angle":[0,0,0,0]}'
good = '{"component":"plant",%s,"u":[0.1,0,0,0]}' % P
lines = [good, '{"component":"plant",', "", good, '{"component":"plant",%s,"u":[1,"nan",3,4]}' % P,
         '{"component":"nope"}', good, '{"component":"plant","scenario":{"n_c":0},%s,"u":[0,0,0,0]}' % P, good]
fields = {2: "request", 3: "request", 5: "u[1]", 6: "component", 8: "scenario.n_c"}
for args in [(), ("--path", "fast")]:
    p = subprocess.run([rcac, "eval", "--lines", *args], input="\n".join(lines) + "\n", capture_output=True, text=True)
    assert p.returncode == 2, (p.returncode, p.stderr)
    out = [json.loads(l) for l in p.stdout.splitlines()]
    assert len(out) == len(lines), (len(out), p.stdout)
    one = json.loads(subprocess.run([rcac, "eval", *args], input=good, capture_output=True, text=True).stdout)
    for n, r in enumerate(out, 1):
        if n in fields:
            assert r["line"] == n and r["error"]["field"] == fields[n] and r["error"]["reason"], (n, r)
        else:
            assert r == one, (n, r)
    p = subprocess.run([rcac, "eval", "--lines", *args], input=good + "\n" + good, capture_output=True, text=True)
    assert p.returncode == 0 and len(p.stdout.splitlines()) == 2, (p.returncode, p.stdout)  # no final newline needed
    # --jobs: the same lines, byte for byte, in the same order, whatever the number of threads.
    many = "\n".join(lines * 50) + "\n"
    one_thread = subprocess.run([rcac, "eval", "--lines", *args], input=many, capture_output=True, text=True)
    for jobs in ("2", "3"):
        q = subprocess.run([rcac, "eval", "--lines", "--jobs", jobs, *args], input=many, capture_output=True, text=True)
        assert q.returncode == 2 and q.stdout == one_thread.stdout, ("--jobs", jobs, q.returncode, q.stderr)
# Streaming: one line written, its answer read before the next is written (no waiting for more input).
p = subprocess.Popen([rcac, "eval", "--lines", "--jobs", "2", "--path", "fast"], stdin=subprocess.PIPE,
                     stdout=subprocess.PIPE, text=True)
for n in range(3):
    p.stdin.write(good + "\n")
    p.stdin.flush()
    assert json.loads(p.stdout.readline()) == one, n
p.stdin.close()
assert p.wait(timeout=30) == 0
for bad_jobs, field in (("0", "jobs"), ("2", "jobs")):
    args = ["eval", "--jobs", bad_jobs] + (["--lines"] if bad_jobs == "0" else [])
    p = subprocess.run([rcac, *args], input=good, capture_output=True, text=True)
    assert p.returncode == 2 and p.stderr.startswith("rcac: error: jobs: "), (args, p.returncode, p.stderr)
PY
echo "eval.sh: ok"
