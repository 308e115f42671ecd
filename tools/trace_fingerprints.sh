#!/usr/bin/env bash
# Fingerprints of the numbers the project computes, to show that a change of code changes none of
# them: for a fixed list of runs (every built-in scenario in both paths, the errata options, the
# multiprecision paths, eval requests), the SHA-256 of each trace's data rows (the comment and
# header lines are left out, so renaming a column does not change a fingerprint) and of each eval
# response. Usage: tools/trace_fingerprints.sh RCAC_EXECUTABLE OUT_FILE
# Compare two builds with: diff OLD_FILE NEW_FILE
set -uo pipefail
rcac=$1
out=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
: >"$out"
run() {  # name, then rcac run arguments
  local name=$1
  shift
  "$rcac" run "$@" --out "$work/$name" >/dev/null 2>&1
  local status=$?
  if [ -f "$work/$name/trace.csv" ]; then
    printf '%s status=%s %s\n' "$name" "$status" "$(grep -v '^#' "$work/$name/trace.csv" | tail -n +2 | sha256sum | cut -c1-16)" >>"$out"
  else
    printf '%s status=%s no-trace\n' "$name" "$status" >>"$out"
  fi
}
for s in nominal angle-sweep slew inertia-grid rotated-inertia passthrough gimbal-lock thrusters misalignment; do
  run "fast-$s" --scenario "$s" --path fast
  run "ld-$s" --scenario "$s" --path reference
done
for o in options.covariance_update=literal options.covariance_update=joseph options.control_term=unfiltered \
         options.theta_for_control=updated options.adapt_during_wait=false; do
  run "fast-nominal-$o" --scenario nominal --path fast --set "$o"
  run "ld-nominal-$o" --scenario nominal --path reference --set "$o"
done
run fast-thrusters-printed --scenario thrusters --path fast --set options.thruster_h_sign=printed --set duration_s=60
run ld-thrusters-printed --scenario thrusters --path reference --set options.thruster_h_sign=printed --set duration_s=60
run double-nominal --scenario nominal --path reference --precision double
run mp50-nominal-2s --scenario nominal --path reference --precision mp50 --set duration_s=2
run mp50-slew-1s --scenario slew --path reference --precision mp50 --set duration_s=1
run mp100-nominal-0.3s --scenario nominal --path reference --precision mp100 --set duration_s=0.3
# System B: both controllers (and B-3 refit_all) in both paths over a quarter orbit, the 50-digit path over 30 samples.
for s in M2R-arbitrary-averaged M2S-cylinder-decentralized orbit-pd; do
  run "fast-$s" --scenario "$s" --path fast --set duration_s=1400
  run "ld-$s" --scenario "$s" --path reference --set duration_s=1400
done
run fast-M2R-refit-all --scenario M2R-arbitrary-averaged --path fast --set duration_s=1400 --set retrospective_fit=refit_all --set horizon_samples=20
run mp50-M2R-300s --scenario M2R-arbitrary-averaged --path reference --precision mp50 --set duration_s=300
run ld-M2R-refit-all --scenario M2R-arbitrary-averaged --path reference --set duration_s=1400 --set retrospective_fit=refit_all --set horizon_samples=20
