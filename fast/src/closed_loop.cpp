#include "rcac/fast/closed_loop.hpp"

#include "rcac/common/noise.hpp"
#include "rcac/fast/performance.hpp"
#include "rcac/fast/plant.hpp"
#include "rcac/fast/rcac.hpp"
#include "rcac/reference/rotation.hpp"

#include <cmath>
#include <limits>

namespace rcac::fast {
namespace {

// The two plants behind one shape for the loop.
struct CmgLoopPlant {
  static constexpr int N = 16;
  CmgPlant p;
  explicit CmgLoopPlant(const Scenario& s) : p(make_cmg_plant(s)) {}
  Eigen::Matrix<double, N, 1> initial_state(const Scenario& s, const Mat3& R0) const {
    Eigen::Matrix<double, N, 1> x;
    Eigen::Map<Mat3>(x.data()) = R0;
    x.segment<3>(9) = s.initial_omega_rad_s;
    for (int i = 0; i < kWheels; ++i) x(12 + i) = rcac::deg_to_rad(s.initial_gimbal_deg[i]);
    return x;
  }
  void rhs(const Eigen::Matrix<double, N, 1>& x, const SmallVec& u, Eigen::Matrix<double, N, 1>& xdot) const {
    cmg_rhs(p, x, u.head<4>(), xdot);
  }
  void theta(const Eigen::Matrix<double, N, 1>& x, SmallVec& th) const { th = x.tail<4>(); }
  double min_sv(const Eigen::Matrix<double, N, 1>& x) const {
    CmgMatrices m;
    cmg_matrices(p, x.tail<4>(), x.segment<3>(9), m);
    return min_singular_value(m.B_cmg);
  }
};

struct ThrusterLoopPlant {
  static constexpr int N = 12;
  ThrusterPlant p;
  explicit ThrusterLoopPlant(const Scenario& s) : p(make_thruster_plant(s)) {}
  Eigen::Matrix<double, N, 1> initial_state(const Scenario& s, const Mat3& R0) const {
    Eigen::Matrix<double, N, 1> x;
    Eigen::Map<Mat3>(x.data()) = R0;
    x.segment<3>(9) = s.initial_omega_rad_s;
    return x;
  }
  void rhs(const Eigen::Matrix<double, N, 1>& x, const SmallVec& u, Eigen::Matrix<double, N, 1>& xdot) const {
    thruster_rhs(p, x, u.head<3>(), xdot);
  }
  void theta(const Eigen::Matrix<double, N, 1>&, SmallVec& th) const { th.resize(0); }
  double min_sv(const Eigen::Matrix<double, N, 1>&) const { return std::numeric_limits<double>::quiet_NaN(); }
};

template <class LoopPlant> FastRunResult run(const Scenario& sc, const FastSettings& settings) {
  constexpr int N = LoopPlant::N;
  const LoopPlant plant(sc);
  Controller controller(make_rcac_config(sc), settings.allow_structured);
  const CommandSchedule command(sc);
  NoiseStream noise(sc.noise_seed);
  Dopri5Options opt;
  opt.rtol = settings.rtol > 0 ? settings.rtol : sc.integrator_tolerance > 0 ? sc.integrator_tolerance : 1e-10;
  opt.atol = settings.atol > 0 ? settings.atol : sc.integrator_tolerance > 0 ? sc.integrator_tolerance : 1e-12;
  opt.max_steps_per_interval = settings.max_steps_per_interval;
  Dopri5<N> integrator(opt);
  const double Ts = sc.sample_time_s;
  const Vec3 a = sc.a;
  int n_int = sample_intervals(sc);
  if (settings.max_intervals >= 0) n_int = std::min(n_int, settings.max_intervals);

  FastRunResult result;
  result.rtol = opt.rtol;
  result.atol = opt.atol;
  result.max_steps_per_interval = opt.max_steps_per_interval;
  result.integrator_method = Dopri5<N>::method();
  result.rcac_update = controller.update_name();
  result.samples.reserve(static_cast<size_t>(n_int) + 1);

  Eigen::Matrix<double, N, 1> x = plant.initial_state(
      sc, reference::rodrigues(rcac::deg_to_rad(sc.initial_attitude.angle_deg), Vec3(sc.initial_attitude.axis)));
  const double bound = sc.omega_divergence_bound_rad_s;
  SmallVec u_hold;
  for (int k = 0; k <= n_int; ++k) {
    Record r;
    r.k = k;
    r.t_s = double(k) * Ts;
    r.R_B = Eigen::Map<const Mat3>(x.data());
    r.omega_rad_s = x.template segment<3>(9);
    plant.theta(x, r.theta_rad);
    // Measurement: 3 normals per sample, drawn only when there is noise (as the reference path).
    Vec3 n = Vec3::Zero();
    if (sc.omega_noise_std_rad_s > 0)
      for (int i = 0; i < 3; ++i) n(i) = sc.omega_noise_std_rad_s * noise.next_gaussian();
    r.omega_meas_rad_s = r.omega_rad_s + n;
    const Command cmd = command.at(k);
    r.z = performance_z(r.R_B, r.omega_meas_rad_s, cmd.R_C, cmd.omega_C, a);
    r.phi_eig_deg = eigenangle_deg(cmd.R_C.transpose() * r.R_B);
    r.min_singular_value = plant.min_sv(x);
    controller.step(k, r.z, r.u);
    for (int ks : settings.theta_snapshot_steps)
      if (ks == k) result.theta_snapshots[k] = controller.theta();
    result.samples.push_back(r);
    if (settings.progress) settings.progress(k, n_int);
    if (!r.u.allFinite()) {
      result.diverged = true;
      result.divergence_reason = "control u_k is not finite at k = " + std::to_string(k);
      break;
    }
    if (k == n_int) break;
    u_hold = r.u;
    try {
      integrator.integrate([&](const Eigen::Matrix<double, N, 1>& xx, Eigen::Matrix<double, N, 1>& xd) {
        plant.rhs(xx, u_hold, xd);
      }, x, Ts);
    } catch (const std::runtime_error& e) {  // step budget spent or step size underflow
      result.diverged = true;
      result.divergence_reason = std::string(e.what()) + " in interval k = " + std::to_string(k);
      break;
    }
    if (!x.allFinite()) {
      result.diverged = true;
      result.divergence_reason = "state is not finite after interval k = " + std::to_string(k);
      break;
    }
    if (std::sqrt(x.template segment<3>(9).squaredNorm()) > bound) {
      result.diverged = true;
      result.divergence_reason = "|omega| exceeds omega_divergence_bound_rad_s after interval k = " + std::to_string(k);
      break;
    }
  }
  result.integrator = integrator.stats();
  result.theta_final = controller.theta();
  result.P_final = controller.P();
  return result;
}

}  // namespace

FastRunResult simulate(const Scenario& s, const FastSettings& settings) {
  validate(s);
  return s.plant == PlantKind::Cmg ? run<CmgLoopPlant>(s, settings) : run<ThrusterLoopPlant>(s, settings);
}

}  // namespace rcac::fast
