# tests/cli/common.sh: shared helpers for the tests/cli/*.sh scripts (sourced), and, run directly as
# `bash common.sh RCAC SOURCE_DIR`, the test of the general command line: --help of every command
# (options, units, defaults, exit statuses), --version, usage errors.
# shellcheck shell=bash
set -u
RCAC=${1:?usage: $0 RCAC SOURCE_DIR}
SRC=${2:?usage: $0 RCAC SOURCE_DIR}
if [ -z "${TMP:-}" ]; then
  TMP=$(mktemp -d)
  trap 'rm -rf "$TMP"' EXIT
fi

fail() { echo "FAIL: $*" >&2; exit 1; }
# have_mp: this rcac has the 50- and 100-digit precisions (a -DRCAC_MULTIPRECISION=OFF build, such as
# the instrumented one of tests/toolchains/, has not; rcac --version lists what is built). Python
# blocks read RCAC_HAVE_MP (1 or 0).
have_mp() { [ "$RCAC_HAVE_MP" = 1 ]; }
if "$RCAC" --version 2>/dev/null | grep -q "reference mp50"; then export RCAC_HAVE_MP=1; else export RCAC_HAVE_MP=0; fi
# expect_status WANT CMD...: runs CMD, keeps stdout in $OUT and stderr in $ERR, checks the status.
expect_status() {
  local want=$1; shift
  OUT=$("$@" 2>"$TMP/stderr"); STATUS=$?
  ERR=$(cat "$TMP/stderr")
  [ "$STATUS" -eq "$want" ] || fail "expected exit $want, got $STATUS: $* :: stderr: $ERR"
}
# expect_error STATUS FIELD CMD...: that status and exactly one stderr line 'rcac: error: FIELD: ...'.
expect_error() {
  local want=$1 field=$2; shift 2
  expect_status "$want" "$@"
  local lines
  lines=$(printf '%s\n' "$ERR" | grep -c .)
  [ "$lines" -eq 1 ] || fail "expected one line on stderr, got $lines: $* :: $ERR"
  case "$ERR" in
    "rcac: error: $field: "*) ;;
    *) fail "expected 'rcac: error: $field: ...', got '$ERR' for: $*" ;;
  esac
}
# json_get FILE_OR_TEXT EXPR: python3 expression over j = the parsed JSON (last line of the text).
json_last_line() { printf '%s\n' "$1" | tail -n 1; }
pyjson() {  # pyjson 'TEXT' 'python expression using j'
  python3 -c 'import json,sys; j=json.loads(sys.argv[1]); r=eval(sys.argv[2]); print(r)' "$1" "$2"
}

if [[ "${BASH_SOURCE[0]}" == "$0" ]]; then
  expect_status 0 "$RCAC" --help
  for word in run scenario eval golden compare "Exit status" "0 success" "1 compare" "2 bad usage" "3 run, golden generate: the closed loop diverged" "4 golden verify" "5 internal"; do
    printf '%s' "$OUT" | grep -q -- "$word" || fail "rcac --help lacks '$word'"
  done
  expect_status 0 "$RCAC" run --help
  for word in --scenario --path --precision --set --out --json --tolerance settling "N m s/rad" "Exit status" long-double mp50; do
    printf '%s' "$OUT" | grep -q -- "$word" || fail "rcac run --help lacks '$word'"
  done
  for cmd in "scenario" "scenario show" "scenario list" "eval" "golden" "golden generate" "golden verify" "compare" "sweep"; do
    # shellcheck disable=SC2086
    expect_status 0 "$RCAC" $cmd --help
    printf '%s' "$OUT" | grep -q "Exit status" || fail "rcac $cmd --help lacks the exit statuses"
  done
  expect_status 0 "$RCAC" --version
  printf '%s' "$OUT" | grep -q '^rcac [0-9].*(precisions built: reference long-double, .*fast double)' || fail "--version: $OUT"
  # Without the multiprecision units, mp50 is refused with the option that would build it.
  if ! have_mp; then
    expect_error 2 precision "$RCAC" run --precision mp50
    printf '%s' "$ERR" | grep -q -- "-DRCAC_MULTIPRECISION=OFF" || fail "mp50 refusal: $ERR"
  fi
  # Usage errors: one line, exit 2.
  expect_error 2 usage "$RCAC" nosuchcommand
  expect_error 2 usage "$RCAC" run --nosuchoption
  expect_error 2 usage "$RCAC" compare onlyone.csv
  expect_error 2 usage "$RCAC" golden generate --scenario nominal
  expect_error 2 usage "$RCAC"
  expect_error 2 usage "$RCAC" run --set a=1 b=2
  echo "common.sh: ok"
fi
