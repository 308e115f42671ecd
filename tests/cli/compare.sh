# `rcac compare`: exit 0 within tolerance, 1 beyond it, 2 unreadable input; traces written by another
# program (columns in another order, extra columns, other number formats) are accepted.
# Usage: bash compare.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

expect_status 0 "$RCAC" run --set duration_s=2 --out "$TMP/ref"
expect_status 0 "$RCAC" run --path fast --set duration_s=2 --out "$TMP/fast"
R="$TMP/ref/trace.csv"
expect_status 0 "$RCAC" compare "$R" "$R" --rtol 0 --atol 0
printf '%s\n' "$OUT" | grep -q "within tolerance" || fail "verdict: $OUT"
# Reference path vs fast path: agree to ~1e-9 over 2 s, not to 1e-14.
expect_status 0 "$RCAC" compare "$R" "$TMP/fast/trace.csv" --rtol 1e-6 --atol 1e-9
expect_status 1 "$RCAC" compare "$R" "$TMP/fast/trace.csv" --rtol 1e-14 --atol 0
# --json report.
expect_status 1 "$RCAC" compare "$R" "$TMP/fast/trace.csv" --rtol 1e-14 --atol 0 --json
python3 -c '
import json, sys
j = json.loads(sys.argv[1])
assert j["within_tolerance"] is False and j["rows_compared"] == 21
c = {ch["column"]: ch for ch in j["channels"]}
assert "k" not in c and "u_1" in c and c["u_1"]["digits_of_agreement"] > 8
assert any(ch["first_row_beyond_tol"] >= 0 for ch in j["channels"])
' "$OUT" || fail "compare --json: $OUT"

# Another program's trace: reversed column order, an extra column, %.10e numbers, no comments.
python3 - "$R" "$TMP/other.csv" <<'PY'
import sys
rows = [l.strip().split(",") for l in open(sys.argv[1]) if l.strip() and not l.startswith("#")]
cols = rows[0][::-1] + ["my_extra"]
with open(sys.argv[2], "w") as f:
    f.write(",".join(cols) + "\r\n")
    for r in rows[1:]:
        vals = ["%.15e" % float(v) if v not in ("nan", "inf", "-inf") else v for v in r[::-1]]
        f.write(",".join(vals + ["42"]) + "\r\n")
PY
expect_status 0 "$RCAC" compare "$R" "$TMP/other.csv" --rtol 1e-12 --atol 1e-15
# Column subset; a perturbed value beyond tolerance is located.
sed '12s/^\([^,]*,[^,]*,\)\([^,]*\)/\10.5/' "$R" > "$TMP/bad.csv"
expect_status 1 "$RCAC" compare "$R" "$TMP/bad.csv" --columns R_B_11,R_B_12
printf '%s\n' "$OUT" | grep -q "NOT within tolerance" || fail "verdict: $OUT"
expect_status 0 "$RCAC" compare "$R" "$TMP/bad.csv" --columns omega_1_rad_s,u_1
# Fewer rows (a run that stopped early) or a missing column: not within tolerance.
head -n 10 "$R" > "$TMP/short.csv"
expect_status 1 "$RCAC" compare "$R" "$TMP/short.csv"
cut -d, -f1-5 "$R" > "$TMP/narrow.csv"
expect_status 1 "$RCAC" compare "$R" "$TMP/narrow.csv"
printf '%s\n' "$OUT" | grep -qi "missing" || fail "missing column not reported: $OUT"

# Unreadable input: exit 2, one line.
expect_error 2 trace "$RCAC" compare "$R" "$TMP/nope.csv"
expect_error 2 trace "$RCAC" compare "$TMP/nope.csv" "$R"
head -c 2000 "$R" > "$TMP/trunc.csv"
expect_error 2 trace "$RCAC" compare "$R" "$TMP/trunc.csv"
sed '5s/,0,/,zero,/' "$R" > "$TMP/text.csv"
expect_error 2 trace "$RCAC" compare "$R" "$TMP/text.csv"
expect_error 2 columns "$RCAC" compare "$R" "$R" --columns R_B_11,no_such_column
expect_error 2 rtol "$RCAC" compare "$R" "$R" --rtol=-1
expect_error 2 usage "$RCAC" compare "$R" "$R" --rtol abc
echo "compare.sh: ok"
