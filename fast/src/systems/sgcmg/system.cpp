#include "rcac/fast/systems/sgcmg/system.hpp"

#include "rcac/common/noise.hpp"
#include "rcac/fast/systems/sgcmg/controller.hpp"
#include "rcac/fast/systems/sgcmg/plant.hpp"
#include "rcac/reference/sampled_data_loop.hpp"

#include <cmath>
#include <limits>

namespace rcac::fast::sgcmg {
namespace {

using rcac::sgcmg::Variant;

/// The parts of the loop adaptor common to both variants: measurement, controller, divergence bound.
template <class Derived, int N> class LoopSystemBase {
 public:
  using Scalar = double;
  using State = Eigen::Matrix<double, N, 1>;  ///< [vec R_B (9, column-major); ω (3); θ (n)]
  using Sample = Record;

  LoopSystemBase(const Scenario& sc, bool allow_structured)
      : sc_(sc), p_(sc.sgcmg()), controller_(reference::sgcmg::make_rcac_config<double>(sc), allow_structured),
        command_(sc), noise_(sc.noise_seed) {}

  Sample sample(int k, double t_s, const State& x) {
    Sample smp = reference::sgcmg::measure<double>(k, t_s, Eigen::Map<const Mat3>(x.data()), x.template segment<3>(9),
                                                   self().gimbal_angle(x), p_.omega_noise_std_rad_s, noise_, command_,
                                                   sc_.a);
    smp.min_singular_value = self().min_sv(x);
    return smp;
  }
  void control(int k, Sample& smp) { controller_.step(k, smp.z, smp.u); }
  double omega_norm(const State& x) const { return std::sqrt(x.template segment<3>(9).squaredNorm()); }
  double omega_bound() const { return sc_.omega_divergence_bound_rad_s; }
  const Controller& controller() const { return controller_; }
  Eigen::VectorXd Theta_vec() const { return controller_.Theta(); }

 protected:
  /// x(0) with R_B(0) and ω(0) of the scenario; the gimbal angles are the CMG variant's.
  State initial_attitude_and_rate() const {
    State x = State::Zero();
    Eigen::Map<Mat3>(x.data()) = reference::sgcmg::initial_attitude<double>(sc_);
    x.template segment<3>(9) = sc_.initial_omega_rad_s;
    return x;
  }
  const Derived& self() const { return static_cast<const Derived&>(*this); }
  const Scenario& sc_;
  const rcac::sgcmg::Parameters& p_;
  Controller controller_;
  reference::CommandSchedule<double> command_;
  NoiseStream noise_;
};

class CmgLoopSystem : public LoopSystemBase<CmgLoopSystem, 16> {
 public:
  CmgLoopSystem(const Scenario& sc, bool allow_structured)
      : LoopSystemBase(sc, allow_structured), plant_(make_cmg_plant(p_)), servo_(p_, kWheels) {}
  /// The common sample, and with the servo of A-14 w(t_k) from the previous interval's closed form.
  Sample sample(int k, double t_s, const State& x) {
    Sample smp = LoopSystemBase::sample(k, t_s, x);
    if (servo_.on()) smp.gimbal_rate_rad_s = servo_.at_sample(k, t_s, u_prev_);
    return smp;
  }
  void control(int k, Sample& smp) {
    LoopSystemBase::control(k, smp);
    u_prev_ = smp.u.head<4>();
  }
  State initial_state() const {
    State x = initial_attitude_and_rate();
    x.template segment<kWheels>(12) = reference::sgcmg::initial_gimbal_angle_rad<double>(p_);
    return x;
  }
  void rhs(double t, const State& x, const Sample& held, State& xdot) const {
    if (!servo_.on()) {
      cmg_rhs(plant_, x, held.u.head<4>(), xdot);
      return;
    }
    Vec4 w, w_dot;  // the servo's known forcing at s = t − t_k
    servo_.forcing(Vec4(held.u.head<4>()), t, held.t_s, w, w_dot);
    cmg_rhs_servo(plant_, x, w, w_dot, xdot);
  }
  SmallVec gimbal_angle(const State& x) const { return x.tail<4>(); }
  double min_sv(const State& x) const {
    CmgMatrices m;
    cmg_matrices(plant_, x.tail<4>(), x.segment<3>(9), m);
    return min_singular_value(m.B_cmg);
  }

 private:
  CmgPlant plant_;
  Vec4 u_prev_ = Vec4::Zero();  ///< u_k of the current interval
  reference::sgcmg::GimbalServo<double, Vec4> servo_;  ///< A-14
};

class ThrusterLoopSystem : public LoopSystemBase<ThrusterLoopSystem, 12> {
 public:
  ThrusterLoopSystem(const Scenario& sc, bool allow_structured)
      : LoopSystemBase(sc, allow_structured), plant_(make_thruster_plant(p_)) {}
  State initial_state() const { return initial_attitude_and_rate(); }
  void rhs(double, const State& x, const Sample& held, State& xdot) const {
    thruster_rhs(plant_, x, held.u.head<3>(), xdot);
  }
  SmallVec gimbal_angle(const State&) const { return SmallVec(0); }
  double min_sv(const State&) const { return std::numeric_limits<double>::quiet_NaN(); }

 private:
  ThrusterPlant plant_;
};

template <class System> FastRunResult run(const Scenario& sc, const FastSettings& settings) {
  System system(sc, settings.allow_structured);
  FastRunResult result;
  Dopri5<System::State::RowsAtCompileTime> integrator(settings.integrator_options(sc.integrator_tolerance));
  result.rcac_update = system.controller().update_name();
  run_closed_loop(system, integrator, sample_intervals(sc), sc.sample_time_s, settings, result, [&](const Record& r) {
    if (settings.on_sample) settings.on_sample(r);
  });
  result.integrator = record_of(integrator);
  result.Theta_final = system.controller().Theta();
  if (settings.keep_P_final) result.P_final = system.controller().P();
  return result;
}

}  // namespace

FastRunResult simulate(const Scenario& s, const FastSettings& settings) {
  validate(s);
  return s.sgcmg().variant == Variant::Cmg ? run<CmgLoopSystem>(s, settings) : run<ThrusterLoopSystem>(s, settings);
}

}  // namespace rcac::fast::sgcmg
