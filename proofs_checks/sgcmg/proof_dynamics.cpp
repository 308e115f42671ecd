// Proof checks in 50 digits of the plant's claims: B₁ constant along trajectories (A.B21), J̇ of
// (A.C2) against a 4th-order finite difference, the inertial angular momentum (A.B25) constant
// within a sample interval with u held and τ_dist = 0, and the convergence of the extrapolation
// integrator as its tolerance is tightened.
#include "proof_report.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"


namespace rcac {
namespace {
using T = mp50;
using namespace rcac::reference;
using namespace rcac::reference::sgcmg;
using std::abs;
using std::sqrt;

proofs::ExactUniform<T> uniform(7);
T norm(const MatX<T>& m) { return sqrt(m.squaredNorm()); }

void b1_constant_along_trajectory(proofs::Report& rep) {
  // The nominal closed loop for 20 s: the gimbals turn by up to radians, B₁ must not move.
  const Scenario sc = builtin_scenario("nominal");
  RunSettings<T> st;
  st.max_intervals = 200;
  const RunResult<T> r = simulate<T>(sc, st);
  const CmgPlant<T> p = make_cmg_plant<T>(sc.sgcmg());
  const MatX<T> B1_0 = cmg_matrices(p, VecX<T>(r.samples[0].gimbal_angle_rad), r.samples[0].omega_rad_s).B1;
  T worst = 0, max_gimbal = 0;
  for (const auto& s : r.samples) {
    worst = std::max(worst, norm(cmg_matrices(p, VecX<T>(s.gimbal_angle_rad), s.omega_rad_s).B1 - B1_0));
    max_gimbal = std::max(max_gimbal, T(s.gimbal_angle_rad.cwiseAbs().maxCoeff()));
  }
  rep.note("B1 along 20 s of the nominal closed loop; largest gimbal angle |theta_i| = " + max_gimbal.str(4) + " rad");
  rep.check("(A.B21) B1(gimbal angles(t)) = B1(gimbal angles(0)) along the trajectory", worst, norm(B1_0), T(1e-45));
}

CmgPlant<T> random_plant() {
  Scenario sc = builtin_scenario("nominal");
  sc.sgcmg().misalignment = {Eigen::Vector3d(1, 2, 3), 7};  // exercise (A.39) as well
  return make_cmg_plant<T>(sc.sgcmg());
}

void inertia_rate_vs_finite_difference(proofs::Report& rep) {
  const CmgPlant<T> p = random_plant();
  T worst = 0, scale = 0;
  for (int c = 0; c < 30; ++c) {
    const VecX<T> gimbal_angle = uniform.vector(4, 3), u = uniform.vector(4, 1);
    const Vec3<T> w = Vec3<T>::Zero();
    const T h = T(1e-10);  // 4th-order: truncation ~h⁴ = 1e-40, rounding ~ε/h = 1e-40
    auto J_at = [&](const T& t) { return cmg_matrices(p, VecX<T>(gimbal_angle + t * u), w).J; };
    const Mat3<T> fd = (T(8) * (J_at(h) - J_at(-h)) - (J_at(T(2) * h) - J_at(T(-2) * h))) / (T(12) * h);
    const Mat3<T> jdot = inertia_rate(p, cmg_matrices(p, gimbal_angle, w), u);
    worst = std::max(worst, norm(fd - jdot));
    scale = std::max(scale, norm(jdot));
  }
  rep.check("(A.C2) Jdot = sum u_i O_i (e2x J_i - J_i e2x) O_i^T vs finite difference", worst, scale, T(1e-36) * scale);
}

void momentum_constant_within_interval(proofs::Report& rep) {
  const CmgPlant<T> p = random_plant();
  T worst = 0, scale = 0;
  for (int c = 0; c < 5; ++c) {
    const VecX<T> u = uniform.vector(4, 1);
    VecX<T> x = pack_state<T>(rodrigues(uniform(-3, 3), Vec3<T>(uniform.vector(3, 1))), Vec3<T>(uniform.vector(3, 1)), uniform.vector(4, 3));
    auto momentum = [&](const VecX<T>& xx) {
      return inertial_momentum(state_R(xx), cmg_matrices(p, state_gimbal_angle(xx), state_omega(xx)), state_omega(xx), u);
    };
    const Vec3<T> h0 = momentum(x);
    ExtrapolationIntegrator<T> integ(T(1e-46));
    x = integ.integrate([&](const T&, const VecX<T>& xx, VecX<T>& xdot) { xdot = cmg_rhs(p, xx, u); }, x, T(0),
                        T(1) / T(10));
    worst = std::max(worst, T(sqrt((momentum(x) - h0).squaredNorm())));
    scale = std::max(scale, T(sqrt(h0.squaredNorm())));
  }
  rep.check("(A.B25) inertial momentum constant over a 0.1 s interval, u held (tol 1e-46)", worst, scale, T(1e-42) * scale);
}

void integrator_convergence(proofs::Report& rep) {
  // One sample interval of the CMG plant from a non-trivial state; the error against a 1e-49 run
  // must fall with the tolerance (error ≤ 100 tol), with the work growing slowly.
  const CmgPlant<T> p = random_plant();
  const VecX<T> u = uniform.vector(4, 1);
  const VecX<T> x0 = pack_state<T>(rodrigues(T(2), Vec3<T>(1, 2, 3)), Vec3<T>(T(0.5), T(-0.3), T(0.8)), uniform.vector(4, 3));
  auto f = [&](const T&, const VecX<T>& xx, VecX<T>& xdot) { xdot = cmg_rhs(p, xx, u); };
  ExtrapolationIntegrator<T> best(T(1e-49), 24);
  const VecX<T> x_ref = best.integrate(f, x0, T(0), T(1) / T(10));
  T worst_ratio = 0;
  for (int e = 8; e <= 44; e += 6) {
    const T tol = boost::multiprecision::pow(T(10), -e);
    ExtrapolationIntegrator<T> integ(tol);
    const VecX<T> x = integ.integrate(f, x0, T(0), T(1) / T(10));
    const T err = T((x - x_ref).cwiseAbs().maxCoeff());
    worst_ratio = std::max(worst_ratio, T(err / tol));
    rep.note("tol 1e-" + std::to_string(e) + ": max error " + err.str(3) + ", " + std::to_string(integ.stats().rhs_evaluations) +
             " rhs evaluations, " + std::to_string(integ.stats().accepted_steps) + " steps, up to " +
             std::to_string(integ.stats().max_rows_used) + " rows");
  }
  rep.check("GBS integrator: max over tolerances of error / tol (bound 100)", worst_ratio, T(1), T(100));
}

}  // namespace
}  // namespace rcac

int main() {
  rcac::proofs::Report rep;
  std::printf("Proof checks of the dynamics in mp50\n");
  rcac::inertia_rate_vs_finite_difference(rep);
  rcac::momentum_constant_within_interval(rep);
  rcac::integrator_convergence(rep);
  rcac::b1_constant_along_trajectory(rep);
  return rep.exit_code();
}
