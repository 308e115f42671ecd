// Proof checks in 50 digits of the paper's algebraic claims: Lemma 1, the identity used for
// Lemma 2, Propositions 1–2, RLS (A.30–A.31) = the batch minimizer of (A.29) for both readings of
// A-2, and the vec identity of A-5. Each prints its residual and the digits it certifies.
#include "proof_report.hpp"
#include "rcac/reference/performance.hpp"
#include "rcac/reference/systems/sgcmg/rcac.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"


namespace rcac {
namespace {
using T = mp50;
using namespace rcac::reference;
using namespace rcac::reference::sgcmg;
using std::abs;
using std::cos;
using std::sqrt;

proofs::ExactUniform<T> uniform(20261213);
Vec3<T> random_vector(double scale) { return Vec3<T>(uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)); }
Mat3<T> random_rotation() { return rodrigues(uniform(-3.14, 3.14), random_vector(1)); }
const Vec3<T> a(T(1), T(2), T(3));  // nominal a (docs/MODEL.md §4)

/// exp of v^× (rotation by |v| about v).
Mat3<T> expmap(const Vec3<T>& v) {
  const T n = sqrt(v.squaredNorm());
  return n > T(0) ? rodrigues(n, v) : Mat3<T>::Identity().eval();
}

void lemma1(proofs::Report& rep) {
  // As printed: S = 0 at diag(1,−1,1), diag(−1,1,1), diag(1,1,−1), but these have det −1.
  T worst_S = 0;
  for (int i = 0; i < 3; ++i) {
    Mat3<T> D = Mat3<T>::Identity();
    D(i, i) = T(-1);
    worst_S = std::max(worst_S, T(sqrt(attitude_error_S(D, a).squaredNorm())));
    rep.check("Lemma 1 printed: det diag(..,-1,..) = -1 (not a rotation), |det + 1|", T(abs(D.determinant() + T(1))), T(1), T(0));
  }
  rep.check("Lemma 1 printed: S = 0 at the printed diagonal matrices", worst_S, T(1), T(1e-45));
  // On SO(3): Newton's method on S(exp(v^×) R0) = 0 from 300 random starts; every zero found is one
  // of I, R(π, e1), R(π, e2), R(π, e3), and each of the four is found.
  std::vector<Mat3<T>> equilibria = {Mat3<T>::Identity()};
  for (int i = 0; i < 3; ++i) equilibria.push_back(rodrigues(pi<T>(), Vec3<T>(Vec3<T>::Unit(i))));
  std::vector<int> found(4, 0);
  T worst_distance = 0, worst_residual = 0;
  int converged = 0;
  for (int start = 0; start < 300; ++start) {
    Mat3<T> R = random_rotation();
    for (int it = 0; it < 80; ++it) {
      const Vec3<T> S = attitude_error_S(R, a);
      if (sqrt(S.squaredNorm()) < T(1e-45)) break;
      // Jacobian of v ↦ S(exp(v^×) R) at v = 0 by central differences (h = 1e-20, error ~1e-40).
      Mat3<T> Jac;
      const T h = T(1e-20);
      for (int j = 0; j < 3; ++j) {
        const Vec3<T> dv = h * Vec3<T>::Unit(j);
        Jac.col(j) = (attitude_error_S(Mat3<T>(expmap(dv) * R), a) - attitude_error_S(Mat3<T>(expmap(Vec3<T>(-dv)) * R), a)) / (T(2) * h);
      }
      Vec3<T> step = Jac.fullPivLu().solve(Vec3<T>(-S));
      const T len = sqrt(step.squaredNorm());
      if (len > T(0.5)) step *= T(0.5) / len;  // damped: stay in the chart
      R = (expmap(step) * R).eval();
    }
    const T residual = sqrt(attitude_error_S(R, a).squaredNorm());
    if (!(residual < T(1e-40))) continue;
    ++converged;
    worst_residual = std::max(worst_residual, residual);
    T best = T(10);
    int which = -1;
    for (int e = 0; e < 4; ++e) {
      const T d = eigenangle_rad(Mat3<T>(R * equilibria[e].transpose()));
      if (d < best) best = d, which = e;
    }
    worst_distance = std::max(worst_distance, best);
    ++found[which];
  }
  rep.note("Lemma 1 on SO(3): " + std::to_string(converged) + " of 300 Newton runs converged; zeros found at I: " +
           std::to_string(found[0]) + ", R(pi,e1): " + std::to_string(found[1]) + ", R(pi,e2): " + std::to_string(found[2]) +
           ", R(pi,e3): " + std::to_string(found[3]));
  rep.check("Lemma 1 on SO(3): every zero of S is I or a half turn about e_i (rad)", worst_distance, T(1), T(1e-35));
  rep.check("Lemma 1 on SO(3): |S| at the zeros found", worst_residual, T(1), T(1e-40));
  const int missing = (found[0] == 0) + (found[1] == 0) + (found[2] == 0) + (found[3] == 0);
  rep.check("Lemma 1 on SO(3): all four equilibria reached (count missing)", T(missing), T(1), T(0));
}

void lemma2_identity(proofs::Report& rep) {
  // Along R̃̇ = R̃ ω̃^×: ṡ = Sᵀ ω̃ (s of (A.22), S of (A.21)); by a 4th-order central difference.
  T worst = 0;
  for (int c = 0; c < 50; ++c) {
    const Mat3<T> R = random_rotation();
    const Vec3<T> w = random_vector(1);
    const T h = T(1e-11);
    auto s_at = [&](const T& t) { return attitude_error_s(Mat3<T>(R * expmap(Vec3<T>(t * w))), a); };
    const T sdot = (T(8) * (s_at(h) - s_at(-h)) - (s_at(T(2) * h) - s_at(T(-2) * h))) / (T(12) * h);
    worst = std::max(worst, T(abs(sdot - attitude_error_S(R, a).dot(w))));
  }
  rep.check("s-dot = S^T omega-tilde (the kinematic identity behind Lemma 2)", worst, T(1), T(1e-35));
}

void propositions(proofs::Report& rep) {
  // Prop 1: s ≥ 2 a_min (1 − cos φ) on SO(3), with equality only at φ = 0 for s = 0; at the other
  // three zeros of S, s = 2 (a_j + a_k) > 0.
  T worst_margin = T(1e9);
  for (int c = 0; c < 2000; ++c) {
    const T phi = uniform(-3.14159, 3.14159);
    const Mat3<T> R = rodrigues(phi, random_vector(1));
    worst_margin = std::min(worst_margin, T(attitude_error_s(R, a) - T(2) * a.minCoeff() * (T(1) - cos(phi))));
  }
  rep.check("Prop 1: s - 2 a_min (1 - cos phi) >= 0 (negated minimum margin)", T(std::max(T(0), T(-worst_margin))), T(1), T(1e-45));
  T worst_s = 0;
  for (int i = 0; i < 3; ++i) {
    const Mat3<T> R = rodrigues(pi<T>(), Vec3<T>(Vec3<T>::Unit(i)));
    worst_s = std::max(worst_s, T(abs(attitude_error_s(R, a) - T(2) * (a.sum() - a(i)))));
  }
  rep.check("Prop 1: s = 2 (a_j + a_k) > 0 at the half-turn zeros of S", worst_s, T(1), T(1e-45));
  // Prop 2: z(R_C, ω_C; R_C, ω_C) = 0.
  T worst_z = 0;
  for (int c = 0; c < 200; ++c) {
    const Mat3<T> R_C = random_rotation();
    const Vec3<T> w_C = random_vector(1);
    worst_z = std::max(worst_z, T(sqrt(z_of(performance(R_C, w_C, R_C, w_C, a)).squaredNorm())));
  }
  rep.check("Prop 2: z = 0 when R_B = R_C and omega = omega_C", worst_z, T(1), T(1e-45));
}

void rls_equals_batch(proofs::Report& rep, ControlTerm term, int steps) {
  Scenario s = builtin_scenario("nominal");  // l_u = 4, l_z = 7, n_c = 2, l_Θ = 88
  s.sgcmg().options.control_term = term;
  const RcacConfig<T> c = make_rcac_config<T>(s);
  const int n = c.Theta_dim(), per_step = c.l_z + (term == ControlTerm::Filtered ? c.l_z : c.l_u);
  VecX<T> Theta = VecX<T>::Zero(n);
  MatX<T> P = MatX<T>::Identity(n, n) / c.eta_Theta;
  MatX<T> A = MatX<T>::Zero(steps * per_step + n, n);
  VecX<T> rhs = VecX<T>::Zero(A.rows());
  for (int i = 0; i < steps; ++i) {
    const VecX<T> phi_prev = uniform.vector(c.phi_dim(), 1), u_prev = uniform.vector(c.l_u, 1), z = uniform.vector(c.l_z, 1), phi = uniform.vector(c.phi_dim(), 1);
    rcac_update(c, Theta, P, phi_prev, u_prev, z, phi);
    // The batch least-squares rows of (A.29) for this step, written from the cost.
    const MatX<T> Phi_f = c.H * regressor_matrix(phi_prev, c.l_u);
    A.block(i * per_step, 0, c.l_z, n) = sqrt(c.eta_z) * Phi_f;
    rhs.segment(i * per_step, c.l_z) = -sqrt(c.eta_z) * (z - c.H * u_prev);
    if (term == ControlTerm::Filtered) A.block(i * per_step + c.l_z, 0, c.l_z, n) = sqrt(c.eta_u) * Phi_f;
    else A.block(i * per_step + c.l_z, 0, c.l_u, n) = sqrt(c.eta_u) * regressor_matrix(phi, c.l_u);
  }
  A.bottomRows(n) = sqrt(c.eta_Theta) * MatX<T>::Identity(n, n);
  const VecX<T> Theta_batch = A.householderQr().solve(rhs);
  const T scale = sqrt(Theta_batch.squaredNorm());
  rep.check("(A.30-A.31) = argmin (A.29), " + to_string(term) + ", " + std::to_string(steps) + " steps, l_Theta = 88 (relative)",
            T(sqrt((Theta - Theta_batch).squaredNorm())), scale, T(1e-35) * scale);
}

void vec_identity(proofs::Report& rep) {
  T worst = 0;
  for (int c = 0; c < 100; ++c) {
    VecX<T> phi(22), Theta(88);
    for (int i = 0; i < 22; ++i) phi(i) = uniform(-1, 1);
    for (int i = 0; i < 88; ++i) Theta(i) = uniform(-1, 1);
    worst = std::max(worst, T(sqrt((regressor_matrix(phi, 4) * Theta - controller_gains(Theta, 4) * phi).squaredNorm())));
  }
  rep.check("A-5: Phi_k Theta_k = [P_1 .. Q_nc] phi_k with column-major vec", worst, T(1), T(1e-45));
}

}  // namespace
}  // namespace rcac

int main() {
  rcac::proofs::Report rep;
  std::printf("Proof checks in %s (%d decimal digits)\n", rcac::precision_name<rcac::mp50>().c_str(), std::numeric_limits<rcac::mp50>::digits10);
  rcac::lemma1(rep);
  rcac::lemma2_identity(rep);
  rcac::propositions(rep);
  rcac::rls_equals_batch(rep, rcac::sgcmg::ControlTerm::Filtered, 120);
  rcac::rls_equals_batch(rep, rcac::sgcmg::ControlTerm::Unfiltered, 120);
  rcac::vec_identity(rep);
  return rep.exit_code();
}
