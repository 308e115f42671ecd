# examples/interval-bounds: the Python and Octave error bounds against the certified enclosures
# pass for the right implementations and fail, with a certain lower bound on the error, for the
# wrong variants. Skipped (77) when rcac has no interval precision (no libmpfi-dev at configure).
# Usage: bash interval_bounds.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"
RCAC=$(realpath "$RCAC")
echo '{"component":"orbit","t_s":0}' | "$RCAC" eval --precision interval >/dev/null 2>&1 ||
  { echo "SKIP: rcac built without --precision interval"; exit 77; }
EX="$SRC/examples/interval-bounds"
PY=$(dirname "$RCAC")/../python  # the build's Python module, with the Python that has NumPy
PYTHON=
for p in /usr/bin/python3 python3; do
  PYTHONPATH="$PY" "$p" -c "import rcac" 2>/dev/null && { PYTHON=$p; break; }
done
[ -n "$PYTHON" ] || fail "no python3 imports the module rcac from $PY"
expect_status 0 env PYTHONPATH="$PY" "$PYTHON" "$EX/bound_error.py"
printf '%s' "$OUT" | grep -q "^ok: 200 dipole allocations" || fail "bound_error.py: $OUT"
expect_status 1 env PYTHONPATH="$PY" WRONG_VARIANT=1 "$PYTHON" "$EX/bound_error.py"
printf '%s' "$OUT" | grep -q "its error is at least" || fail "bound_error.py wrong variant: $OUT"
if command -v octave-cli >/dev/null; then
  cd "$EX" || fail "no $EX"
  expect_status 0 env RCAC="$RCAC" octave-cli --no-gui --norc bound_error.m
  printf '%s' "$OUT" | grep -q "^ok: 100 performance evaluations" || fail "bound_error.m: $OUT"
  OUT=$(env RCAC="$RCAC" WRONG_VARIANT=1 octave-cli --no-gui --norc bound_error.m 2>&1); STATUS=$?
  [ "$STATUS" -ne 0 ] || fail "the wrong Octave variant passed: $OUT"
  printf '%s' "$OUT" | grep -q "its error is at least" || fail "bound_error.m wrong variant: $OUT"
else
  echo "note: no octave-cli; bound_error.m not run"
fi
echo "interval_bounds: ok"
