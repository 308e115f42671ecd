# `rcac scenario list|show`, and the edit cycle: show | modify | run --scenario FILE.
# Usage: bash scenario.sh RCAC SOURCE_DIR
set -u
source "$2/tests/cli/common.sh"

expect_status 0 "$RCAC" scenario list
NAMES=$(printf '%s\n' "$OUT" | awk '{print $1}')
# The built-ins of the two systems, in registration order (a system registered later lists its own after them).
case "$(printf '%s\n' "$NAMES" | tr '\n' ' ')" in "nominal angle-sweep slew inertia-grid rotated-inertia passthrough gimbal-lock gimbal-lock-delta thrusters misalignment orbit-uncontrolled orbit-pd M2R-sphere-averaged M2R-sphere-decentralized M2R-cylinder-averaged M2R-cylinder-decentralized M2R-arbitrary-averaged M2R-arbitrary-decentralized M2S-sphere-averaged M2S-sphere-decentralized M2S-cylinder-averaged M2S-cylinder-decentralized M2S-arbitrary-averaged M2S-arbitrary-decentralized "*) ;;
  *) fail "built-in names: $NAMES" ;;
esac
for n in $NAMES; do
  expect_status 0 "$RCAC" scenario show "$n"
  printf '%s\n' "$OUT" > "$TMP/$n.json"
  python3 -c '
import json, sys
j = json.load(open(sys.argv[1]))
assert j["name"] == sys.argv[2], j["name"]
for k in ["command_attitude", "sample_time_s", "a", "duration_s", "noise_seed", "integrator_tolerance", "system"]:
    assert k in j, k
if j["system"] == "sgcmg":
    for k in ["plant", "J_B_kgm2", "wheels", "n_c", "eta_Theta", "k_w", "options", "omega_noise_std_rad_s"]:
        assert k in j, k
    for k in ["covariance_update", "control_term", "Theta_for_control", "adapt_during_wait", "thruster_h_sign",
              "gimbal_servo_time_constant_s", "gimbal_servo_B1_term"]:
        assert k in j["options"], k
elif j["system"] == "magnetic":
    for k in ["J_kgm2", "inclination_deg", "orbit_period_s", "epoch_utc", "field_noise_std_nT", "dipole_limit_Am2",
              "dipole_clip", "controller"]:
        assert k in j, k
' "$TMP/$n.json" "$n" || fail "scenario show $n"
  # The printed file reads back to the same scenario.
  expect_status 0 "$RCAC" scenario show "$TMP/$n.json"
  [ "$OUT" = "$(cat "$TMP/$n.json")" ] || fail "scenario show $n does not read back identically"
done

# Edit: shorter, Joseph form, another seed; run it from the file.
python3 - "$TMP/nominal.json" "$TMP/edited.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["name"] = "nominal-edited"
j["duration_s"] = 30
j["options"]["covariance_update"] = "joseph"
json.dump(j, open(sys.argv[2], "w"), indent=1)
PY
expect_status 0 "$RCAC" run --scenario "$TMP/edited.json" --json --out "$TMP/edited"
python3 -c '
import json, sys
j = json.loads(sys.argv[1].splitlines()[-1])
assert j["scenario"] == "nominal-edited" and j["steps"] == 301, j
assert j["settling_time_s"] is not None and abs(j["settling_time_s"] - 21.6) < 1.0, j["settling_time_s"]
m = json.load(open(sys.argv[2] + "/manifest.json"))
assert m["scenario"]["options"]["covariance_update"] == "joseph"
assert m["errata"]["A-1"].endswith("joseph")
' "$OUT" "$TMP/edited" || fail "run --scenario FILE"
# The manifest's scenario is itself a scenario file that reproduces the run.
python3 -c 'import json,sys; json.dump(json.load(open(sys.argv[1]))["scenario"], open(sys.argv[2], "w"))' \
  "$TMP/edited/manifest.json" "$TMP/from_manifest.json"
expect_status 0 "$RCAC" run --scenario "$TMP/from_manifest.json" --out "$TMP/again"
grep -v '^#' "$TMP/edited/trace.csv" > "$TMP/a.csv"; grep -v '^#' "$TMP/again/trace.csv" > "$TMP/b.csv"
cmp -s "$TMP/a.csv" "$TMP/b.csv" || fail "re-running the manifest's scenario gives another trace"
# --set on show.
expect_status 0 "$RCAC" scenario show thrusters --set duration_s=7
pyjson "$OUT" 'j["duration_s"] == 7 and j["plant"] == "thrusters" and j["wheels"] == [] or sys.exit(1)' >/dev/null || fail "show --set"
echo "scenario.sh: ok"
