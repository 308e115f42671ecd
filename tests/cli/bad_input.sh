# Bad input: every case gives exit 2, one stderr line 'rcac: error: <field>: <reason>', and no
# output file (each run asks for --out into a fresh directory, which must not exist afterwards).
# Usage: bash bad_input.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

n=0
# bad FIELD ARGS...: `rcac run ARGS --out DIR` must fail with FIELD and leave no DIR.
bad() {
  local field=$1; shift
  n=$((n + 1))
  local dir="$TMP/out$n"
  expect_error 2 "$field" "$RCAC" run "$@" --out "$dir"
  [ ! -e "$dir" ] || fail "partial output left in $dir for: $*"
  [ -z "$OUT" ] || fail "stdout not empty for: $* :: $OUT"
}

bad scenario --scenario no-such-scenario
bad scenario --scenario "$TMP/missing.json"
bad nosuch_key --set nosuch_key=1
bad options.covariance_updat --set options.covariance_updat=literal
bad options.covariance_update --set options.covariance_update=sideways
bad n_c --set 'n_c="two"'
bad n_c --set n_c=2.5
bad n_c --set n_c=0
bad k_w --set k_w=-1
bad sample_time_s --set sample_time_s=0
bad sample_time_s --set sample_time_s=-0.1
bad duration_s --set duration_s=1.05
bad duration_s --set duration_s=0
bad J_B_kgm2 --set 'J_B_kgm2=[[1,0,0],[0,-1,0],[0,0,1]]'
bad J_B_kgm2 --set 'J_B_kgm2=[[10,0,0],[0,1,0],[0,0,1]]'
bad J_B_kgm2 --set 'J_B_kgm2=[[10,1,0],[0,9,0],[0,0,5]]'
bad J_B_kgm2 --set 'J_B_kgm2=[[10,0],[0,9]]'
bad a --set 'a=[1,1,3]'
bad a --set 'a=[1,-2,3]'
bad command_attitude.axis --set 'command_attitude.axis=[0,0,0]'
bad initial_attitude.axis --set 'initial_attitude.axis=[0,0,0]'
bad eta_Theta --set eta_Theta=0
bad wheels[1].spin_rad_s --set 'wheels[1].spin_rad_s=-5'
bad --set --set duration_s
bad a --set 'a=[1,2,3'
bad path --path slow
bad precision --precision quad
bad precision --path fast --precision mp50
bad tolerance --tolerance -1
bad tolerance --tolerance abc
bad tolerance --tolerance nan
bad tolerance --tolerance 1e-25                       # below long double's epsilon: cannot be met
bad tolerance --path fast --tolerance 1e-17
bad integrator_tolerance --set integrator_tolerance=1e-20

# Scenario files: wrong JSON type, non-finite number, malformed JSON, unknown key.
printf '{"duration_s": "long"}\n' > "$TMP/type.json"
bad duration_s --scenario "$TMP/type.json"
printf '{"duration_s": 1e999}\n' > "$TMP/inf.json"
bad duration_s --scenario "$TMP/inf.json"
printf '{"J_B_kgm2": [[10,0,0],[0,NaN,0],[0,0,5]]}\n' > "$TMP/nan.json"
bad scenario --scenario "$TMP/nan.json"
printf '{"duration_s": 10,\n' > "$TMP/trunc.json"
bad scenario --scenario "$TMP/trunc.json"
printf '{"wheels": [{"alfa_kgm2": 0.02}, {}, {}, {}]}\n' > "$TMP/key.json"
bad 'wheels[0].alfa_kgm2' --scenario "$TMP/key.json"
printf '{"duration_s": 10, "duration_s": 20}\n' > "$TMP/dup.json"
bad duration_s --scenario "$TMP/dup.json"
printf '[1, 2]\n' > "$TMP/array.json"
bad scenario --scenario "$TMP/array.json"

# Unwritable output directory: a path below a regular file (also fails for root).
touch "$TMP/afile"
expect_error 2 out "$RCAC" run --set duration_s=1 --out "$TMP/afile/sub"
expect_error 2 out "$RCAC" run --set duration_s=1 --out "$TMP/afile"
[ -f "$TMP/afile" ] && [ ! -s "$TMP/afile" ] || fail "the file given as --out was changed"
if [ "$(id -u)" -ne 0 ]; then  # permission bits bind only non-root users
  mkdir "$TMP/ro" && chmod 555 "$TMP/ro"
  expect_error 2 out "$RCAC" run --set duration_s=1 --out "$TMP/ro/x"
  [ -z "$(ls -A "$TMP/ro")" ] || fail "files left in the read-only dir"
fi

# scenario show: same errors.
expect_error 2 scenario "$RCAC" scenario show nope
expect_error 2 n_c "$RCAC" scenario show nominal --set n_c=0

# golden generate: bad options leave no directory.
expect_error 2 Theta-steps "$RCAC" golden generate --scenario nominal --precision long-double --duration 1 --Theta-steps 3,x --out "$TMP/g1"
[ ! -e "$TMP/g1" ] || fail "golden left a directory"
expect_error 2 Theta-steps "$RCAC" golden generate --scenario nominal --precision long-double --duration 1 --Theta-steps 11 --out "$TMP/g2"
if have_mp; then
  expect_error 2 certify-precision "$RCAC" golden generate --scenario nominal --precision mp50 --duration 1 --certify-precision long-double --out "$TMP/g3"
fi
expect_error 2 duration_s "$RCAC" golden generate --scenario nominal --precision long-double --duration 0.55555 --out "$TMP/g4"
for d in g2 g3 g4; do [ ! -e "$TMP/$d" ] || fail "golden left $d"; done
echo "bad_input.sh: ok ($n run cases)"
