// System B as one unit (docs/ARCHITECTURE.md): its sample record, measurement, actuation, trace
// channels and the System interface of the sampled-data loop (reference/sampled_data_loop.hpp).
//
// Everything here is generic in the scalar type T, the environment (the reference one of
// environment.hpp, or the fast path's on GeographicLib and ERFA) and the state vector type, so
// that both paths run this one definition; each supplies only its environment and its integrator.
#pragma once

#include "rcac/common/noise.hpp"
#include "rcac/reference/integrators/extrapolation.hpp"
#include "rcac/reference/performance.hpp"
#include "rcac/reference/sampled_data_loop.hpp"
#include "rcac/reference/systems/magnetic/actuation.hpp"
#include "rcac/reference/systems/magnetic/environment.hpp"
#include "rcac/reference/systems/magnetic/markov.hpp"
#include "rcac/reference/systems/magnetic/plant.hpp"
#include "rcac/reference/systems/magnetic/rcac.hpp"
#include "rcac/reference/trace_column.hpp"
#include "rcac/scenario/scenario.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rcac::reference::magnetic {

template <class T> using Vec6 = Eigen::Matrix<T, 6, 1>;

/// One sample of a run of System B, in the working precision.
template <class T> struct Sample {
  int k = 0;
  T t_s;
  Mat3<T> R;                 ///< body-to-inertial attitude
  Vec3<T> omega_rad_s;       ///< body rate
  Vec3<T> r_I_m;             ///< orbit position, inertial
  T era_rad;                 ///< Earth rotation angle
  Vec3<T> b_nT;              ///< true body-frame field Rᵀ B_I
  Vec3<T> b_meas_nT;         ///< b + noise: what the allocation used
  Vec6<T> z;                 ///< (B.39) z = [ω̃; S]
  Vec3<T> u;                 ///< u_k: the controller's desired torque, N·m (the loop's name for the control)
  Vec3<T> dipole_Am2;        ///< d = b_meas^× u / (b_measᵀ b_meas) (B.53), then saturated; held over the interval
  Vec3<T> torque_Nm;         ///< applied torque at the sample, d × b (true field)
  T phi_eig_deg;             ///< (A.36 form) eigenangle of R_dᵀ R, true state
  T omega_tilde_norm_rad_s;  ///< |ω̃|, true state
};

/// The trace channels of docs/TRACE_FORMAT.md (System B), in order: emit(TraceColumn, value).
template <class T, class Emit> void trace_channels(const Sample<T>& s, Emit&& emit) {
  emit(TraceColumn{"k", 0, 0, "", true}, T(s.k));
  emit(TraceColumn{"t_s"}, s.t_s);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) emit(TraceColumn{"R_", i + 1, j + 1}, s.R(i, j));  // row i, column j
  for (int i = 0; i < 3; ++i) emit(TraceColumn{"omega_", i + 1, 0, "_rad_s"}, s.omega_rad_s(i));
  for (int i = 0; i < 3; ++i) emit(TraceColumn{"r_I_", i + 1, 0, "_m"}, s.r_I_m(i));
  emit(TraceColumn{"era_rad"}, s.era_rad);
  for (int i = 0; i < 3; ++i) emit(TraceColumn{"b_", i + 1, 0, "_nT"}, s.b_nT(i));
  for (int i = 0; i < 3; ++i) emit(TraceColumn{"b_meas_", i + 1, 0, "_nT"}, s.b_meas_nT(i));
  for (int i = 0; i < 6; ++i) emit(TraceColumn{"z_", i + 1}, s.z(i));
  for (int i = 0; i < 3; ++i) emit(TraceColumn{"u_", i + 1, 0, "_Nm"}, s.u(i));
  for (int i = 0; i < 3; ++i) emit(TraceColumn{"d_", i + 1, 0, "_Am2"}, s.dipole_Am2(i));
  for (int i = 0; i < 3; ++i) emit(TraceColumn{"torque_", i + 1, 0, "_Nm"}, s.torque_Nm(i));
  emit(TraceColumn{"phi_eig_deg"}, s.phi_eig_deg);
  emit(TraceColumn{"omega_tilde_norm_rad_s"}, s.omega_tilde_norm_rad_s);
}

inline std::vector<std::string> trace_column_names(const rcac::magnetic::Parameters&) {
  std::vector<std::string> names;
  trace_channels(Sample<double>{}, [&](const TraceColumn& c, double) { names.push_back(c.name()); });
  return names;
}

/// The RCAC blocks of a controller and each one's inputs l_u and performance components l_z: the
/// averaged controller is one block with u ∈ R³ and z = [ω̃; S] ∈ R⁶, the decentralized one three
/// with u_i and z_i = [ω̃_i; S_i] (B.61–B.62); no blocks without RCAC.
struct RcacBlockLayout {
  int blocks = 0, l_u = 0, l_z = 0;
  /// Entries of vec Θ over all blocks: blocks · l_u · n_c (l_u + l_z) (B.29).
  int Theta_dim(int n_c) const { return blocks * l_u * n_c * (l_u + l_z); }
};
inline RcacBlockLayout rcac_block_layout(rcac::magnetic::Controller c) {
  if (c == rcac::magnetic::Controller::RcacAveraged) return {1, 3, 6};
  if (c == rcac::magnetic::Controller::RcacDecentralized) return {3, 1, 2};
  return {};
}

/// System B for the sampled-data loop: plant (B.1–B.2) in the environment Env, controller and
/// allocation at the sample, dipole held over the interval. Block is the RCAC controller of one
/// block: RcacBlock<T> (rcac.hpp) over the reference's kernels, or over the fast path's (faster at
/// double: fast/.../systems/magnetic/rcac_block.hpp).
template <class T, class Env, class StateVector, class Block = RcacBlock<T>> class LoopSystem {
 public:
  using Scalar = T;
  using State = StateVector;
  using Sample = magnetic::Sample<T>;

  LoopSystem(const Scenario& sc, Env environment)
      : sc_(sc), p_(sc.magnetic()), plant_(exact_cast<T>(p_.J_kgm2), std::move(environment)), command_(sc),
        noise_(sc.noise_seed), a_(exact_cast<T>(sc.a)), M_(M_matrix(a_)), held_dipole_Am2_(Vec3<T>::Zero()), held_u_Nm_(Vec3<T>::Zero()) {
    // The RCAC blocks (rcac_block_layout), each with R_Z = diag(ε I, ε² I) over its [ω̃; S] and
    // R_U = R_U I (B.68); the averaged one needs B̃′ of (B.57), once per run, from the
    // environment's own field along the orbit.
    const RcacBlockLayout layout = rcac_block_layout(p_.controller);
    if (layout.blocks == 0) return;
    if (p_.controller == rcac::magnetic::Controller::RcacAveraged)
      averaged_inertial_ = averaged_input_matrix<T>(plant_.environment(),
                                                     AveragingWindow{p_.averaging_window_s, p_.averaging_step_s});
    const int horizon = rcac::magnetic::horizon_of(p_, sc.sample_time_s);
    for (int i = 0; i < layout.blocks; ++i) blocks_.emplace_back(layout.l_u, layout.l_z, p_, horizon);
    const T eps = T(p_.epsilon);
    R_Z_diag_ = VecX<T>(layout.l_z);
    R_Z_diag_ << VecX<T>::Constant(layout.l_z / 2, eps), VecX<T>::Constant(layout.l_z / 2, T(eps * eps));
    R_U_diag_ = VecX<T>::Constant(layout.l_u, T(p_.R_U));
  }

  State initial_state() const {
    return pack_state<State>(
        rodrigues(deg_to_rad(T(sc_.initial_attitude.angle_deg)), exact_cast<T>(sc_.initial_attitude.axis)),
        Vec3<T>(exact_cast<T>(sc_.initial_omega_rad_s)));
  }

  /// The measurement at sample k: the field from the true attitude, plus 3 normals (nT) per sample
  /// when there is noise; z_k and the metrics from the true state (System B measures ω exactly).
  Sample sample(int k, const T& t_s, const State& x) {
    Sample s;
    s.k = k;
    s.t_s = t_s;
    s.R = state_R(x);
    s.omega_rad_s = state_omega(x);
    const OrbitPoint<T> o = plant_.environment().at(t_s);
    s.r_I_m = o.r_I_m;
    s.era_rad = o.era_rad;
    s.b_nT = s.R.transpose() * o.B_I_nT;
    Vec3<T> noise = Vec3<T>::Zero();
    if (p_.field_noise_std_nT > 0)
      for (int i = 0; i < 3; ++i) noise(i) = T(p_.field_noise_std_nT * noise_.next_gaussian());
    s.b_meas_nT = s.b_nT + noise;
    const CommandAtSample<T> cmd = command_.at(k);
    error_ = performance(s.R, s.omega_rad_s, cmd.R_C, cmd.omega_C, a_);
    s.z << error_.omega_tilde, error_.S;
    s.phi_eig_deg = rad_to_deg(eigenangle_rad(error_.R_tilde));
    using std::sqrt;
    s.omega_tilde_norm_rad_s = sqrt(error_.omega_tilde.squaredNorm());
    return s;
  }

  /// The controller's torque, its dipole (B.53) from the measured field, the coils' saturation,
  /// and the torque that dipole applies at the sample.
  void control(int, Sample& s) {
    s.u = rcac::magnetic::is_rcac(p_.controller) ? rcac_torque_Nm(s) : desired_torque_Nm<T>(p_, error_);
    const T nT = tesla_per_nT<T>();
    s.dipole_Am2 = coil_dipole_Am2<T>(p_, s.u, Vec3<T>(s.b_meas_nT * nT), "b_meas_nT");
    s.torque_Nm = magnetic_torque<T>(s.dipole_Am2, Vec3<T>(s.b_nT * nT));
    held_dipole_Am2_ = s.dipole_Am2;
    held_u_Nm_ = s.u;
  }

  /// f(t, x, ·) over the interval: the held dipole in the field at t (default), or u_k re-allocated
  /// to the field at t (actuation_hold "torque": the torque is B_SC(t) u_k).
  void rhs(const T& t, const State& x, const Sample&, State& xdot) const {
    if (p_.actuation_hold == rcac::magnetic::ActuationHold::Dipole) {
      plant_.rhs(t, x, held_dipole_Am2_, xdot);
      return;
    }
    const Vec3<T> b_T = plant_.body_field_nT(t, state_R(x)) * tesla_per_nT<T>();
    plant_.rhs_in_field(x, coil_dipole_Am2<T>(p_, held_u_Nm_, b_T, "b_nT"), b_T, xdot);
  }

  /// The RCAC blocks' u(k) from z(k): averaged, H̃ of (B.60) with B̃_SC = Rᵀ B̃′ R at the sample's
  /// attitude; decentralized, H_i′ of (B.67) with B_SC of the measured field, z_i = [ω̃_i; S_i].
  Vec3<T> rcac_torque_Nm(const Sample& s) {
    const T h = T(sc_.sample_time_s);
    if (p_.controller == rcac::magnetic::Controller::RcacAveraged) {
      const Mat63<T> H = markov_parameter(body_averaged_input_matrix(averaged_inertial_, s.R), M_, h, T(p_.alpha));
      return Vec3<T>(blocks_[0].step(s.z, H, R_Z_diag_, R_U_diag_));
    }
    const Mat3<T> B_SC = torque_projector(Vec3<T>(s.b_meas_nT), "b_meas_nT");
    Vec3<T> u;
    for (int i = 0; i < 3; ++i) {
      Eigen::Matrix<T, 2, 1> z_i;
      z_i << s.z(i), s.z(3 + i);  // (B.61–B.62)
      Eigen::Matrix<T, 2, 1> H_i = decentralized_markov_parameter(B_SC, M_, h, i);
      if (p_.alpha_in_decentralized) H_i *= T(p_.alpha);  // the reading of (B.67) with (B.50)'s α
      u(i) = blocks_[i].step(z_i, H_i, R_Z_diag_, R_U_diag_)(0);
    }
    return u;
  }
  /// vec Θ after this sample's update (column-major, as System A's A-5), the decentralized
  /// blocks' one-row Θ_i concatenated in order i = 1, 2, 3; empty without RCAC.
  VecX<T> Theta_vec() const {
    Eigen::Index n = 0;
    for (const Block& b : blocks_) n += b.Theta().size();
    VecX<T> v(n);
    Eigen::Index at = 0;
    for (const Block& b : blocks_) {
      v.segment(at, b.Theta().size()) = b.Theta().reshaped();
      at += b.Theta().size();
    }
    return v;
  }

  T omega_norm(const State& x) const {
    using std::sqrt;
    return sqrt(state_omega(x).squaredNorm());
  }
  T omega_bound() const { return T(sc_.omega_divergence_bound_rad_s); }
  const Plant<T, Env>& plant() const { return plant_; }

 private:
  const Scenario& sc_;
  const rcac::magnetic::Parameters& p_;
  Plant<T, Env> plant_;
  CommandSchedule<T> command_;
  NoiseStream noise_;
  Vec3<T> a_;
  Mat3<T> M_;                 ///< M = M_a R_a M_aᵀ = tr(A) I − A of (B.49–B.50), constant
  Performance<T> error_;      ///< of the last sample, for its control step
  Vec3<T> held_dipole_Am2_;   ///< d_k, held over the interval (actuation_hold "dipole")
  Vec3<T> held_u_Nm_;         ///< u_k, held over the interval (actuation_hold "torque")
  std::vector<Block> blocks_;  ///< the RCAC controllers: 1 averaged or 3 decentralized
  Mat3<T> averaged_inertial_ = Mat3<T>::Zero();  ///< B̃′ of (B.57)
  VecX<T> R_Z_diag_, R_U_diag_;
};

/// A run of System B: the loop's samples, Θ snapshots and end (LoopRun), and its integrator's record.
template <class T, class IntegratorRecord> struct Run : LoopRun<Sample<T>, VecX<T>> {
  IntegratorRecord integrator;
};

/// The closed loop of System B with a given environment, integrator and RCAC block type (both
/// paths call this, with the scenario validated); fills the loop part of `run`.
template <class T, class StateVector, class Block = RcacBlock<T>, class Env, class Integrator>
void run_loop(const Scenario& sc, Env environment, Integrator& integrator, const LoopSettings& settings,
              LoopRun<Sample<T>, VecX<T>>& run) {
  LoopSystem<T, Env, StateVector, Block> system(sc, std::move(environment));
  run_closed_loop(system, integrator, sample_intervals(sc), T(sc.sample_time_s), settings, run, [](const Sample<T>&) {});
}


/// A run of the reference path: its own environment and the extrapolation integrator.
template <class T> using RunResult = Run<T, ExtrapolationRecord<T>>;

template <class T> RunResult<T> simulate(const Scenario& sc, const T& tolerance = T(0), const LoopSettings& settings = {}) {
  validate(sc);
  ExtrapolationIntegrator<T> integrator(run_tolerance(tolerance, sc.integrator_tolerance, default_extrapolation_tolerance<T>()));
  RunResult<T> run;
  run_loop<T, VecX<T>>(sc, Environment<T>(sc.magnetic()), integrator, settings, run);
  run.integrator = record_of(integrator);
  return run;
}

}  // namespace rcac::reference::magnetic

// Compiled once per precision in reference/src/systems/magnetic.
namespace rcac::reference::magnetic {
extern template RunResult<double> simulate<double>(const Scenario&, const double&, const LoopSettings&);
extern template RunResult<long double> simulate<long double>(const Scenario&, const long double&, const LoopSettings&);
extern template RunResult<mp50> simulate<mp50>(const Scenario&, const mp50&, const LoopSettings&);
extern template RunResult<mp100> simulate<mp100>(const Scenario&, const mp100&, const LoopSettings&);
}  // namespace rcac::reference::magnetic
