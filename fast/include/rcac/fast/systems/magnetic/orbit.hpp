// The Table 1 circular orbit in double (System B); the formulas and the frame are those of
// reference/include/rcac/reference/systems/magnetic/orbit.hpp.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace rcac::fast::magnetic {

struct CircularOrbit {
  double inclination_rad = 87.0 * M_PI / 180.0;
  double raan_rad = 0.0;
  double argument_of_perigee_rad = 0.0;
  double mean_anomaly_at_t0_rad = 0.0;
  double period_s = 5615.0;
  double mu_m3_s2 = 3.986004418e14;

  double mean_motion_rad_s() const { return 2.0 * M_PI / period_s; }
  double semi_major_axis_m() const { return std::cbrt(mu_m3_s2 / (mean_motion_rad_s() * mean_motion_rad_s())); }

  Eigen::Vector3d position_m(double t_s) const {
    const double u = argument_of_perigee_rad + mean_anomaly_at_t0_rad + mean_motion_rad_s() * t_s;
    const double cu = std::cos(u), su = std::sin(u), ci = std::cos(inclination_rad), si = std::sin(inclination_rad);
    const double cO = std::cos(raan_rad), sO = std::sin(raan_rad);
    return semi_major_axis_m() * Eigen::Vector3d(cO * cu - sO * su * ci, sO * cu + cO * su * ci, su * si);
  }
  Eigen::Vector3d velocity_m_s(double t_s) const {
    const double u = argument_of_perigee_rad + mean_anomaly_at_t0_rad + mean_motion_rad_s() * t_s;
    const double cu = std::cos(u), su = std::sin(u), ci = std::cos(inclination_rad), si = std::sin(inclination_rad);
    const double cO = std::cos(raan_rad), sO = std::sin(raan_rad);
    return semi_major_axis_m() * mean_motion_rad_s() *
           Eigen::Vector3d(-cO * su - sO * cu * ci, -sO * su + cO * cu * ci, cu * si);
  }
};

}  // namespace rcac::fast::magnetic
