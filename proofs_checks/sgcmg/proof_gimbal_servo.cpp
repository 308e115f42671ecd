// Proof checks in 50 digits of the gimbal-rate servo of A-14 (docs/ERRATA.md; the B₁u̇ term of
// (A.12) kept): on one sample interval with u_k held and w(t_k) ≠ u_k,
//  * the inertial angular momentum h_I = R_B (J ω + Σ α ν O e₁ − B₁ w) of (A.B25) is constant
//    through the servo's transient (τ_dist = 0), and it is not without the B₁ẇ term (the check
//    has power);
//  * as τ_g → 0 the interval converges, at the rate O(τ_g), to the impulsive prediction: ω jumps
//    by Δω = J⁻¹ B₁ (u_k − w(t_k)) at t_k, then the plant runs with u_k held (the paper's model).
#include "proof_report.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac {
namespace {
using T = mp50;
using namespace rcac::reference;
using namespace rcac::reference::sgcmg;
using std::abs;
using std::sqrt;

proofs::ExactUniform<T> uniform(13);
T norm(const VecX<T>& v) { return sqrt(v.squaredNorm()); }

CmgPlant<T> random_plant() {
  Scenario sc = builtin_scenario("nominal");
  sc.sgcmg().misalignment = {Eigen::Vector3d(1, 2, 3), 7};  // exercise (A.39) as well
  return make_cmg_plant<T>(sc.sgcmg());
}

/// x(s) of the servo model over [0, s] from x0, w(0) = w0, u held; with_B1_w_dot = false drops B₁ẇ.
VecX<T> servo_interval(const CmgPlant<T>& p, const VecX<T>& x0, const VecX<T>& u, const VecX<T>& w0, const T& tau,
                       const T& s, const T& tol, bool with_B1_w_dot = true) {
  ExtrapolationIntegrator<T> integ(tol);
  return integ.integrate(
      [&](const T& t, const VecX<T>& xx, VecX<T>& xdot) {
        VecX<T> w, w_dot;
        gimbal_servo(u, w0, t, tau, w, w_dot);
        xdot = cmg_rhs_servo(p, xx, w, with_B1_w_dot ? w_dot : VecX<T>(VecX<T>::Zero(w.size())));
      },
      x0, T(0), s);
}

Vec3<T> momentum(const CmgPlant<T>& p, const VecX<T>& x, const VecX<T>& w) {
  return inertial_momentum(state_R(x), cmg_matrices(p, state_gimbal_angle(x), state_omega(x)), state_omega(x), w);
}

void momentum_constant_through_the_transient(proofs::Report& rep) {
  const CmgPlant<T> p = random_plant();
  const T tau = T(1) / T(50);  // 20 ms: the transient is inside the 0.1 s interval
  T worst = 0, scale = 0, dropped = 0;
  for (int c = 0; c < 4; ++c) {
    const VecX<T> u = uniform.vector(4, 1), w0 = uniform.vector(4, 1);
    const VecX<T> x0 = pack_state<T>(rodrigues(uniform(-3, 3), Vec3<T>(uniform.vector(3, 1))), Vec3<T>(uniform.vector(3, 1)),
                                     uniform.vector(4, 3));
    const Vec3<T> h0 = momentum(p, x0, w0);
    scale = std::max(scale, T(sqrt(h0.squaredNorm())));
    for (const T& s : {T(tau / 4), tau, T(3 * tau), T(1) / T(10)}) {
      VecX<T> w, w_dot;
      gimbal_servo(u, w0, s, tau, w, w_dot);
      const VecX<T> x = servo_interval(p, x0, u, w0, tau, s, T(1e-46));
      worst = std::max(worst, T(sqrt((momentum(p, x, w) - h0).squaredNorm())));
      const VecX<T> xd = servo_interval(p, x0, u, w0, tau, s, T(1e-30), false);
      dropped = std::max(dropped, T(sqrt((momentum(p, xd, w) - h0).squaredNorm())));
    }
  }
  rep.note("tau_g = 20 ms, h_I at s = tau/4, tau, 3 tau, 0.1 s of the interval; without B1 w_dot h_I moves by up to " +
           dropped.str(3) + " N m s");
  rep.check("(A.B25) with the servo of A-14: h_I constant through the transient (tol 1e-46)", worst, scale,
            T(1e-42) * scale);
  rep.check("the same without B1 w_dot is not constant: 1e-4 |h_I| / its largest change <= 1", T(T(1e-4) * scale / dropped),
            T(1), T(1));
}

void impulsive_limit(proofs::Report& rep) {
  const CmgPlant<T> p = random_plant();
  const VecX<T> u_prev = uniform.vector(4, 1), u = uniform.vector(4, 1);
  const VecX<T> x0 = pack_state<T>(rodrigues(T(2), Vec3<T>(1, 2, 3)), Vec3<T>(T(0.05), T(-0.03), T(0.08)), uniform.vector(4, 3));
  const T Ts = T(1) / T(10), tol = T(1e-32);
  // The prediction: h_I conserved through an instantaneous change of the rate from u_{k−1} to u_k
  // (θ and R_B do not move in zero time): J (ω⁺ − ω) = B₁ (u_k − u_{k−1}).
  const CmgMatrices<T> m0 = cmg_matrices(p, state_gimbal_angle(x0), state_omega(x0));
  const Vec3<T> domega = m0.J.ldlt().solve(Vec3<T>(m0.B1 * (u - u_prev)));
  VecX<T> x_plus = x0;
  x_plus.template segment<3>(9) += domega;
  ExtrapolationIntegrator<T> held(tol);
  const VecX<T> x_imp = held.integrate([&](const T&, const VecX<T>& xx, VecX<T>& xdot) { xdot = cmg_rhs(p, xx, u); }, x_plus,
                                       T(0), Ts);
  rep.note("|domega| = J^-1 B1 (u_k - u_{k-1}) = " + T(norm(domega)).str(3) + " rad/s");
  // θ differs by exactly (u_{k−1} − u_k) τ_g (1 − e^(−T_s/τ_g)) (θ̇ = w against θ̇ = u_k), whatever the
  // dynamics: the rate is checked on ω and R_B, which the dynamics carry.
  std::vector<T> err_omega, err_R;
  std::vector<int> exps = {2, 3, 4, 5, 6};
  for (int e : exps) {
    const T tau = boost::multiprecision::pow(T(10), -e);
    const VecX<T> x = servo_interval(p, x0, u, u_prev, tau, Ts, tol);
    err_omega.push_back(T((state_omega(x) - state_omega(x_imp)).cwiseAbs().maxCoeff()));
    err_R.push_back(T((state_R(x) - state_R(x_imp)).cwiseAbs().maxCoeff()));
    const T dth = T((state_gimbal_angle(x) - state_gimbal_angle(x_imp)).cwiseAbs().maxCoeff());
    rep.note("tau_g = 1e-" + std::to_string(e) + " s: at T_s max |omega_servo - omega_impulsive| = " + err_omega.back().str(4) +
             " rad/s (/ tau_g = " + T(err_omega.back() / tau).str(5) + "), R_B " + err_R.back().str(4) +
             ", theta " + dth.str(4) + " rad");
  }
  // O(τ_g): err/τ_g tends to a constant; the last decade gives ratios within 1 % of 10.
  const size_t n = err_omega.size();
  const T r_omega = err_omega[n - 2] / err_omega[n - 1], r_R = err_R[n - 2] / err_R[n - 1];
  rep.note("error ratios over the decade 1e-5 -> 1e-6 s: omega " + r_omega.str(6) + ", R_B " + r_R.str(6));
  rep.check("tau_g -> 0: omega error ratio per decade of tau_g (1e-5 -> 1e-6 s) is 10 (rate O(tau_g)), |ratio - 10|",
            T(abs(r_omega - 10)), T(10), T(0.1));
  rep.check("tau_g -> 0: R_B error ratio per decade of tau_g (1e-5 -> 1e-6 s) is 10, |ratio - 10|", T(abs(r_R - 10)), T(10),
            T(0.1));
  rep.check("tau_g -> 0: at tau_g = 1e-6 s omega(T_s) is the impulsive prediction's to 1e-5 rad/s", err_omega[n - 1], T(1),
            T(1e-5));
}

}  // namespace
}  // namespace rcac

int main() {
  rcac::proofs::Report rep;
  std::printf("Proof checks of the gimbal-rate servo (A-14) in mp50\n");
  rcac::momentum_constant_through_the_transient(rep);
  rcac::impulsive_limit(rep);
  return rep.exit_code();
}
