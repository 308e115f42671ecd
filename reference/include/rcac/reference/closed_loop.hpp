// The sampled-data closed loop of SPEC section 5, reference path.
//
// At each k: sample the true state, add the measurement noise to ω, form z_k (A.23), run one RCAC
// step, hold u_k, and integrate the plant over [k T_s, (k+1) T_s] with the extrapolation integrator.
#pragma once

#include "rcac/common/noise.hpp"
#include "rcac/common/scenario.hpp"
#include "rcac/reference/extrapolation_integrator.hpp"
#include "rcac/reference/performance.hpp"
#include "rcac/reference/plant.hpp"
#include "rcac/reference/rcac.hpp"

#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace rcac::reference {

/// One sample of a run, all in the working precision.
template <class T> struct Sample {
  int k = 0;
  T t_s;
  Mat3<T> R_B;
  Vec3<T> omega_rad_s;
  VecX<T> theta_rad;        ///< gimbal angles (empty for thrusters)
  Vec3<T> omega_meas_rad_s; ///< ω + noise, what RCAC saw
  VecX<T> z;                ///< (A.23)
  VecX<T> u;                ///< u_k: gimbal rates rad/s (CMG) or torque N·m (thrusters)
  T phi_eig_deg;            ///< (A.36), true state
  T min_singular_value;     ///< of B_CMG (N·m·s/rad); NaN for thrusters
};

template <class T> struct RunResult {
  std::vector<Sample<T>> samples;
  std::map<int, VecX<T>> theta_snapshots;  ///< Θ_{k+1} after step k, at the requested k
  bool diverged = false;
  std::string divergence_reason;
  IntegratorStats integrator;
  T integrator_tolerance;
  int integrator_max_rows = 0;
};

template <class T> struct RunSettings {
  T integrator_tolerance = T(0);             ///< 0: default_tolerance<T>()
  int max_intervals = -1;                    ///< stop early (e.g. first 60 s of a golden trace); −1: all
  std::vector<int> theta_snapshot_steps;     ///< steps k after which Θ_{k+1} is kept
  std::function<void(int, int)> progress;    ///< (k, N), called once per sample
  /// Called after the RCAC step at k with the controller's state (Θ_{k+1}, P_{k+1}); for checks.
  std::function<void(int, const RcacState<T>&)> on_rcac_step;
};

/// Default tolerance: ε^(5/6), e.g. 1e-16 in long double, 1e-42 in mp50, 1e-84 in mp100.
template <class T> T default_tolerance() {
  using std::pow;
  return pow(epsilon<T>(), T(5) / T(6));
}

/// σ_min(B_CMG) (3 × n).
template <class T> T min_singular_value(const MatX<T>& B) {
  Eigen::JacobiSVD<MatX<T>> svd(B);
  return svd.singularValues().minCoeff();
}

template <class T> RunResult<T> simulate(const Scenario& sc, const RunSettings<T>& settings = {}) {
  validate(sc);
  const Plant<T> plant = make_plant<T>(sc);
  RcacController<T> controller(make_rcac_config<T>(sc));
  NoiseStream noise(sc.noise_seed);
  const T tol = settings.integrator_tolerance > T(0) ? settings.integrator_tolerance
                : sc.integrator_tolerance > 0        ? T(sc.integrator_tolerance)
                                                     : default_tolerance<T>();
  ExtrapolationIntegrator<T> integrator(tol);
  const T Ts = T(sc.sample_time_s);
  const Vec3<T> a = exact_cast<T>(sc.a);
  int N = sample_intervals(sc);
  if (settings.max_intervals >= 0) N = std::min(N, settings.max_intervals);

  // Initial state (SPEC 7).
  VecX<T> theta0(sc.plant == PlantKind::Cmg ? sc.initial_gimbal_deg.size() : 0);
  for (Eigen::Index i = 0; i < theta0.size(); ++i) theta0(i) = deg_to_rad(T(sc.initial_gimbal_deg[i]));
  VecX<T> x = pack_state<T>(
      rodrigues(deg_to_rad(T(sc.initial_attitude.angle_deg)), exact_cast<T>(sc.initial_attitude.axis)),
      exact_cast<T>(sc.initial_omega_rad_s), theta0);

  RunResult<T> result;
  result.integrator_tolerance = tol;
  result.integrator_max_rows = integrator.max_rows();
  const T bound = T(sc.omega_divergence_bound_rad_s);
  for (int k = 0; k <= N; ++k) {
    Sample<T> smp;
    smp.k = k;
    smp.t_s = T(k) * Ts;
    smp.R_B = state_R(x);
    smp.omega_rad_s = state_omega(x);
    smp.theta_rad = state_theta(x);
    // Measurement: noise drawn for every sample (3 normals), scaled by the standard deviation.
    Vec3<T> noise_sample = Vec3<T>::Zero();
    if (sc.omega_noise_std_rad_s > 0)
      for (int i = 0; i < 3; ++i) noise_sample(i) = T(sc.omega_noise_std_rad_s * noise.next_gaussian());
    smp.omega_meas_rad_s = smp.omega_rad_s + noise_sample;
    const CommandAtSample<T> cmd = command_at_sample<T>(sc, k);
    smp.z = performance(smp.R_B, smp.omega_meas_rad_s, cmd.R_C, cmd.omega_C, a).z;
    smp.phi_eig_deg = rad_to_deg(eigenangle_rad(Mat3<T>(cmd.R_C.transpose() * smp.R_B)));
    smp.min_singular_value =
        sc.plant == PlantKind::Cmg
            ? min_singular_value(cmg_matrices(plant.cmg, smp.theta_rad, smp.omega_rad_s).B_cmg)
            : std::numeric_limits<T>::quiet_NaN();
    smp.u = controller.step(k, smp.z);
    if (settings.on_rcac_step) settings.on_rcac_step(k, controller.state());
    for (int ks : settings.theta_snapshot_steps)
      if (ks == k) result.theta_snapshots[k] = controller.state().theta;
    result.samples.push_back(smp);
    if (settings.progress) settings.progress(k, N);
    if (!all_finite(smp.u)) {
      result.diverged = true;
      result.divergence_reason = "control u_k is not finite at k = " + std::to_string(k);
      break;
    }
    if (k == N) break;
    const VecX<T> u = smp.u;
    try {
      x = integrator.integrate([&](const VecX<T>& xx) { return plant.rhs(xx, u); }, x, smp.t_s,
                               T(T(k + 1) * Ts));
    } catch (const std::runtime_error& e) {  // step size underflow: the solution blew up
      result.diverged = true;
      result.divergence_reason = std::string(e.what()) + " in interval k = " + std::to_string(k);
      break;
    }
    using std::sqrt;
    if (!all_finite(x)) {
      result.diverged = true;
      result.divergence_reason = "state is not finite after interval k = " + std::to_string(k);
      break;
    }
    if (sqrt(state_omega(x).squaredNorm()) > bound) {
      result.diverged = true;
      result.divergence_reason = "|omega| exceeds omega_divergence_bound_rad_s after interval k = " + std::to_string(k);
      break;
    }
  }
  result.integrator = integrator.stats();
  return result;
}

}  // namespace rcac::reference

// The closed loop is compiled once per precision in reference/src (multiprecision instantiations
// take minutes); every other translation unit links those.
namespace rcac::reference {
extern template RunResult<long double> simulate<long double>(const Scenario&, const RunSettings<long double>&);
extern template RunResult<mp50> simulate<mp50>(const Scenario&, const RunSettings<mp50>&);
}  // namespace rcac::reference
