#!/usr/bin/env bash
# Can the tests fail? Applies one deliberate error at a time to a copy of the sources, rebuilds the
# test meant to catch it, and reports whether it failed (it must). Not part of the default suite:
#   bash tools/mutation_check.sh            # all mutations (a cold build of the targets first; then minutes each)
#   bash tools/mutation_check.sh B2-sign    # one
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d /tmp/rcac-mutation.XXXXXX)
trap 'rm -rf "$work"' EXIT
git -C "$root" archive HEAD | tar -x -C "$work"
cmake -S "$work" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null

# name | file | sed expression | test target | test command (run from the build dir)
mutations=(
  "B2-sign|reference/include/rcac/reference/systems/sgcmg/plant.hpp|s/O \* (e2x \* Ji - Ji \* e2x) \* O.transpose() \* omega/O * (Ji * e2x - e2x * Ji) * O.transpose() * omega/|test_reference_rotation_plant|./tests/test_reference_rotation_plant"
  "gyroscopic-sign|reference/include/rcac/reference/systems/sgcmg/plant.hpp|s/const Vec3<T> rhs = -omega.cross/const Vec3<T> rhs = omega.cross/|test_reference_rotation_plant|./tests/test_reference_rotation_plant"
  "drop-P-symmetrization|reference/include/rcac/reference/rls.hpp|s/P = ((P + P.transpose()) \/ T(2)).eval();//|proof_literal_covariance|./proofs_checks/proof_literal_covariance"
  "P-update-half|reference/include/rcac/reference/rls.hpp|s/P = (P - U \* G.solve(MatX<T>(U.transpose()))).eval();/P = (P - U * G.solve(MatX<T>(U.transpose())) \/ T(2)).eval();/|test_reference_performance_rcac|./tests/test_reference_performance_rcac --gtest_filter=*/long_double.*"
  "S-index|reference/include/rcac/reference/performance.hpp|s/S += a(i) \* (R_tilde.transpose() \* ei).cross(ei);/S += a(i) * (R_tilde * ei).cross(ei);/|proof_math|./proofs_checks/proof_math"
  "igrf-east-sign|reference/include/rcac/reference/systems/magnetic/igrf.hpp|s/    B_phi += ratio_pow \* sum_phi;/    B_phi -= ratio_pow * sum_phi;/|proof_magnetic|./proofs_checks/proof_magnetic"
  "igrf-radial-power|reference/include/rcac/reference/systems/magnetic/igrf.hpp|s/    B_r += ratio_pow \* T(n + 1) \* sum_r;/    B_r += ratio_pow * T(n) * sum_r;/|proof_magnetic|./proofs_checks/proof_magnetic"
  "dipole-torque-sign|reference/include/rcac/reference/systems/magnetic/allocation.hpp|s/return Vec3<T>(m.cross(b));/return Vec3<T>(b.cross(m));/|proof_magnetic|./proofs_checks/proof_magnetic"
  "B1-gyroscopic-sign|reference/include/rcac/reference/systems/magnetic/plant.hpp|s/(J_ \* omega).cross(omega)/omega.cross(J_ * omega)/|test_magnetic_plant|./tests/test_magnetic_plant --gtest_filter=*Long*"
  "dipole-not-held|reference/include/rcac/reference/systems/magnetic/system.hpp|s/    held_dipole_Am2_ = s.dipole_Am2;//|test_magnetic_plant|./tests/test_magnetic_plant --gtest_filter=MagneticLoop.*"
  "field-not-rotated-to-body|reference/include/rcac/reference/systems/magnetic/plant.hpp|s/return R.transpose() \* environment_.field_inertial_nT(t_s);/return R * environment_.field_inertial_nT(t_s);/|test_magnetic_plant|./tests/test_magnetic_plant --gtest_filter=*Long*"
  "refit-regularization|reference/include/rcac/reference/systems/magnetic/rcac.hpp|s/setConstant(T(1) \/ sqrt(P0))/setConstant(T(1) \/ P0)/|test_magnetic_plant|./tests/test_magnetic_plant --gtest_filter=*Refit*"
  "rls-mirror-dropped|reference/include/rcac/reference/systems/magnetic/rcac.hpp|s/    P.row(j).tail(dim - j - 1) = P.col(j).tail(dim - j - 1).transpose();//|test_magnetic_plant|./tests/test_magnetic_plant --gtest_filter=*Rls*"
  "fast-rls-unit-term|fast/src/systems/magnetic/rcac_block.cpp|s/UnitTerm ? 1.0 + phiPphi : phiPphi/UnitTerm ? phiPphi : phiPphi/|test_magnetic_plant|./tests/test_magnetic_plant --gtest_filter=MagneticRcacFast.Rls*"
  "block-regressor-index|reference/include/rcac/reference/systems/magnetic/rcac.hpp|s/= z_\[i + 1\];/= z_[i];/|rcac|./cli/rcac golden verify --precision long-double --samples 20 ../golden/M2R-arbitrary-averaged-2orbits"
  "rls-weight|reference/include/rcac/reference/systems/sgcmg/rcac.hpp|s/-(c.eta_z \/ (c.eta_z + c.eta_u)) \* (z - u_f)/-(z - u_f)/|test_reference_performance_rcac|./tests/test_reference_performance_rcac --gtest_filter=*/long_double.*"
)

status=0
for m in "${mutations[@]}"; do
  IFS='|' read -r name file expr target cmd <<< "$m"
  [ $# -gt 0 ] && [ "$1" != "$name" ] && continue
  cp "$work/$file" "$work/$file.orig"
  sed -i "$expr" "$work/$file"
  if cmp -s "$work/$file" "$work/$file.orig"; then
    echo "MUTATION $name: the sed expression did not change $file (update this script)"; status=1
  elif ! cmake --build "$work/build" -j2 --target "$target" >"$work/build.log" 2>&1; then
    echo "MUTATION $name: does not compile (not a useful mutation)"; status=1
  elif (cd "$work/build" && eval "$cmd") >"$work/run.log" 2>&1; then
    echo "MUTATION $name: NOT CAUGHT by $target"; status=1
  else
    echo "MUTATION $name: caught by $target ($(grep -m1 -E 'FAILED|FAIL ' "$work/run.log" | cut -c1-110))"
  fi
  mv "$work/$file.orig" "$work/$file"
done
exit $status
