// System A as one unit of the reference path (docs/ARCHITECTURE.md): its state layout, f(t, x, u),
// measurement and performance variable, controller, and trace channels, behind the System
// interface of the sampled-data loop (reference/sampled_data_loop.hpp).
//
// Sample<T>, z_of, the measurement (measure()) and the trace channels (trace_channels()) are
// also the fast path's (instantiated at double), so that both paths record the same quantities in
// the same order from one definition.
#pragma once

#include "rcac/common/noise.hpp"
#include "rcac/reference/integrators/extrapolation.hpp"
#include "rcac/reference/performance.hpp"
#include "rcac/reference/sampled_data_loop.hpp"
#include "rcac/reference/systems/sgcmg/plant.hpp"
#include "rcac/reference/systems/sgcmg/rcac.hpp"
#include "rcac/reference/trace_column.hpp"

#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace rcac::reference::sgcmg {

/// At most 4 entries, stored inline (no heap): u_k (4 gimbal rates or 3 torques), gimbal angles θ.
template <class T> using SmallVec = Eigen::Matrix<T, Eigen::Dynamic, 1, 0, 4, 1>;
template <class T> using Vec7 = Eigen::Matrix<T, 7, 1>;

/// One sample of a run, in the working precision.
template <class T> struct Sample {
  int k = 0;
  T t_s;
  Mat3<T> R_B;
  Vec3<T> omega_rad_s;
  SmallVec<T> gimbal_angle_rad;  ///< θ (size 0 for thrusters)
  Vec3<T> omega_meas_rad_s;      ///< ω + noise, what RCAC saw
  Vec7<T> z;                     ///< (A.23)
  SmallVec<T> u;                 ///< u_k: gimbal rates rad/s (CMG) or torque N·m (thrusters)
  T phi_eig_deg;                 ///< (A.36), true state
  T min_singular_value;          ///< of B_CMG (N·m·s/rad); NaN for thrusters
  SmallVec<T> gimbal_rate_rad_s; ///< w(t_k), the actual gimbal rates of the servo (A-14); size 0 when it is off
};

/// R_B(0): the scenario's initial attitude, axis and angle (deg), by Rodrigues (both paths).
template <class T> Mat3<T> initial_attitude(const Scenario& sc) {
  return rodrigues(deg_to_rad(T(sc.initial_attitude.angle_deg)), exact_cast<T>(sc.initial_attitude.axis));
}

/// θ(0), rad: the initial gimbal angles (deg) plus the initial offsets (rad), added in T, where δ is
/// far below a degree's ulp; empty for thrusters (both paths).
template <class T> VecX<T> initial_gimbal_angle_rad(const rcac::sgcmg::Parameters& p) {
  VecX<T> theta(p.variant == rcac::sgcmg::Variant::Cmg ? p.initial_gimbal_deg.size() : 0);
  for (Eigen::Index i = 0; i < theta.size(); ++i) theta(i) = deg_to_rad(T(p.initial_gimbal_deg[i]));
  for (std::size_t i = 0; i < p.initial_gimbal_offset_rad.size(); ++i)
    theta(static_cast<Eigen::Index>(i)) += T(p.initial_gimbal_offset_rad[i]);
  return theta;
}

/// (A.23) z = [ω̃; S; s] ∈ R⁷.
template <class T> Vec7<T> z_of(const Performance<T>& p) {
  Vec7<T> z;
  z << p.omega_tilde, p.S, p.s;
  return z;
}

/// The measurement at sample k and everything computed from it and from the true state, except
/// σ_min(B_CMG) and u_k: 3 normals drawn per sample when there is noise, z_k from the
/// measured rate and the exact attitude, φ_eig from the true state.
template <class T>
Sample<T> measure(int k, const T& t_s, const Mat3<T>& R_B, const Vec3<T>& omega, const SmallVec<T>& gimbal_angle,
                  double omega_noise_std_rad_s, NoiseStream& noise, const CommandSchedule<T>& command, const Vec3<T>& a) {
  Sample<T> smp;
  smp.k = k;
  smp.t_s = t_s;
  smp.R_B = R_B;
  smp.omega_rad_s = omega;
  smp.gimbal_angle_rad = gimbal_angle;
  Vec3<T> noise_sample = Vec3<T>::Zero();
  if (omega_noise_std_rad_s > 0)
    for (int i = 0; i < 3; ++i) noise_sample(i) = T(omega_noise_std_rad_s * noise.next_gaussian());
  smp.omega_meas_rad_s = smp.omega_rad_s + noise_sample;
  const CommandAtSample<T> cmd = command.at(k);
  smp.z = z_of(performance(smp.R_B, smp.omega_meas_rad_s, cmd.R_C, cmd.omega_C, a));
  smp.phi_eig_deg = rad_to_deg(eigenangle_rad(Mat3<T>(cmd.R_C.transpose() * smp.R_B)));
  return smp;
}

/// The trace channels of docs/TRACE_FORMAT.md, in order: emit(TraceColumn, value) for each column.
/// The one definition of the trace layout; trace_column_names() reads the names from it.
template <class T, class Emit> void trace_channels(const Sample<T>& s, Emit&& emit) {
  emit(TraceColumn{"k", 0, 0, "", true}, T(s.k));
  emit(TraceColumn{"t_s"}, s.t_s);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) emit(TraceColumn{"R_B_", i + 1, j + 1}, s.R_B(i, j));  // row i, column j
  for (int i = 0; i < 3; ++i) emit(TraceColumn{"omega_", i + 1, 0, "_rad_s"}, s.omega_rad_s(i));
  for (int i = 0; i < static_cast<int>(s.gimbal_angle_rad.size()); ++i)
    emit(TraceColumn{"gimbal_angle_", i + 1, 0, "_rad"}, s.gimbal_angle_rad(i));
  for (int i = 0; i < 3; ++i) emit(TraceColumn{"omega_meas_", i + 1, 0, "_rad_s"}, s.omega_meas_rad_s(i));
  for (int i = 0; i < 7; ++i) emit(TraceColumn{"z_", i + 1}, s.z(i));
  for (int i = 0; i < static_cast<int>(s.u.size()); ++i) emit(TraceColumn{"u_", i + 1}, s.u(i));
  emit(TraceColumn{"phi_eig_deg"}, s.phi_eig_deg);
  emit(TraceColumn{"min_sv_B_cmg"}, s.min_singular_value);
  for (int i = 0; i < static_cast<int>(s.gimbal_rate_rad_s.size()); ++i)  // only with the servo of A-14
    emit(TraceColumn{"gimbal_rate_", i + 1, 0, "_rad_s"}, s.gimbal_rate_rad_s(i));
}

/// Whether the gimbal-rate servo of A-14 is on (CMG variant only; validate() refuses it otherwise).
inline bool gimbal_servo_on(const rcac::sgcmg::Parameters& p) {
  return p.variant == Variant::Cmg && p.options.gimbal_servo_time_constant_s > 0;
}

/// The gimbal-rate servo of A-14 across the samples of a run, in both paths (V: VecX<T>, or the fast
/// path's Vec4 at double): w(t_k) from the previous interval's closed form, w(0) = 0, and within an
/// interval the known forcing w(t), ẇ(t) of gimbal_servo.
template <class T, class V> class GimbalServo {
 public:
  GimbalServo(const rcac::sgcmg::Parameters& p, Eigen::Index gimbals)
      : on_(gimbal_servo_on(p)), tau_g_(T(p.options.gimbal_servo_time_constant_s)),
        B1_term_(p.options.gimbal_servo_B1_term == rcac::sgcmg::GimbalServoB1Term::Kept), gimbals_(gimbals) {}
  bool on() const { return on_; }
  /// w(t_k) at sample k at time t_s, after the interval that ends there with u_prev held over it.
  const V& at_sample(int k, const T& t_s, const V& u_prev) {
    if (k == 0) {
      w_at_sample_ = V::Zero(gimbals_);
    } else {
      V w, w_dot;
      gimbal_servo(u_prev, w_at_sample_, T(t_s - t_prev_sample_), tau_g_, w, w_dot);
      w_at_sample_ = w;
    }
    t_prev_sample_ = t_s;
    return w_at_sample_;
  }
  /// w(t), ẇ(t) at t in the interval from t_k, with u_k held; ẇ = 0 when
  /// options.gimbal_servo_B1_term = dropped (the lag only).
  void forcing(const V& u_k, const T& t, const T& t_k, V& w, V& w_dot) const {
    gimbal_servo(u_k, w_at_sample_, T(t - t_k), tau_g_, w, w_dot);
    if (!B1_term_) w_dot.setZero();
  }

 private:
  bool on_;
  T tau_g_;           ///< τ_g, s
  bool B1_term_;      ///< B₁ẇ in (A.12) (options.gimbal_servo_B1_term = kept)
  Eigen::Index gimbals_;
  V w_at_sample_;     ///< w(t_k) of the current interval
  T t_prev_sample_{}; ///< t_k of the current interval
};

/// The column names for a scenario of System A (gimbal columns only for the CMG variant, gimbal
/// rate columns only with the servo of A-14).
inline std::vector<std::string> trace_column_names(const rcac::sgcmg::Parameters& p) {
  Sample<double> s;
  s.gimbal_angle_rad = SmallVec<double>::Zero(p.variant == Variant::Cmg ? static_cast<int>(p.wheels.size()) : 0);
  s.u = SmallVec<double>::Zero(control_dim(p));
  s.gimbal_rate_rad_s = SmallVec<double>::Zero(gimbal_servo_on(p) ? static_cast<int>(p.wheels.size()) : 0);
  std::vector<std::string> names;
  trace_channels(s, [&](const TraceColumn& c, double) { names.push_back(c.name()); });
  return names;
}

/// A run of the reference path: the loop's samples, Θ snapshots and end (LoopRun), and its integrator.
template <class T> struct RunResult : LoopRun<Sample<T>, VecX<T>> {
  ExtrapolationRecord<T> integrator;
};

template <class T> struct RunSettings : LoopSettings {
  T integrator_tolerance = T(0);  ///< 0: the scenario's integrator_tolerance if set, else default_extrapolation_tolerance<T>()
  /// Called after the RCAC step at k with the controller's state (Θ_{k+1}, P_{k+1}); for checks.
  std::function<void(int, const RcacState<T>&)> on_rcac_step;
};


/// σ_min(B_CMG) (3 × n).
template <class T> T min_singular_value(const MatX<T>& B) {
  Eigen::JacobiSVD<MatX<T>> svd(B);
  return svd.singularValues().minCoeff();
}

/// System A for the sampled-data loop, reference path: plant (A.9–A.15), RCAC (A.24–A.31).
template <class T> class LoopSystem {
 public:
  using Scalar = T;
  using State = VecX<T>;  ///< [vec R_B (9); ω (3); θ (n)]
  using Sample = sgcmg::Sample<T>;

  explicit LoopSystem(const Scenario& sc)
      : sc_(sc), p_(sc.sgcmg()), plant_(make_plant<T>(p_)), controller_(make_rcac_config<T>(sc)),
        command_(sc), noise_(sc.noise_seed), a_(exact_cast<T>(sc.a)), servo_(p_, plant_.cmg.n()) {}

  State initial_state() const {
    return pack_state<T>(initial_attitude<T>(sc_), exact_cast<T>(sc_.initial_omega_rad_s),
                         initial_gimbal_angle_rad<T>(p_));
  }

  Sample sample(int k, const T& t_s, const State& x) {
    Sample smp = measure<T>(k, t_s, state_R(x), state_omega(x), state_gimbal_angle(x), p_.omega_noise_std_rad_s,
                            noise_, command_, a_);
    smp.min_singular_value =
        p_.variant == Variant::Cmg
            ? min_singular_value(cmg_matrices(plant_.cmg, state_gimbal_angle(x), state_omega(x)).B_cmg)
            : std::numeric_limits<T>::quiet_NaN();
    if (servo_.on()) smp.gimbal_rate_rad_s = servo_.at_sample(k, t_s, u_held_);
    return smp;
  }

  void control(int k, Sample& smp) {
    u_held_ = controller_.step(k, VecX<T>(smp.z));
    smp.u = u_held_;
  }

  /// f(t, x, u): System A is autonomous (but for the servo of A-14); u is the held u_k of the sample, kept by control() in the
  /// plant's vector type (held.u has the same values) so that no right-hand side converts it again.
  /// With the servo of A-14, f(t, x, u_k) has the known forcing w(t), ẇ(t) of gimbal_servo, from
  /// w(t_k) and u_k, at s = t − t_k; θ̇ = w is integrated with the rest of the state.
  void rhs(const T& t, const State& x, const Sample& held, State& xdot) const {
    if (!servo_.on()) {
      xdot = plant_.rhs(x, u_held_);
      return;
    }
    VecX<T> w, w_dot;
    servo_.forcing(u_held_, t, held.t_s, w, w_dot);
    xdot = cmg_rhs_servo(plant_.cmg, x, w, w_dot);
  }

  T omega_norm(const State& x) const {
    using std::sqrt;
    return sqrt(state_omega(x).squaredNorm());
  }
  T omega_bound() const { return T(sc_.omega_divergence_bound_rad_s); }

  const RcacController<T>& controller() const { return controller_; }
  const VecX<T>& Theta_vec() const { return controller_.state().Theta; }

 private:
  const Scenario& sc_;
  const rcac::sgcmg::Parameters& p_;
  Plant<T> plant_;
  RcacController<T> controller_;
  CommandSchedule<T> command_;
  NoiseStream noise_;
  Vec3<T> a_;
  VecX<T> u_held_;  ///< u_k of the last control(), held over the interval
  GimbalServo<T, VecX<T>> servo_;  ///< A-14
};

template <class T> RunResult<T> simulate(const Scenario& sc, const RunSettings<T>& settings = {}) {
  validate(sc);
  LoopSystem<T> system(sc);
  ExtrapolationIntegrator<T> integrator(
      run_tolerance(settings.integrator_tolerance, sc.integrator_tolerance, default_extrapolation_tolerance<T>()));
  RunResult<T> result;
  run_closed_loop(system, integrator, sample_intervals(sc), T(sc.sample_time_s), settings, result, [&](const Sample<T>& smp) {
    if (settings.on_rcac_step) settings.on_rcac_step(smp.k, system.controller().state());
  });
  result.integrator = record_of(integrator);
  return result;
}

}  // namespace rcac::reference::sgcmg

// The closed loop is compiled once per precision in reference/src (multiprecision instantiations
// take minutes); every other translation unit links those.
namespace rcac::reference::sgcmg {
#define RCAC_REFERENCE_SGCMG_SYSTEM_TEMPLATES(EXTERN, T) EXTERN template T min_singular_value<T>(const MatX<T>&);
#define RCAC_REFERENCE_SGCMG_SYSTEM_EXTERN(T) RCAC_REFERENCE_SGCMG_SYSTEM_TEMPLATES(extern, T)
RCAC_FOR_EACH_EXTERN_REFERENCE_SCALAR(RCAC_REFERENCE_SGCMG_SYSTEM_EXTERN)
extern template RunResult<double> simulate<double>(const Scenario&, const RunSettings<double>&);
extern template RunResult<long double> simulate<long double>(const Scenario&, const RunSettings<long double>&);
extern template RunResult<mp50> simulate<mp50>(const Scenario&, const RunSettings<mp50>&);
extern template RunResult<mp100> simulate<mp100>(const Scenario&, const RunSettings<mp100>&);
}  // namespace rcac::reference::sgcmg
