# The measurement noise (A-10) against the independent Python stream of
# oracles/sgcmg/rcac_closed_loop.py (NoiseStream, written from docs/MODEL.md §3 "Measurement": Python
# ints for xoshiro256** / splitmix64, numpy.longdouble for Box-Muller), bit for bit:
# 1. the standard normals themselves: with k_w beyond the run the controller never acts, so ω stays
#    exactly 0 and the trace's omega_meas_i is the noise sample fl(σ g) = g for σ = 1 (3 normals per
#    sample, k = 0..N, axes 1, 2, 3): 30003 normals for each of four seeds (0, 1, 2^64 - 1, a large
#    one) on the fast path, 1503 on the reference path in long double (the same binary numbers);
# 2. in the closed loop (angle-sweep, σ = 0.1, ω ≠ 0): omega_meas = ω + fl(σ g) exactly, with ω from
#    the trace, at every sample.
# Usage: bash noise_independent.sh RCAC SOURCE_DIR   (needs Debian's python3-numpy)
set -u
source "$2/tests/cli/common.sh"
PY=/usr/bin/python3
$PY -c 'import numpy, scipy' 2>/dev/null || fail "needs /usr/bin/python3 with numpy and scipy (scripts/setup.sh installs them)"

QUIET="angle-sweep --set k_w=100000 --set omega_noise_std_rad_s=1"
for seed in 0 1 18446744073709551615 12345678901234567; do
  # shellcheck disable=SC2086
  expect_status 0 "$RCAC" run --scenario $QUIET --set noise_seed=$seed --set duration_s=1000 --path fast --out "$TMP/fast_$seed"
done
# shellcheck disable=SC2086
expect_status 0 "$RCAC" run --scenario $QUIET --set noise_seed=7 --path reference --out "$TMP/reference_7"
expect_status 0 "$RCAC" run --scenario angle-sweep --path fast --out "$TMP/loop_fast"
expect_status 0 "$RCAC" run --scenario angle-sweep --path reference --precision double --out "$TMP/loop_reference"

$PY - "$TMP" "$SRC/oracles/sgcmg" <<'EOF' || fail "the noise differs from the independent stream"
import csv, sys
import numpy as np
tmp = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from rcac_closed_loop import NoiseStream, PI_L

if np.finfo(np.longdouble).nmant != 63:
    sys.exit("numpy.longdouble is not the x87 80-bit type here; the Box-Muller step needs it")
# The long double literal of pi (3.141592653589793238462643383279502884L): significand
# 0xc90fdaa22168c235, biased exponent 0x4000, i.e. these 10 bytes (little-endian x87 format).
assert PI_L.tobytes()[:10] == bytes.fromhex("35c26821a2da0fc90040"), PI_L.tobytes().hex()

def trace(name):
    return list(csv.DictReader(l for l in open(f"{tmp}/{name}/trace.csv") if not l.startswith("#")))

ok = True
for name, seed in [("fast_0", 0), ("fast_1", 1), ("fast_18446744073709551615", 2**64 - 1),
                   ("fast_12345678901234567", 12345678901234567), ("reference_7", 7)]:
    rows, ns, bad, first = trace(name), NoiseStream(seed), 0, None
    for r in rows:
        for i in (1, 2, 3):
            g = ns.next_gaussian()
            assert float(r[f"omega_{i}_rad_s"]) == 0.0
            if float(r[f"omega_meas_{i}_rad_s"]) != g:
                bad += 1
                first = first or (r["k"], i, r[f"omega_meas_{i}_rad_s"], repr(g))
    print(f"{name} (seed {seed}): {3 * len(rows)} normals, {bad} differ" + (f", first {first}" if bad else ""))
    ok &= bad == 0 and len(rows) > 500

for name in ("loop_fast", "loop_reference"):
    rows, ns, bad = trace(name), NoiseStream(1), 0
    for r in rows:
        for i in (1, 2, 3):
            meas = float(r[f"omega_{i}_rad_s"]) + 0.1 * ns.next_gaussian()
            bad += meas != float(r[f"omega_meas_{i}_rad_s"])
    moving = sum(float(r["omega_1_rad_s"]) != 0.0 for r in rows)
    print(f"{name} (angle-sweep, sigma 0.1): {3 * len(rows)} measured rates, {bad} differ ({moving} samples with omega != 0)")
    ok &= bad == 0 and moving > 400
sys.exit(0 if ok else 1)
EOF
echo "noise_independent.sh: ok"
