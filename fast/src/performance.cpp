#include "rcac/fast/performance.hpp"

#include "rcac/reference/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace rcac::fast {

Vec7 performance_z(const Mat3& R_B, const Vec3& omega, const Mat3& R_C, const Vec3& omega_C, const Vec3& a) {
  const Mat3 Rt = R_C.transpose() * R_B;  // (A.18)
  Vec7 z;
  z.head<3>() = omega - Rt.transpose() * omega_C;      // (A.20)
  z(3) = a(2) * Rt(2, 1) - a(1) * Rt(1, 2);            // (A.21)
  z(4) = a(0) * Rt(0, 2) - a(2) * Rt(2, 0);
  z(5) = a(1) * Rt(1, 0) - a(0) * Rt(0, 1);
  z(6) = a(0) * (1 - Rt(0, 0)) + a(1) * (1 - Rt(1, 1)) + a(2) * (1 - Rt(2, 2));  // (A.22)
  return z;
}

double eigenangle_deg(const Mat3& R) {
  const double c = (R.trace() - 1) / 2;
  const Vec3 v((R(2, 1) - R(1, 2)) / 2, (R(0, 2) - R(2, 0)) / 2, (R(1, 0) - R(0, 1)) / 2);
  return std::atan2(std::sqrt(v.squaredNorm()), c) * 180.0 / rcac::pi<double>();  // (A.36)
}

CommandSchedule::CommandSchedule(const Scenario& s)
    : R_C0_(reference::rodrigues(rcac::deg_to_rad(s.command_attitude.angle_deg),
                                 Vec3(s.command_attitude.axis))),
      Ts_(s.sample_time_s) {
  for (const RateSegment& seg : s.command_rate) {
    Segment g;
    g.k0 = sample_index(s, seg.t_start_s, "command_rate.t_start_s");
    g.k1 = sample_index(s, seg.t_end_s, "command_rate.t_end_s");
    g.w = seg.omega_rad_s;
    g.rate = std::sqrt(g.w.squaredNorm());
    segments_.push_back(g);
  }
}

Command CommandSchedule::at(int k) const {
  // Poisson's equation (A.16) solved exactly over the sample-aligned segments, in the order and
  // arithmetic of reference::command_at_sample.
  Command c{R_C0_, Vec3::Zero()};
  for (const Segment& g : segments_) {
    if (k >= g.k0 && k < g.k1) c.omega_C = g.w;
    const int inside = std::max(0, std::min(k, g.k1) - g.k0);
    if (inside > 0 && g.rate > 0) c.R_C = (c.R_C * reference::rodrigues(g.rate * double(inside) * Ts_, g.w)).eval();
  }
  return c;
}

}  // namespace rcac::fast
