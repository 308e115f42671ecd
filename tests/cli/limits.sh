# Limits checked up front: an absurd input is refused before any work, with exit 2, one
# line naming the field and saying what the input would need, and nothing written: n_c = 10^6 (the
# memory P would take), a year of samples (the trace it would write), a tolerance below what mp100
# resolves, an output directory on a full or a read-only file system (tmpfs mounts, as root; the
# disk cases are skipped with a message where mounting is not allowed).
# Usage: bash limits.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

expect_error 2 n_c "$RCAC" run --path fast --set n_c=1000000 --out "$TMP/nc"
printf '%s' "$ERR" | grep -q "P 4.4e+07 x 4.4e+07, which takes 1.55e+16 bytes (15.5 PB)" || fail "n_c: $ERR"
expect_error 2 n_c "$RCAC" run --path fast --scenario M2R-arbitrary-decentralized --set n_c=1000000
printf '%s' "$ERR" | grep -q "3 blocks of 3e+06 x 3e+06" || fail "System B n_c: $ERR"
expect_error 2 duration_s "$RCAC" run --path fast --set duration_s=31536000 --out "$TMP/year"
printf '%s' "$ERR" | grep -q "3.154e+08 samples of sample_time_s = 0.1 s, more than the limit of 1e8: its trace alone would be about .* GB" ||
  fail "duration: $ERR"
expect_error 2 duration_s "$RCAC" golden generate --scenario nominal --precision long-double --duration 31536000 --out "$TMP/gyear"
if have_mp; then
  expect_error 2 tolerance "$RCAC" run --precision mp100 --tolerance 1e-120 --out "$TMP/tol"
  printf '%s' "$ERR" | grep -q "below the resolution of mp100 (epsilon 5.71e-101)" || fail "tolerance: $ERR"
else
  expect_error 2 tolerance "$RCAC" run --precision long-double --tolerance 1e-30 --out "$TMP/tol"
fi
for d in nc year gyear tol; do [ ! -e "$TMP/$d" ] || fail "$d: $TMP/$d was created"; done

# A full and a read-only file system (64 kB tmpfs).
mkdir -p "$TMP/full" "$TMP/ro"
if mount -t tmpfs -o size=64k tmpfs "$TMP/full" 2>/dev/null && mount -t tmpfs -o ro,size=64k tmpfs "$TMP/ro" 2>/dev/null; then
  trap 'umount "$TMP/full" "$TMP/ro" 2>/dev/null; rm -rf "$TMP"' EXIT
  expect_error 2 out "$RCAC" run --path fast --out "$TMP/full/run"
  printf '%s' "$ERR" | grep -q "free on its file system; the output needs about [0-9.e+]* bytes" || fail "full disk: $ERR"
  expect_error 2 out "$RCAC" golden generate --scenario nominal --precision double --certify-precision none --out "$TMP/full/golden"
  expect_error 2 out "$RCAC" sweep angle-sweep --out "$TMP/full/sweep"
  [ -z "$(ls -A "$TMP/full")" ] || fail "full disk: left $(ls -A "$TMP/full")"
  expect_error 2 out "$RCAC" run --path fast --out "$TMP/ro/run"
  printf '%s' "$ERR" | grep -q "Read-only file system" || fail "read-only: $ERR"
  expect_error 2 out "$RCAC" sweep misalignment --out "$TMP/ro/sweep"
  # A small output still fits: the check is against what the output needs, not a fixed margin.
  expect_status 0 "$RCAC" run --path fast --set duration_s=1 --out "$TMP/full/small"
  [ -s "$TMP/full/small/trace.csv" ] || fail "a 1 s trace should fit in 64 kB"
  umount "$TMP/full" "$TMP/ro"
else
  echo "limits: mounting a tmpfs is not allowed here; the full and read-only disk cases are skipped"
fi
echo "limits: ok"
