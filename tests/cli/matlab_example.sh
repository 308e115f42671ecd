# examples/matlab-crosscheck/crosscheck.m under Debian's Octave, as the guide runs it: the right
# implementation passes against the golden trace and rcac eval; the wrong variant (sign of S) fails.
# Skipped (77) without octave-cli (scripts/setup.sh installs it).
# Usage: bash matlab_example.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"
command -v octave-cli >/dev/null || { echo "SKIP: no octave-cli (scripts/setup.sh installs octave)"; exit 77; }
RCAC=$(realpath "$RCAC")
cd "$SRC/examples/matlab-crosscheck" || fail "no examples/matlab-crosscheck"
expect_status 0 env RCAC="$RCAC" octave-cli --no-gui --norc crosscheck.m
printf '%s' "$OUT" | grep -q "^ok: z agrees with the golden trace and rcac eval" || fail "crosscheck.m: $OUT"
printf '%s' "$OUT" | grep -q "501 samples, 34 columns" || fail "crosscheck.m did not read the golden trace: $OUT"
OUT=$(env RCAC="$RCAC" WRONG_VARIANT=1 octave-cli --no-gui --norc crosscheck.m 2>&1); STATUS=$?
[ "$STATUS" -ne 0 ] || fail "the wrong variant passed: $OUT"
printf '%s' "$OUT" | grep -q "crosscheck: z differs from the trace" || fail "the wrong variant failed for another reason: $OUT"
echo "matlab_example: ok"
