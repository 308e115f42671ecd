# The enclosures can fail: a one-character mutation of a formula, made in a throw-away copy of the
# source and built there (rcac only, long double and interval), moves the mutated output's
# enclosures away from the true values (the mp100 values of the unmutated rcac), at every one of 20
# random inputs, while the outputs the mutation does not touch still contain theirs.
#   (1) (A.20) ω̃ = ω − R̃ᵀ ω_C  →  ω + R̃ᵀ ω_C   (performance: omega_tilde and z moved; R_tilde, S not)
#   (2) (B.55) B_SC = −b^× b^× / |b|²  →  −b^× b^× · |b|²  (dipole_allocation: B_SC moved; d_Am2 not)
# ctest label "mutation" (README "Tiers"; .ci/run runs it): some 5 minutes, mostly the build.
# Usage: bash enclosure_mutation.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"
RCAC=$(realpath "$RCAC")
echo '{"component":"orbit","t_s":0}' | "$RCAC" eval --precision interval >/dev/null 2>&1 ||
  { echo "SKIP: rcac built without --precision interval"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The copy: the source tree without build trees or version control.
tar -C "$SRC" --exclude='./build*' --exclude='./.git' -cf - . | tar -C "$work" -xf - || fail "cannot copy the source"

mutate() {  # file, text, replacement: exactly one occurrence, one character changed
  local file=$work/$1
  [ "$(grep -cF -- "$2" "$file")" = 1 ] || fail "mutation site not unique in $1: $2"
  python3 - "$file" "$2" "$3" <<'PY' || fail "mutation of $1 failed"
import sys
path, old, new = sys.argv[1:]
text = open(path, encoding="utf-8").read()
changed = sum(a != b for a, b in zip(old, new)) + abs(len(old) - len(new))
assert changed == 1, f"the mutation changes {changed} characters"
open(path, "w", encoding="utf-8").write(text.replace(old, new, 1))
PY
}
mutate reference/include/rcac/reference/performance.hpp \
  "p.omega_tilde = omega - p.R_tilde.transpose() * omega_C;" "p.omega_tilde = omega + p.R_tilde.transpose() * omega_C;"
mutate reference/include/rcac/reference/systems/magnetic/allocation.hpp \
  "return Mat3<T>(-(bx * bx) / bb);" "return Mat3<T>(-(bx * bx) * bb);"

echo "building the mutated copy (rcac only) ..."
cmake -S "$work" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRCAC_BUILD_TESTS=OFF \
  -DRCAC_MULTIPRECISION=OFF -DRCAC_INTERVAL=ON >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configure"; }
ninja -C "$work/build" rcac >"$work/build.log" 2>&1 || { tail -40 "$work/build.log"; fail "build of the mutated copy"; }

python3 - "$RCAC" "$work/build/cli/rcac" "$SRC/python/tests" <<'PY' || fail "the mutated enclosures were not caught"
import json, random, subprocess, sys
from decimal import Decimal
good, mutated, requests_dir = sys.argv[1:]
sys.path.insert(0, requests_dir)
from enclosure_requests import dipole_allocation, performance  # the enclosure tests' random requests

def ev(rcac, req, precision):
    out = subprocess.run([rcac, "eval", "--precision", precision], input=json.dumps(req), capture_output=True,
                         text=True, check=True).stdout
    return json.loads(out)

def flat(x):
    if isinstance(x, list) and len(x) == 2 and all(isinstance(v, str) for v in x):
        return [(Decimal(x[0]), Decimal(x[1]))]
    if isinstance(x, list):
        return [e for v in x for e in flat(v)]
    return [Decimal(x)] if isinstance(x, str) else []

rng = random.Random(5)
cases = [("performance", performance, ["omega_tilde"], ["R_tilde", "S", "s"]),
         ("dipole_allocation", dipole_allocation, ["B_SC"], ["d_Am2"])]
for name, make, moved, kept in cases:
    for trial in range(20):
        req = make(rng)
        truth = ev(good, req, "mp100")
        enc = ev(mutated, req, "interval")
        for key in moved:  # some entry of the mutated output must lie away from its true value
            outside = sum(1 for (lo, hi), x in zip(flat(enc[key]), flat(truth[key])) if not lo <= x <= hi)
            assert outside >= 1, f"{name} trial {trial}: the mutated {key} still encloses the truth"
        for key in kept:
            for (lo, hi), x in zip(flat(enc[key]), flat(truth[key])):
                assert lo <= x <= hi, f"{name} trial {trial}: unmutated {key} lost its value {x}"
    print(f"mutation caught: {name}: {', '.join(moved)} away from the true values at 20 of 20 inputs; "
          f"{', '.join(kept)} still enclose theirs")
PY
echo "enclosure_mutation: ok"
