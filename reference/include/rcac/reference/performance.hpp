// The attitude error of docs/MODEL.md §3, common to both systems: R̃, ω̃, S, s of (A.18), (A.20–A.22),
// and the command frame (A.16). Each system forms its own z from them: System A z = [ω̃; S; s]
// (A.23), System B z = [ω̃; S] (B.39).
#pragma once

#include "rcac/reference/rotation.hpp"
#include "rcac/scenario/scenario.hpp"

#include <algorithm>
#include <vector>

namespace rcac::reference {

template <class T> struct Performance {
  Mat3<T> R_tilde;      ///< (A.18) R̃ = R_Cᵀ R_B
  Vec3<T> omega_tilde;  ///< (A.20) ω̃ = ω − R̃ᵀ ω_C, rad/s
  Vec3<T> S;            ///< (A.21)
  T s;                  ///< (A.22)
};

/// (A.21) S = Σ_i a_i (R̃ᵀ e_i) × e_i, written as the sum (the tests check the component form).
template <class T> Vec3<T> attitude_error_S(const Mat3<T>& R_tilde, const Vec3<T>& a) {
  Vec3<T> S = Vec3<T>::Zero();
  for (int i = 0; i < 3; ++i) {
    const Vec3<T> ei = Vec3<T>::Unit(i);
    S += a(i) * (R_tilde.transpose() * ei).cross(ei);
  }
  return S;
}

/// (A.22) s = tr(A − A R̃), A = diag(a), evaluated as printed. (Σ a_i (1 − R̃_ii) is the same number
/// with one rounding less near R̃ = I, where a_i − a_i R̃_ii cancels; changing the evaluation here
/// would change every reference trace, so it is left for a decision of its own.)
template <class T> T attitude_error_s(const Mat3<T>& R_tilde, const Vec3<T>& a) {
  const Mat3<T> A = a.asDiagonal();
  return (A - A * R_tilde).trace();
}

/// (A.18), (A.20–A.22) from the bus attitude and rate and the command attitude and rate.
template <class T>
Performance<T> performance(const Mat3<T>& R_B, const Vec3<T>& omega, const Mat3<T>& R_C,
                           const Vec3<T>& omega_C, const Vec3<T>& a) {
  Performance<T> p;
  p.R_tilde = R_C.transpose() * R_B;
  p.omega_tilde = omega - p.R_tilde.transpose() * omega_C;
  p.S = attitude_error_S(p.R_tilde, a);
  p.s = attitude_error_s(p.R_tilde, a);
  return p;
}

/// The command frame at sample k.
template <class T> struct CommandAtSample {
  Mat3<T> R_C;
  Vec3<T> omega_C;  ///< rad/s, command-frame components
};

/// ω_C piecewise constant on sample-aligned segments, and R_C from Poisson's equation (A.16)
/// solved exactly: R_C(t) = R_C(0) Π_segments R(|ω_j| d_j(t), ω_j), d_j(t) the time spent in
/// segment j before t (segments in time order). The segments are read once, at construction.
template <class T> class CommandSchedule {
 public:
  explicit CommandSchedule(const Scenario& sc)
      : R_C0_(rodrigues(deg_to_rad(T(sc.command_attitude.angle_deg)), exact_cast<T>(sc.command_attitude.axis))),
        Ts_(T(sc.sample_time_s)) {
    using std::sqrt;
    for (const RateSegment& seg : sc.command_rate) {
      Segment g;
      g.k0 = sample_index(sc, seg.t_start_s, "command_rate.t_start_s");
      g.k1 = sample_index(sc, seg.t_end_s, "command_rate.t_end_s");
      g.omega = exact_cast<T>(seg.omega_rad_s);
      g.rate = sqrt(g.omega.squaredNorm());
      segments_.push_back(g);
    }
  }

  CommandAtSample<T> at(int k) const {
    CommandAtSample<T> c{R_C0_, Vec3<T>::Zero()};
    for (const Segment& g : segments_) {
      if (k >= g.k0 && k < g.k1) c.omega_C = g.omega;
      const int samples_inside = std::max(0, std::min(k, g.k1) - g.k0);
      if (samples_inside > 0 && g.rate > T(0)) c.R_C = (c.R_C * rodrigues(T(g.rate * T(samples_inside) * Ts_), g.omega)).eval();
    }
    return c;
  }

 private:
  struct Segment {
    int k0 = 0, k1 = 0;
    Vec3<T> omega;
    T rate;
  };
  Mat3<T> R_C0_;
  T Ts_;
  std::vector<Segment> segments_;
};

/// The command frame at sample k (for one-off evaluations; the loop keeps a CommandSchedule).
template <class T> CommandAtSample<T> command_at_sample(const Scenario& sc, int k) { return CommandSchedule<T>(sc).at(k); }

}  // namespace rcac::reference
