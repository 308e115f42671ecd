# Sweep points against the independent Python implementation (oracles/sgcmg/rcac_closed_loop.py,
# written from the equations, not from this code; NumPy + SciPy RK45 at rtol 1e-10): points of the
# passthrough sweep (no noise), of the angle sweep with its noise turned off, and noisy points: the
# angle sweep, the misalignment sweep, 3 points of the inertia grid (diag(20, 20, 20), which never
# settles, agrees to 4.1e-7) and the rotated-inertia sweep (J_B ← R(ψ, e)ᵀ J_B R(ψ, e),
# e = [1 1 1], 300 s; points ψ = −90° and 90°, which tell this convention from R J_B Rᵀ) with their
# default noise (σ = 0.1 rad/s, seed 1), which the Python implementation draws from its own copy of
# the documented stream (bit for bit the same normals: noise_independent.sh). Each must give the
# same settling time (a sample time), and the same final error and min singular value of B_CMG to
# the agreement two integrators at rtol 1e-10 allow through the closed loop (measured: up to 1e-7
# and 2e-8 relative without noise, 4.4e-9 and 2.4e-9 with it; rotated inertia −90° / 90°: final
# error 5.4e-10 / 2.4e-9, min sv 1.7e-11 / 9.5e-13; bounds 1e-6, with an absolute floor of 1e-7 deg
# for the final error, and 1e-5; 1e-5 for the final error of a point that never settles, where the
# Python side's own result depends on the BLAS that NumPy loads, see check()).
# Not compared: the misalignment point −40° about e₃ (never settles, σ_min 0.237 at 31.9 s): there
# the closed loop amplifies integrator error about 1e5-fold, so rcac fast (76.0765°), Python
# (76.0752°) and rcac reference in mp50 (76.07748°) differ at 1e-5 at rtol 1e-10 and both
# approach the mp50 value as their tolerances tighten.
# Usage: bash sweep_independent.sh RCAC SOURCE_DIR   (needs Debian's python3-numpy and python3-scipy)
set -u
source "$2/tests/cli/common.sh"
PY=/usr/bin/python3
export OPENBLAS_NUM_THREADS=1  # where NumPy loads OpenBLAS: the same sums in every run
$PY -c 'import numpy, scipy' 2>/dev/null || fail "needs /usr/bin/python3 with numpy and scipy (scripts/setup.sh installs them)"
INDEPENDENT="$SRC/oracles/sgcmg/rcac_closed_loop.py"

expect_status 0 "$RCAC" sweep passthrough --step 10 --jobs 2 --out "$TMP/pass"
expect_status 0 "$RCAC" sweep angle-sweep --step 120 --set omega_noise_std_rad_s=0 --jobs 2 --out "$TMP/angle"
expect_status 0 "$RCAC" sweep angle-sweep --step 120 --jobs 2 --out "$TMP/angle_noisy"
expect_status 0 "$RCAC" sweep misalignment --step 20 --jobs 2 --out "$TMP/misalignment"
expect_status 0 "$RCAC" sweep rotated-inertia --step 90 --jobs 2 --out "$TMP/rotated"
expect_status 0 "$RCAC" sweep inertia-grid --step 10 --jobs 2 --out "$TMP/inertia"

$PY - "$TMP" "$INDEPENDENT" <<'EOF' || fail "sweep points differ from the independent implementation"
import csv, json, math, subprocess, sys
from concurrent.futures import ThreadPoolExecutor
tmp, independent = sys.argv[1], sys.argv[2]

def table(name):
    return list(csv.DictReader(l for l in open(f"{tmp}/{name}/table.csv") if not l.startswith("#")))

def python_run(*args):
    out = subprocess.run([sys.executable, independent, "--json", *args], check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])

def check(row, res, label):
    ts = float(row["settling_time_s"])
    ts_py = res["settling_time_s"]
    # The same sample: t_k is k h in the C++ (24.900000000000002) and round(k h, 12) in Python (24.9).
    ok = (math.isnan(ts) and ts_py is None) or (ts_py is not None and abs(ts - ts_py) < 1e-9)
    fe, fe_py = float(row["final_error_deg"]), res["final_error_deg"]
    sv, sv_py = float(row["min_singular_value"]), res["min_sigma_B_cmg"]
    dfe, dsv = abs(fe - fe_py) / max(abs(fe_py), 1e-12), abs(sv - sv_py) / max(abs(sv_py), 1e-12)
    print(f"{label}: settling {ts} / {ts_py}, final error {fe:.3g} deg (rel diff {dfe:.1e}), min sv rel diff {dsv:.1e}")
    # Final errors below 1e-7 deg (2e-9 rad) are below what two integrators at rtol 1e-10 resolve
    # after a 50 s closed loop (e.g. 6.28e-10 / 6.10e-10 deg at -60 deg about e3): an absolute floor.
    # A run that never settles tumbles, and its final error carries the Python side's own rounding,
    # amplified: for diag(20, 20, 20) NumPy's result moves by 4.0e-6 relative between the reference
    # BLAS and OpenBLAS (156.83316263 / 156.83378408 deg; both are what Debian's numpy may load),
    # measured with `[LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/blas:/usr/lib/x86_64-linux-gnu/lapack]
    # python3 oracles/sgcmg/rcac_closed_loop.py --json --scenario inertia-grid --inertia 20,20,20`
    # on a machine with both installed (the variable selects the reference BLAS),
    # so such a point is held to 1e-5, the others to 1e-6.
    rel = 1e-5 if math.isnan(ts) and ts_py is None else 1e-6
    return ok and abs(fe - fe_py) <= rel * abs(fe_py) + 1e-7 and dsv <= 1e-5

cases = []  # (sweep row, arguments of the Python run, label)
rows = table("pass")
assert len(rows) == 9, len(rows)  # step 10 kg m^2: 1 + 1 + 2 + 5 points
for r in rows:
    l = (r["lambda1_kgm2"], r["lambda2_kgm2"], r["lambda3_kgm2"])
    cases.append((r, ["--scenario", "passthrough", "--inertia", ",".join(l)], "passthrough diag(%s)" % ", ".join(l)))
axes = {"111": "1,1,1", "e1": "1,0,0", "e2": "0,1,0", "e3": "0,0,1"}
for name, noise in (("angle", ["--no-noise"]), ("angle_noisy", [])):
    for r in table(name):
        if r["command_angle_deg"] == "-60":
            cases.append((r, ["--scenario", "angle-sweep", f"--command=-60,{axes[r['axis']]}", *noise],
                          f"angle sweep -60 deg about {r['axis']}" + (", noisy" if not noise else ", no noise")))
picked = {("111", "-40"), ("e1", "-40"), ("e2", "-20"), ("e3", "20")}  # e1 -40: never settles, sigma_min 0.52
rows = table("misalignment")
assert len(rows) == 16, len(rows)  # step 20 deg: -40, -20, 0, 20 about four axes
for r in rows:
    if (r["axis"], r["misalignment_angle_deg"]) in picked:
        cases.append((r, ["--scenario", "misalignment", f"--misalignment={r['misalignment_angle_deg']},{axes[r['axis']]}"],
                      f"misalignment {r['misalignment_angle_deg']} deg about {r['axis']}, noisy"))
rows = table("rotated")
assert [r["inertia_rotation_deg"] for r in rows] == ["-180", "-90", "0", "90", "180"], rows
for r in rows:
    if r["inertia_rotation_deg"] in ("-90", "90"):  # 300 s each (about 8 s in Python)
        cases.append((r, ["--scenario", "rotated-inertia", f"--inertia-rotation={r['inertia_rotation_deg']}"],
                      f"rotated inertia {r['inertia_rotation_deg']} deg about 111, noisy"))
rows = table("inertia")
assert len(rows) == 9, len(rows)  # the passthrough grid, with the inertia grid's noise and command
for r in rows[::3]:  # 3 of the 9 noisy points
    l = (r["lambda1_kgm2"], r["lambda2_kgm2"], r["lambda3_kgm2"])
    cases.append((r, ["--scenario", "inertia-grid", "--inertia", ",".join(l)], "inertia grid diag(%s), noisy" % ", ".join(l)))
assert len(cases) == 9 + 4 + 4 + 4 + 2 + 3, len(cases)
with ThreadPoolExecutor(max_workers=2) as pool:  # two Python processes at a time
    results = list(pool.map(lambda c: python_run(*c[1]), cases))
ok = True
for (r, _, label), res in zip(cases, results):
    ok &= check(r, res, label)
sys.exit(0 if ok else 1)
EOF
echo "sweep_independent.sh: ok"
