#include "rcac/fast/systems/magnetic/system.hpp"

#include "rcac/fast/systems/magnetic/rcac_block.hpp"

#include <cstdlib>

namespace rcac::fast::magnetic {

namespace {
constexpr double kDegToRad = M_PI / 180.0;

CircularOrbit orbit_of(const rcac::magnetic::Parameters& p) {
  CircularOrbit o;
  o.inclination_rad = p.inclination_deg * kDegToRad;
  o.raan_rad = p.raan_deg * kDegToRad;
  o.argument_of_perigee_rad = p.argument_of_perigee_deg * kDegToRad;
  o.mean_anomaly_at_t0_rad = p.mean_anomaly_at_epoch_deg * kDegToRad;
  o.period_s = p.orbit_period_s;
  return o;
}
}  // namespace

Environment::Environment(const rcac::magnetic::Parameters& p)
    : orbit_(orbit_of(p)), field_(2000.0) {
  const rcac::magnetic::Epoch e = rcac::magnetic::epoch_of(p);
  jd_a_ = static_cast<double>(e.julian_day_number) - 0.5;
  jd_b_ = std::strtod(e.seconds_of_day.c_str(), nullptr) / 86400.0;
  field_.set_decimal_year(decimal_year(jd_a_, jd_b_));  // held for the run, as in the reference
}

double Environment::era_rad(double t_s) const { return earth_rotation_angle_rad(jd_a_, jd_b_ + t_s / 86400.0); }

reference::magnetic::OrbitPoint<double> Environment::at(double t_s) const {
  reference::magnetic::OrbitPoint<double> o;
  o.r_I_m = orbit_.position_m(t_s);
  o.v_I_m_s = orbit_.velocity_m_s(t_s);
  o.era_rad = era_rad(t_s);
  o.r_E_m = inertial_to_earth_fixed(o.era_rad) * o.r_I_m;
  o.B_I_nT = field_inertial_nT(t_s);
  return o;
}

Eigen::Vector3d Environment::field_inertial_nT(double t_s) const {
  for (const Remembered& r : remembered_)
    if (r.t_s == t_s) return r.B_I_nT;
  newest_ ^= 1;
  remembered_[newest_] = {t_s, evaluate_field_inertial_nT(t_s)};
  return remembered_[newest_].B_I_nT;
}

Eigen::Vector3d Environment::evaluate_field_inertial_nT(double t_s) const {
  const Eigen::Matrix3d to_E = inertial_to_earth_fixed(era_rad(t_s));
  return to_E.transpose() * field_.earth_fixed_nT(to_E * orbit_.position_m(t_s));
}

FastRunResult simulate(const Scenario& sc, const FastSettings& settings) {
  validate(sc);
  Dopri5<reference::magnetic::kStateDim> integrator(settings.integrator_options(sc.integrator_tolerance));
  FastRunResult run;
  reference::magnetic::run_loop<double, State, RcacBlock>(sc, Environment(sc.magnetic()), integrator, settings, run);
  run.integrator = record_of(integrator);
  return run;
}

}  // namespace rcac::fast::magnetic
