// Properties of rotations (A.33, A.36) and of the SGCMG plant (A.9–A.15, A.B21, A.B25, A.C2),
// over random inputs, in long double and in 50 digits.
#include "property_support.hpp"
#include "rcac/reference/systems/sgcmg/plant.hpp"
#include "rcac/testing/generators.hpp"

namespace rcac {
namespace {
using namespace rcac::reference;
using namespace rcac::reference::sgcmg;
using rcac::testing::ulps;
using std::abs;  // ADL finds the multiprecision overloads; these serve long double
using std::sqrt;

template <class T> class RotationAndPlant : public ::testing::Test {};
TYPED_TEST_SUITE(RotationAndPlant, rcac::testing::ReferenceScalars, rcac::testing::ScalarName);

TYPED_TEST(RotationAndPlant, RodriguesGivesARotationThatFixesItsAxisAndHasEigenangleAbsPhi) {
  using T = TypeParam;
  EXPECT_TRUE(rc::check("R(phi, xi) in SO(3), R xi = xi, eigenangle = |phi|", [] {
    const auto [axis, phi] = *rcac::testing::axis_angle<T>(179);
    const Mat3<T> R = rodrigues(phi, axis);
    const Vec3<T> xi = unit_axis(axis);
    RC_ASSERT((R.transpose() * R - Mat3<T>::Identity()).norm() <= ulps<T>(20));
    RC_ASSERT(abs(R.determinant() - T(1)) <= ulps<T>(20));
    RC_ASSERT((R * xi - xi).norm() <= ulps<T>(20));
    RC_ASSERT(abs(eigenangle_rad(R) - abs(phi)) <= ulps<T>(50));
  }));
}

TYPED_TEST(RotationAndPlant, RodriguesIsTheExponentialOfPhiXiCross) {
  using T = TypeParam;
  // d/dφ R(φ, ξ) = R(φ, ξ) ξ^×, checked by a central difference of step h (error h²/6 |R'''|).
  EXPECT_TRUE(rc::check("dR/dphi = R xi^x", [] {
    const auto [axis, phi] = *rcac::testing::axis_angle<T>(180);
    using std::sqrt;
    const T h = sqrt(sqrt(epsilon<T>()));  // balances truncation h² against rounding ε/h
    const Mat3<T> dR = (rodrigues(T(phi + h), axis) - rodrigues(T(phi - h), axis)) / (T(2) * h);
    const Mat3<T> expected = rodrigues(phi, axis) * cross_matrix(unit_axis(axis));
    RC_ASSERT((dR - expected).norm() <= T(10) * h * h);
  }));
}

template <class T> CmgPlant<T> random_plant() {
  Scenario s = builtin_scenario("nominal");
  s.sgcmg().face_angle_deg = *rc::gen::inRange(10, 80);
  CmgPlant<T> p = make_cmg_plant<T>(s.sgcmg());
  p.J_B = *rcac::testing::inertia<T>(1, 30);
  return p;
}

TYPED_TEST(RotationAndPlant, GimbalOrientationsAreRotations) {
  using T = TypeParam;
  EXPECT_TRUE(rc::check("O_i(gimbal angle) in SO(3) (A.32)", [] {
    const CmgPlant<T> p = random_plant<T>();
    const VecX<T> gimbal_angle = *rcac::testing::vector<T>(4, 7);
    const CmgMatrices<T> m = cmg_matrices(p, gimbal_angle, Vec3<T>::Zero().eval());
    for (const Mat3<T>& O : m.O) {
      RC_ASSERT((O.transpose() * O - Mat3<T>::Identity()).norm() <= ulps<T>(50));
      RC_ASSERT(abs(O.determinant() - T(1)) <= ulps<T>(50));
    }
  }));
}

TYPED_TEST(RotationAndPlant, B1DoesNotDependOnTheGimbalAngles) {
  using T = TypeParam;
  // (A.B21): column i of B₁ is −β_i C_i R(θ_i, e₂) e₂ = −β_i C_i e₂, whatever the gimbal angle θ_i.
  EXPECT_TRUE(rc::check("B1(gimbal angles) = B1(other gimbal angles)", [] {
    const CmgPlant<T> p = random_plant<T>();
    const VecX<T> gimbal_a = *rcac::testing::vector<T>(4, 7), gimbal_b = *rcac::testing::vector<T>(4, 7);
    const Vec3<T> w = *rcac::testing::vector<T>(3, 2);
    const MatX<T> B1a = cmg_matrices(p, gimbal_a, w).B1, B1b = cmg_matrices(p, gimbal_b, w).B1;
    RC_ASSERT((B1a - B1b).norm() <= ulps<T>(50, p.beta[0]));
  }));
}

TYPED_TEST(RotationAndPlant, InertiaRateMatchesAFiniteDifference) {
  using T = TypeParam;
  // (A.C2) J̇ = Σ u_i O_i (e₂^× J_i − J_i e₂^×) O_iᵀ against (J(θ + h u) − J(θ − h u)) / 2h, θ the
  // gimbal angles.
  EXPECT_TRUE(rc::check("Jdot (A.C2) = dJ/dt", [] {
    const CmgPlant<T> p = random_plant<T>();
    const VecX<T> gimbal_angle = *rcac::testing::vector<T>(4, 7), u = *rcac::testing::vector<T>(4, 2);
    using std::sqrt;
    const T h = sqrt(sqrt(epsilon<T>()));
    const Vec3<T> w = Vec3<T>::Zero();
    const CmgMatrices<T> m = cmg_matrices(p, gimbal_angle, w);
    const Mat3<T> fd = (cmg_matrices(p, VecX<T>(gimbal_angle + h * u), w).J -
                        cmg_matrices(p, VecX<T>(gimbal_angle - h * u), w).J) / (T(2) * h);
    // truncation h²/6 |d³J/dt³| ≤ h² (|u| ≤ 2, |J_i| ≤ 0.02): far below the size of J̇ (~1e-2)
    RC_ASSERT((fd - inertia_rate(p, m, u)).norm() <= T(10) * h * h + ulps<T>(1e3) / h);
  }));
}

TYPED_TEST(RotationAndPlant, InertialMomentumIsConstantWhenUIsHeld) {
  using T = TypeParam;
  // (A.B25) with u̇ = 0, τ_dist = 0: d/dt[R_B h] = R_B (ω × h + ḣ) = 0, h = J ω + Σ α ν O e₁ − B₁ u,
  // ḣ = J̇ ω + J ω̇ − Σ α_i ν_i u_i O_i e₃ (since Ȯ_i = O_i (u_i e₂)^×, B₁ constant).
  // This ties ω̇ of (A.11) to the momentum: a sign error in B₂ or in the gyroscopic term fails it.
  EXPECT_TRUE(rc::check("d/dt inertial momentum = 0", [] {
    const CmgPlant<T> p = random_plant<T>();
    const VecX<T> gimbal_angle = *rcac::testing::vector<T>(4, 7), u = *rcac::testing::vector<T>(4, 2);
    const Vec3<T> w = *rcac::testing::vector<T>(3, 2);
    const CmgMatrices<T> m = cmg_matrices(p, gimbal_angle, w);
    const Vec3<T> wdot = cmg_omega_dot(p, m, w, u);
    Vec3<T> hw_dot = Vec3<T>::Zero();
    for (int i = 0; i < 4; ++i) hw_dot -= p.alpha[i] * p.nu[i] * u(i) * (m.O[i] * Vec3<T>::UnitZ());
    const Vec3<T> h = m.J * w + m.wheel_momentum - m.B1 * u;
    const Vec3<T> residual = w.cross(h) + inertia_rate(p, m, u) * w + m.J * wdot + hw_dot;
    const T scale = T(1) + sqrt(h.squaredNorm()) * sqrt(w.squaredNorm()) + sqrt(hw_dot.squaredNorm());
    RC_ASSERT(sqrt(residual.squaredNorm()) <= ulps<T>(1e3, scale));
  }));
}

TYPED_TEST(RotationAndPlant, PoissonEquationKeepsTheRotationTangent) {
  using T = TypeParam;
  // Ṙ = R ω^× (A.1): Rᵀ Ṙ is skew-symmetric, so RᵀR stays I along the flow.
  EXPECT_TRUE(rc::check("R^T Rdot skew", [] {
    const CmgPlant<T> p = random_plant<T>();
    const Mat3<T> R = *rcac::testing::rotation<T>();
    const VecX<T> x = pack_state<T>(R, *rcac::testing::vector<T>(3, 2), *rcac::testing::vector<T>(4, 7));
    const VecX<T> xdot = cmg_rhs(p, x, *rcac::testing::vector<T>(4, 2));
    const Mat3<T> RtRdot = R.transpose() * state_R(xdot);
    RC_ASSERT((RtRdot + RtRdot.transpose()).norm() <= ulps<T>(100));
  }));
}

}  // namespace
}  // namespace rcac
