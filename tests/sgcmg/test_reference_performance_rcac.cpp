// Properties of the performance variable (A.18–A.23, Lemma 1, Propositions 1–2) and of the RCAC
// update (A.30–A.31 = exact minimizer of (A.29), both readings of A-2), in long double and 50 digits.
#include "property_support.hpp"
#include "rcac/reference/performance.hpp"
#include "rcac/reference/systems/sgcmg/rcac.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"
#include "rcac/testing/generators.hpp"

namespace rcac {
namespace {
using namespace rcac::reference;
using namespace rcac::reference::sgcmg;
using rcac::testing::ulps;
using std::abs;
using std::sqrt;

template <class T> class PerformanceAndRcac : public ::testing::Test {};
TYPED_TEST_SUITE(PerformanceAndRcac, rcac::testing::ReferenceScalars, rcac::testing::ScalarName);

/// a: distinct positive weights from integers 1..20.
template <class T> Vec3<T> random_a() {
  const auto a = *rc::gen::suchThat(rc::gen::container<std::vector<int>>(3, rc::gen::inRange(1, 21)),
                                    [](const std::vector<int>& v) { return v[0] != v[1] && v[0] != v[2] && v[1] != v[2]; });
  return Vec3<T>(T(a[0]), T(a[1]), T(a[2]));
}

TYPED_TEST(PerformanceAndRcac, SEqualsItsComponentForm) {
  using T = TypeParam;
  EXPECT_TRUE(rc::check("(A.21) sum form = component form", [] {
    const Mat3<T> R = *rcac::testing::rotation<T>();
    const Vec3<T> a = random_a<T>();
    const Vec3<T> S = attitude_error_S(R, a);
    const Vec3<T> component(a(2) * R(2, 1) - a(1) * R(1, 2), a(0) * R(0, 2) - a(2) * R(2, 0),
                            a(1) * R(1, 0) - a(0) * R(0, 1));
    RC_ASSERT((S - component).norm() <= ulps<T>(20, a.maxCoeff()));
  }));
}

TYPED_TEST(PerformanceAndRcac, Proposition1_sBoundsTheEigenangleSoSAndsVanishOnlyAtIdentity) {
  using T = TypeParam;
  // s = Σ a_i (1 − R̃_ii) ≥ a_min (3 − tr R̃) = 2 a_min (1 − cos φ): s = 0 forces φ = 0, R̃ = I.
  EXPECT_TRUE(rc::check("s >= 2 a_min (1 - cos phi), = 0 iff R = I", [] {
    const auto [axis, phi] = *rcac::testing::axis_angle<T>(180);
    const Vec3<T> a = random_a<T>();
    const Mat3<T> R = rodrigues(phi, axis);
    using std::cos;
    const T s = attitude_error_s(R, a);
    RC_ASSERT(s >= T(2) * a.minCoeff() * (T(1) - cos(phi)) - ulps<T>(100, a.sum()));
    if (phi == T(0)) {
      RC_ASSERT(abs(s) <= ulps<T>(10, a.sum()));
      RC_ASSERT(attitude_error_S(R, a).norm() <= ulps<T>(10, a.sum()));
    }
  }));
}

TYPED_TEST(PerformanceAndRcac, EquilibriaOfSOnSO3AreIdentityAndHalfTurnsAboutTheAxes) {
  using T = TypeParam;
  // Lemma 1 on SO(3): S = 0 at I and at R(π, e_i); there s = 2(a_j + a_k) > 0, so only I has z = 0.
  EXPECT_TRUE(rc::check("S(R(pi, e_i)) = 0, s = 2 (a_j + a_k)", [] {
    const Vec3<T> a = random_a<T>();
    const int i = *rc::gen::inRange(0, 3);
    const Mat3<T> R = rodrigues(pi<T>(), Vec3<T>(Vec3<T>::Unit(i)));
    RC_ASSERT(attitude_error_S(R, a).norm() <= ulps<T>(20, a.sum()));
    RC_ASSERT(abs(attitude_error_s(R, a) - T(2) * (a.sum() - a(i))) <= ulps<T>(20, a.sum()));
  }));
  // Away from those four rotations S ≠ 0: |S| is bounded below on rotations at least 0.05 rad
  // (in eigenangle of R R_eq^T) from each of them; the bound is loose, what matters is > 0.
  EXPECT_TRUE(rc::check("S != 0 away from the equilibria", [] {
    const Vec3<T> a = random_a<T>();
    const Mat3<T> R = *rcac::testing::rotation<T>();
    T distance = eigenangle_rad(R);
    for (int i = 0; i < 3; ++i)
      distance = std::min(distance, eigenangle_rad(Mat3<T>(R * rodrigues(pi<T>(), Vec3<T>(Vec3<T>::Unit(i))).transpose())));
    RC_PRE(distance > T(0.05));
    RC_ASSERT(attitude_error_S(R, a).norm() > T(1e-6));
  }));
}

TYPED_TEST(PerformanceAndRcac, Proposition2_zVanishesExactlyAtTheCommand) {
  using T = TypeParam;
  EXPECT_TRUE(rc::check("z = 0 at (R_C, omega_C); z = 0 implies it", [] {
    const Mat3<T> R_C = *rcac::testing::rotation<T>();
    const Vec3<T> w_C = *rcac::testing::vector<T>(3, 1);
    const Vec3<T> a = random_a<T>();
    RC_ASSERT(z_of(performance(R_C, w_C, R_C, w_C, a)).norm() <= ulps<T>(100, a.sum()));
    // Perturb attitude or rate: z ≠ 0, and its parts say which (ω̃ = ω − R̃ᵀ ω_C, s > 0 for R̃ ≠ I).
    const Mat3<T> R_B = *rcac::testing::rotation<T>();
    const Vec3<T> w = *rcac::testing::vector<T>(3, 1);
    const Performance<T> p = performance(R_B, w, R_C, w_C, a);
    RC_ASSERT((p.omega_tilde - (w - p.R_tilde.transpose() * w_C)).norm() <= ulps<T>(20));
    const T phi = eigenangle_rad(p.R_tilde);
    using std::cos;
    RC_ASSERT(p.s >= T(2) * a.minCoeff() * (T(1) - cos(phi)) - ulps<T>(100, a.sum()));
    if (phi > T(1e-3) || (w - w_C).norm() > T(1e-3)) RC_ASSERT(z_of(p).norm() > T(0));
  }));
}

// ---- RCAC: the recursive update is the exact minimizer of the batch cost (A.29) ----

template <class T> struct BatchProblem {
  RcacConfig<T> config;
  std::vector<VecX<T>> phi_prev, u_prev, z, phi;  // per step i: φ_{i−1}, u_{i−1}, z_i, φ_i
};

template <class T> BatchProblem<T> random_problem(ControlTerm term, int steps) {
  Scenario s = builtin_scenario("nominal");
  s.sgcmg().n_c = 1;  // l_Θ = 44: the same structure as n_c = 2 at half the cost
  s.sgcmg().options.control_term = term;
  s.sgcmg().eta_u = *rc::gen::element(0.5, 1.0, 2.0);
  s.sgcmg().eta_Theta = *rc::gen::element(0.01, 0.1, 1.0);
  BatchProblem<T> b{make_rcac_config<T>(s), {}, {}, {}, {}};
  for (int i = 0; i < steps; ++i) {
    b.phi_prev.push_back(*rcac::testing::vector<T>(b.config.phi_dim(), 1));
    b.u_prev.push_back(*rcac::testing::vector<T>(b.config.l_u, 1));
    b.z.push_back(*rcac::testing::vector<T>(b.config.l_z, 1));
    b.phi.push_back(*rcac::testing::vector<T>(b.config.phi_dim(), 1));
  }
  return b;
}

/// σ_max/σ_min of a symmetric positive definite matrix, for scaling a tolerance. The SVD is taken in
/// double: these matrices are at least η_Θ I ≥ 0.01 I, so their condition numbers are modest (checked
/// below 10⁸ here), and double gives them to far better than the factor 100 of slack a tolerance has.
/// (A 44 × 44 Jacobi SVD in 50 digits took most of each mp50 property's time.)
template <class T> double condition_number(const MatX<T>& spd) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(spd.template cast<double>());
  const double cond = svd.singularValues()(0) / svd.singularValues()(svd.singularValues().size() - 1);
  RC_ASSERT(cond < 1e8);
  return cond;
}

/// The minimizer of (A.29) written directly as a least-squares problem in the stacked residual
///   [√η_z (z_i + Φ_{f,i} Θ − u_{f,i}); √η_u (control term_i); √η_Θ (Θ − Θ₀)],
/// control term = Φ_{f,i} Θ (filtered) or Φ_i Θ (unfiltered, as printed), solved by Householder QR.
/// Returns Θ and the condition number of the least-squares matrix.
template <class T> std::pair<VecX<T>, T> batch_minimizer(const BatchProblem<T>& b) {
  const RcacConfig<T>& c = b.config;
  const bool filtered = c.options.control_term == ControlTerm::Filtered;
  const int n = c.Theta_dim(), per_step = c.l_z + (filtered ? c.l_z : c.l_u);
  const int m = static_cast<int>(b.z.size()) * per_step + n;
  MatX<T> A = MatX<T>::Zero(m, n);
  VecX<T> rhs = VecX<T>::Zero(m);
  for (size_t i = 0; i < b.z.size(); ++i) {
    const MatX<T> Phi_f = c.H * regressor_matrix(b.phi_prev[i], c.l_u);
    const int r = static_cast<int>(i) * per_step;
    A.block(r, 0, c.l_z, n) = sqrt(c.eta_z) * Phi_f;
    rhs.segment(r, c.l_z) = -sqrt(c.eta_z) * (b.z[i] - c.H * b.u_prev[i]);
    if (filtered) A.block(r + c.l_z, 0, c.l_z, n) = sqrt(c.eta_u) * Phi_f;
    else A.block(r + c.l_z, 0, c.l_u, n) = sqrt(c.eta_u) * regressor_matrix(b.phi[i], c.l_u);
  }
  A.bottomRows(n) = sqrt(c.eta_Theta) * MatX<T>::Identity(n, n);
  const T cond = sqrt(T(condition_number(MatX<T>(A.transpose() * A))));
  return {A.householderQr().solve(rhs), cond};
}

template <class T> void check_recursive_equals_batch(ControlTerm term, CovarianceUpdate form) {
  EXPECT_TRUE(rc::check("(A.30-A.31) = argmin (A.29), " + to_string(term) + ", " + to_string(form), [term, form] {
    const int steps = *rc::gen::inRange(1, 11);
    BatchProblem<T> b = random_problem<T>(term, steps);
    b.config.options.covariance_update = form;
    VecX<T> Theta = VecX<T>::Zero(b.config.Theta_dim());
    MatX<T> P = MatX<T>::Identity(b.config.Theta_dim(), b.config.Theta_dim()) / b.config.eta_Theta;
    for (int i = 0; i < steps; ++i) rcac_update(b.config, Theta, P, b.phi_prev[i], b.u_prev[i], b.z[i], b.phi[i]);
    const auto [Theta_batch, cond] = batch_minimizer(b);
    // Backward-stable QR and RLS both err by about cond · ε relative; allow 100× that.
    const T tol = T(100) * cond * epsilon<T>() * (T(1) + sqrt(Theta_batch.squaredNorm()));
    RC_ASSERT(sqrt((Theta - Theta_batch).squaredNorm()) <= tol);
  }));
}

TYPED_TEST(PerformanceAndRcac, RecursiveLeastSquaresIsTheExactBatchMinimizer_Filtered) {
  check_recursive_equals_batch<TypeParam>(ControlTerm::Filtered, CovarianceUpdate::Symmetric);
  check_recursive_equals_batch<TypeParam>(ControlTerm::Filtered, CovarianceUpdate::Joseph);
  // The literal form is the same minimizer in exact arithmetic but not backward stable: it
  // misses this bound after two steps of rank-deficient data. proofs_checks/literal_covariance
  // measures by how much.
}

TYPED_TEST(PerformanceAndRcac, RecursiveLeastSquaresIsTheExactBatchMinimizer_UnfilteredAsPrinted) {
  check_recursive_equals_batch<TypeParam>(ControlTerm::Unfiltered, CovarianceUpdate::Symmetric);
}

TYPED_TEST(PerformanceAndRcac, CovarianceStaysSymmetricPositiveDefiniteAndEqualsTheInverseHessian) {
  using T = TypeParam;
  // P_k = (η_Θ I + Σ Ψᵢᵀ W Ψᵢ)⁻¹ in exact arithmetic: check P_k⁻¹ against the Hessian of (A.29).
  EXPECT_TRUE(rc::check("P_k^-1 = Hessian / 2 of the cost", [] {
    const int steps = *rc::gen::inRange(1, 8);
    BatchProblem<T> b = random_problem<T>(ControlTerm::Filtered, steps);
    const RcacConfig<T>& c = b.config;
    VecX<T> Theta = VecX<T>::Zero(c.Theta_dim());
    MatX<T> P = MatX<T>::Identity(c.Theta_dim(), c.Theta_dim()) / c.eta_Theta;
    MatX<T> hessian = c.eta_Theta * MatX<T>::Identity(c.Theta_dim(), c.Theta_dim());
    for (int i = 0; i < steps; ++i) {
      rcac_update(c, Theta, P, b.phi_prev[i], b.u_prev[i], b.z[i], b.phi[i]);
      const MatX<T> Phi_f = c.H * regressor_matrix(b.phi_prev[i], c.l_u);
      hessian += (c.eta_z + c.eta_u) * Phi_f.transpose() * Phi_f;
    }
    RC_ASSERT((P - P.transpose()).norm() <= ulps<T>(10, P.norm()));
    const MatX<T> product = P * hessian;
    const T cond = T(condition_number(hessian));
    RC_ASSERT((product - MatX<T>::Identity(c.Theta_dim(), c.Theta_dim())).norm() <= T(100) * cond * epsilon<T>());
  }));
}

TYPED_TEST(PerformanceAndRcac, ThetaVecIsColumnMajorSoPhiThetaIsTheGainMatrixTimesPhi) {
  using T = TypeParam;
  // Φ_k Θ_k = [P_1 … Q_{n_c}] φ_k with Θ = vec[P_1 … Q_{n_c}] column-major.
  EXPECT_TRUE(rc::check("Phi Theta = [P..Q] phi", [] {
    const int l_u = *rc::gen::inRange(1, 5), dim = *rc::gen::inRange(1, 23);
    const VecX<T> phi = *rcac::testing::vector<T>(dim, 1), Theta = *rcac::testing::vector<T>(dim * l_u, 1);
    const VecX<T> lhs = regressor_matrix(phi, l_u) * Theta;
    const VecX<T> rhs = controller_gains(Theta, l_u) * phi;
    RC_ASSERT((lhs - rhs).norm() <= ulps<T>(10 * dim));
  }));
}

}  // namespace
}  // namespace rcac
