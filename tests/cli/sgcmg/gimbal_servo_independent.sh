# The gimbal-rate servo of ERRATA A-14 (the B₁u̇ term of (A.12) kept, ẇ = (u_k − w)/τ_g) against
# the independent Python implementation (oracles/sgcmg/rcac_closed_loop.py --gimbal-servo-tau: w as
# four more ODE states of SciPy's RK45 at rtol 1e-10, not the closed form the C++ paths use), on the
# nominal scenario at τ_g = 50 ms, both paths of rcac: the same settling sample, the final error to
# 1e-6 relative, the largest gimbal rate max |w(t_k)| to 1e-6 relative, and the inertial momentum of
# (A.B25) conserved in the Python run too (drift < 1e-9 N·m·s). Also: the option is refused when
# negative or not finite, naming the field, and recorded in the manifest (errata A-14).
# Usage: bash gimbal_servo_independent.sh RCAC SOURCE_DIR   (needs Debian's python3-numpy and python3-scipy)
set -u
source "$2/tests/cli/common.sh"
PY=/usr/bin/python3
$PY -c 'import numpy, scipy' 2>/dev/null || fail "needs /usr/bin/python3 with numpy and scipy (scripts/setup.sh installs them)"
INDEPENDENT="$SRC/oracles/sgcmg/rcac_closed_loop.py"
TAU=0.05

for bad in -1 nan inf; do
  expect_error 2 options.gimbal_servo_time_constant_s "$RCAC" run --scenario nominal --path fast \
    --set options.gimbal_servo_time_constant_s=$bad
done
expect_error 2 options.gimbal_servo_time_constant_s "$RCAC" run --scenario thrusters --path fast \
  --set options.gimbal_servo_time_constant_s=0.01
expect_error 2 options.gimbal_servo_B1_term "$RCAC" run --scenario nominal --path fast \
  --set options.gimbal_servo_B1_term=maybe

expect_status 0 "$RCAC" run --scenario nominal --path fast --set options.gimbal_servo_time_constant_s=$TAU \
  --out "$TMP/fast" --json
expect_status 0 "$RCAC" run --scenario nominal --path reference --precision long-double \
  --set options.gimbal_servo_time_constant_s=$TAU --out "$TMP/ref" --json
$PY "$INDEPENDENT" --scenario nominal --gimbal-servo-tau $TAU --json > "$TMP/py.json" || fail "the Python run failed"

$PY - "$TMP" "$TAU" <<'PYEOF' || fail "the servo run differs from the independent implementation"
import json, math, sys
tmp, tau = sys.argv[1], float(sys.argv[2])
py = json.loads(open(f"{tmp}/py.json").read().strip().splitlines()[-1])
ok = True
assert py["gimbal_servo_tau_s"] == tau
if py["max_momentum_drift_Nms"] > 1e-9:
    print(f"Python momentum drift {py['max_momentum_drift_Nms']:.2e} N m s"); ok = False
for run in ("fast", "ref"):
    m = json.load(open(f"{tmp}/{run}/manifest.json"))
    r = m["results"]
    assert m["scenario"]["options"]["gimbal_servo_time_constant_s"] == tau, m["scenario"]["options"]
    assert "gimbal_servo_time_constant_s = 0.05" in m["errata"]["A-14"], m["errata"]["A-14"]
    assert "gimbal_rate_4_rad_s" in m["trace_columns"], m["trace_columns"]
    lines = [l for l in open(f"{tmp}/{run}/trace.csv") if l.strip() and not l.startswith("#")]
    head = lines[0].strip().split(",")
    cols = [head.index(f"gimbal_rate_{i}_rad_s") for i in range(1, 5)]
    max_w = max(abs(float(l.split(",")[c])) for l in lines[1:] for c in cols)
    ts, ts_py = r["settling_time_s"], py["settling_time_s"]
    same = (ts is None and ts_py is None) or (ts is not None and ts_py is not None and abs(ts - ts_py) < 1e-9)
    fe, fe_py = r["final_error_deg"], py["final_error_deg"]
    dfe = abs(fe - fe_py) / abs(fe_py)
    dw = abs(max_w - py["max_abs_gimbal_rate_rad_s"]) / py["max_abs_gimbal_rate_rad_s"]
    print(f"{run}: settling {ts} / {ts_py} s, final error {fe:.6g} / {fe_py:.6g} deg (rel {dfe:.1e}), "
          f"max |w| {max_w:.6g} / {py['max_abs_gimbal_rate_rad_s']:.6g} rad/s (rel {dw:.1e})")
    ok = ok and same and dfe <= 1e-6 and dw <= 1e-6
sys.exit(0 if ok else 1)
PYEOF
echo "PASS"
