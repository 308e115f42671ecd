# rcac compare --plot: a PNG and an SVG of the digits of each family against time are written
# whole; a bad name is refused before any work; a failing python leaves no file and names the field.
# Usage: bash compare_plot.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"
golden="$SRC/golden/nominal/trace.csv"
expect_status 0 "$RCAC" run --scenario nominal --path fast --out "$TMP/fast"
expect_status 0 "$RCAC" compare "$golden" "$TMP/fast/trace.csv" --plot "$TMP/digits.png"
head -c 8 "$TMP/digits.png" | od -An -c | grep -q 'P   N   G' || fail "digits.png is not a PNG"
printf '%s' "$OUT" | grep -q "result: within tolerance" || fail "the report is still printed with --plot: $OUT"
expect_status 0 "$RCAC" compare "$golden" "$TMP/fast/trace.csv" --plot "$TMP/digits.svg"
grep -q "<svg" "$TMP/digits.svg" || fail "digits.svg is not an SVG"
for family in R_B omega_rad_s gimbal_angle_rad u phi_eig_deg min_sv_B_cmg; do
  grep -q "$family" "$TMP/digits.svg" || fail "the legend lacks $family"
done
ls "$TMP" | grep -q '\.tmp\.' && fail "a temporary file was left: $(ls "$TMP")"
# Refused up front: the extension, a missing directory.
expect_error 2 plot "$RCAC" compare "$golden" "$TMP/fast/trace.csv" --plot "$TMP/digits.pdf"
expect_error 2 plot "$RCAC" compare "$golden" "$TMP/fast/trace.csv" --plot "$TMP/no/such/dir/d.png"
# A python that fails: exit 2, field plot, no figure and no temporary left.
expect_error 2 plot env RCAC_PYTHON=/bin/false "$RCAC" compare "$golden" "$TMP/fast/trace.csv" --plot "$TMP/failed.png"
[ ! -e "$TMP/failed.png" ] || fail "a failed plot left $TMP/failed.png"
ls "$TMP" | grep -q '\.tmp\.' && fail "a failed plot left a temporary: $(ls "$TMP")"
echo "compare_plot: ok"
