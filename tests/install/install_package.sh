# The installed C++ package: installs the build tree to a temporary prefix, checks that
# the installed tree stands alone (every header an installed header includes is installed; no
# source or build path in the exported CMake files; pkg-config links a program), builds
# examples/cpp-crosscheck against that prefix only and runs its suite (must pass), then the same
# example with -DCROSSCHECK_WRONG_VARIANT=ON, which must build and then FAIL in exactly the tests
# that see the wrong B₂ term.
# Usage: bash install_package.sh BUILD_DIR SOURCE_DIR CXX_COMPILER
set -u
BUILD=$(realpath "${1:?usage: $0 BUILD_DIR SOURCE_DIR CXX_COMPILER}")
SRC=$(realpath "${2:?usage: $0 BUILD_DIR SOURCE_DIR CXX_COMPILER}")
CXX=${3:?usage: $0 BUILD_DIR SOURCE_DIR CXX_COMPILER}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
PREFIX=$TMP/prefix EX=$TMP/example
# Only the prefix may provide rcac_attitude.
unset CMAKE_PREFIX_PATH rcac_attitude_DIR PKG_CONFIG_PATH
LAUNCHER=()
if command -v ccache >/dev/null; then
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=$TMP  # paths under the random $TMP hash alike from run to run
fi

cmake --install "$BUILD" --prefix "$PREFIX" >"$TMP/install.log" 2>&1 || { cat "$TMP/install.log"; fail "cmake --install"; }

# ---- the installed tree ----
LIB=$(cd "$PREFIX" && find . -name librcac_fast.a -printf '%h\n' | sed 's#^\./##')  # lib on Debian
[ -n "$LIB" ] || fail "librcac_fast.a not installed"
for f in "$LIB"/librcac_common.a "$LIB"/librcac_scenario.a "$LIB"/librcac_igrf_table.a "$LIB"/librcac_reference.a \
         "$LIB"/pkgconfig/rcac_attitude.pc bin/rcac include/rcac/testing/generators.hpp \
         "$LIB"/cmake/rcac_attitude/rcac_attitudeConfig.cmake "$LIB"/cmake/rcac_attitude/rcac_attitudeConfigVersion.cmake; do
  [ -e "$PREFIX/$f" ] || fail "not installed: $f"
done
"$PREFIX/bin/rcac" --version >/dev/null || fail "installed rcac does not run"
if grep -l -e "$SRC" -e "$BUILD" "$PREFIX/$LIB"/cmake/rcac_attitude/*.cmake "$PREFIX/$LIB/pkgconfig/rcac_attitude.pc"; then
  fail "the exported package names the source or build tree (files above)"
fi
missing=0
while IFS= read -r header; do
  dir=$(dirname "$header")
  while IFS= read -r inc; do
    [ -e "$PREFIX/include/$inc" ] || [ -e "$dir/$inc" ] || { echo "$header includes \"$inc\", not installed" >&2; missing=1; }
  done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$header")
done < <(find "$PREFIX/include" -name '*.hpp')
[ "$missing" -eq 0 ] || fail "installed headers include files that are not installed"

# pkg-config: the static libraries and their dependencies link a program from the prefix alone.
cat >"$TMP/pc_main.cpp" <<'CPP'
#include "rcac/fast/systems/magnetic/field.hpp"
#include "rcac/fast/systems/sgcmg/plant.hpp"
#include "rcac/scenario/scenario.hpp"
#include <cstdio>
int main() {
  const auto plant = rcac::fast::sgcmg::make_cmg_plant(rcac::builtin_scenario("nominal").sgcmg());
  const rcac::fast::magnetic::IgrfField field(2025.0);
  const double B_nT = field.earth_fixed_clenshaw_nT(Eigen::Vector3d(7e6, 0, 0)).norm();
  std::printf("%g %g\n", plant.J_B(0, 0), B_nT);
  return plant.J_B(0, 0) == 10 && B_nT > 1e4 ? 0 : 1;
}
CPP
export PKG_CONFIG_PATH=$PREFIX/$LIB/pkgconfig
# shellcheck disable=SC2046
${LAUNCHER:+ccache} "$CXX" -std=c++17 -O1 $(pkg-config --cflags rcac_attitude) "$TMP/pc_main.cpp" -o "$TMP/pc_main" \
  $(pkg-config --libs rcac_attitude) >"$TMP/pc.log" 2>&1 || { cat "$TMP/pc.log"; fail "pkg-config build"; }
"$TMP/pc_main" >/dev/null || fail "the pkg-config program gave wrong numbers"
unset PKG_CONFIG_PATH

# ---- the example against the prefix ----
configure() {
  cmake -S "$SRC/examples/cpp-crosscheck" -B "$EX" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$CXX" \
    -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
    "${LAUNCHER[@]}" "$@" >"$TMP/configure.log" 2>&1 || { cat "$TMP/configure.log"; fail "configure the example $*"; }
}
configure -DCROSSCHECK_WRONG_VARIANT=OFF
grep -q "^rcac_attitude_DIR:PATH=$PREFIX/$LIB/cmake/rcac_attitude$" "$EX/CMakeCache.txt" ||
  fail "rcac_attitude not found in the prefix: $(grep rcac_attitude_DIR "$EX/CMakeCache.txt")"
cmake --build "$EX" -j 2 >"$TMP/build.log" 2>&1 || { cat "$TMP/build.log"; fail "build the example"; }
# No include or link path into the project's source or build tree (the example's own dir aside).
if sed "s#$SRC/examples/cpp-crosscheck##g" "$EX/compile_commands.json" "$EX"/CMakeFiles/crosscheck_tests.dir/link.txt |
   grep -e "$SRC" -e "$BUILD"; then
  fail "the example's build reaches into the project's tree (lines above)"
fi
"$EX/crosscheck_tests" >"$TMP/good.log" 2>&1 || { cat "$TMP/good.log"; fail "the cross-check suite fails against the installed package"; }
grep -q "independent implementation: correct variant" "$TMP/good.log" || fail "correct variant not built"
ctest --test-dir "$EX" >"$TMP/ctest_good.log" 2>&1 || { cat "$TMP/ctest_good.log"; fail "ctest of the example"; }

# ---- the wrong variant: must build, then fail in the tests that see B₂ (and only those) ----
configure -DCROSSCHECK_WRONG_VARIANT=ON
cmake --build "$EX" -j 2 >"$TMP/build_wrong.log" 2>&1 || { cat "$TMP/build_wrong.log"; fail "the wrong variant did not build (a build error is not a caught error)"; }
"$EX/crosscheck_tests" >"$TMP/wrong.log" 2>&1 && { cat "$TMP/wrong.log"; fail "the suite passes the wrong variant"; }
grep -q "independent implementation: WRONG variant" "$TMP/wrong.log" || fail "the wrong variant was not built"
failed=$(sed -n 's/^\[  FAILED  \] \(CrossCheck\.[A-Za-z]*\) (.*/\1/p' "$TMP/wrong.log" | sort | tr '\n' ' ')
want="CrossCheck.CmgMatricesMatchTheReference CrossCheck.NominalCmgJacobianHasThePublishedColumns CrossCheck.PlantRightHandSideMatchesTheReferenceAndTheFastPath "
[ "$failed" = "$want" ] || { cat "$TMP/wrong.log"; fail "wrong variant: failed tests '$failed', expected '$want'"; }
grep -q "Falsifiable" "$TMP/wrong.log" || fail "wrong variant: no RapidCheck counterexample"
grep -q "^\[       OK \] CrossCheck.PerformanceVariableMatchesTheReference" "$TMP/wrong.log" ||
  fail "wrong variant: the performance variable (no B₂ in it) should still pass"
ctest --test-dir "$EX" >"$TMP/ctest_wrong.log" 2>&1 && fail "ctest of the example passes the wrong variant"
echo "install_package.sh: ok ($(grep -c . "$TMP/good.log") lines of passing output; wrong variant failed: $failed)"
