// Properties of System B's plant (B.1–B.2) in the field along the orbit, for any scalar T: random
// inertias, states, dipoles, dates and times (tests/test_magnetic_plant*.cpp run them in long
// double and in 50 digits).
#pragma once

#include "property_support.hpp"
#include "rcac/reference/systems/magnetic/system.hpp"

#include <rapidcheck.h>

#include <cstdio>
#include <string>

namespace rcac::testing::magnetic_plant {

namespace refm = rcac::reference::magnetic;
using reference::cross_matrix;
using reference::rodrigues;
using std::abs;

/// A UTC epoch from 1900 to 2029 (day ≤ 28: every month has it).
inline std::string random_epoch() {
  char text[40];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d", *rc::gen::inRange(1900, 2030),
                *rc::gen::inRange(1, 13), *rc::gen::inRange(1, 29), *rc::gen::inRange(0, 24), *rc::gen::inRange(0, 60),
                *rc::gen::inRange(0, 60));
  return text;
}

/// An exact double in [lo, hi] on a grid of 2^-20 of the range (so every precision reads the same number).
inline double grid(double lo, double hi) { return lo + (hi - lo) * (*rc::gen::inRange(0, 1 << 20)) / double(1 << 20); }

template <class T> Vec3<T> random_vec(double lo, double hi) { return Vec3<T>(T(grid(lo, hi)), T(grid(lo, hi)), T(grid(lo, hi))); }

template <class T> Mat3<T> random_rotation() {
  Vec3<T> axis = random_vec<T>(-1, 1);
  if (axis.squaredNorm() == T(0)) axis = Vec3<T>::UnitX();
  return rodrigues(T(grid(-3.14, 3.14)), axis);
}

/// A physical inertia: principal moments with the triangle inequality, in random principal axes.
inline Eigen::Matrix3d random_inertia_kgm2() {
  const double l1 = grid(1, 20), l2 = grid(1, 20);
  const double l3 = grid(std::abs(l1 - l2) + 0.1, l1 + l2);
  const Eigen::Matrix3d Q = random_rotation<double>();
  return Q.transpose() * Eigen::Vector3d(l1, l2, l3).asDiagonal() * Q;
}

template <class T> struct Case {
  rcac::magnetic::Parameters p;
  T t_s;
  Mat3<T> R;
  Vec3<T> omega, dipole;
};

template <class T> Case<T> random_case() {
  Case<T> c;
  c.p.J_kgm2 = random_inertia_kgm2();
  c.p.J_kgm2 = (0.5 * (c.p.J_kgm2 + c.p.J_kgm2.transpose())).eval();
  c.p.epoch_utc = random_epoch();
  c.p.inclination_deg = grid(0, 180);
  c.t_s = T(grid(0, 20000));
  c.R = random_rotation<T>();
  c.omega = random_vec<T>(-0.1, 0.1);
  c.dipole = random_vec<T>(-10, 10);
  return c;
}

template <class T> using Plant = refm::Plant<T, refm::Environment<T>>;
template <class T> Plant<T> plant_of(const Case<T>& c) { return Plant<T>(exact_cast<T>(c.p.J_kgm2), refm::Environment<T>(c.p)); }

template <class T> struct Derivative {
  Mat3<T> R_dot;
  Vec3<T> omega_dot, torque;
};
template <class T> Derivative<T> evaluate(const Plant<T>& plant, const T& t, const Mat3<T>& R, const Vec3<T>& omega, const Vec3<T>& d) {
  VecX<T> x = refm::pack_state<VecX<T>>(R, omega), xdot;
  plant.rhs(t, x, d, xdot);
  const Vec3<T> b_T = plant.body_field_nT(t, R) * refm::tesla_per_nT<T>();
  return {Mat3<T>(refm::state_R(xdot)), Vec3<T>(refm::state_omega(xdot)), refm::magnetic_torque(d, b_T)};
}

template <class T> T norm(const Vec3<T>& v) {
  using std::sqrt;
  return sqrt(v.squaredNorm());
}

/// d/dt ½ ωᵀJω = ωᵀτ and d/dt (R J ω) = R τ, from the right-hand side: the gyroscopic term does
/// no work and exerts no inertial torque.
template <class T> void energy_and_momentum_rates() {
  const Case<T> c = random_case<T>();
  const Plant<T> plant = plant_of(c);
  const Derivative<T> f = evaluate(plant, c.t_s, c.R, c.omega, c.dipole);
  const Mat3<T>& J = plant.J();
  const T scale = norm(Vec3<T>(J * f.omega_dot)) + norm(Vec3<T>((J * c.omega).cross(c.omega))) + norm(f.torque);
  const T power = c.omega.dot(J * f.omega_dot) - c.omega.dot(f.torque);
  RC_ASSERT(abs(power) <= ulps<T>(200, T(scale * norm(c.omega))));
  const Vec3<T> H_dot = f.R_dot * (J * c.omega) + c.R * (J * f.omega_dot);
  RC_ASSERT(norm(Vec3<T>(H_dot - c.R * f.torque)) <= ulps<T>(200, scale));
}

/// Describing the same body in other body axes (J' = QᵀJQ, R' = RQ, ω' = Qᵀω, d' = Qᵀd) gives
/// the same motion: ω̇' = Qᵀω̇, Ṙ' = ṘQ, and the body field b' = Qᵀb.
template <class T> void body_axes_invariance() {
  const Case<T> c = random_case<T>();
  const Plant<T> plant = plant_of(c);
  const Mat3<T> Q = random_rotation<T>();
  const Plant<T> rotated(Mat3<T>(Q.transpose() * plant.J() * Q), refm::Environment<T>(c.p));
  const Derivative<T> f = evaluate(plant, c.t_s, c.R, c.omega, c.dipole);
  const Derivative<T> g = evaluate(rotated, c.t_s, Mat3<T>(c.R * Q), Vec3<T>(Q.transpose() * c.omega),
                                   Vec3<T>(Q.transpose() * c.dipole));
  const T scale = norm(f.omega_dot) + norm(c.omega) * norm(c.omega);
  RC_ASSERT(norm(Vec3<T>(g.omega_dot - Q.transpose() * f.omega_dot)) <= ulps<T>(2000, scale));
  RC_ASSERT((g.R_dot - f.R_dot * Q).cwiseAbs().maxCoeff() <= ulps<T>(100, norm(c.omega)));
  const Vec3<T> b = plant.body_field_nT(c.t_s, c.R), b2 = rotated.body_field_nT(c.t_s, Mat3<T>(c.R * Q));
  RC_ASSERT(norm(Vec3<T>(b2 - Q.transpose() * b)) <= ulps<T>(100, norm(b)));
}

/// The torque of a dipole is perpendicular to the field and to the dipole; the field is rotated,
/// not scaled, between the frames (|b| = |B_I| = |B_E|), and is of the Earth's size at these
/// altitudes (the orbit's a ≈ 6828 km: |B| between 15 and 70 µT).
template <class T> void torque_and_field_geometry() {
  const Case<T> c = random_case<T>();
  const Plant<T> plant = plant_of(c);
  const Derivative<T> f = evaluate(plant, c.t_s, c.R, c.omega, c.dipole);
  const Vec3<T> b = plant.body_field_nT(c.t_s, c.R);
  RC_ASSERT(abs(f.torque.dot(b)) <= ulps<T>(50, T(norm(f.torque) * norm(b))));
  RC_ASSERT(abs(f.torque.dot(c.dipole)) <= ulps<T>(50, T(norm(f.torque) * norm(c.dipole))));
  const refm::OrbitPoint<T> o = plant.environment().at(c.t_s);
  const refm::GaussCoefficients<T> k = refm::igrf14_at(plant.environment().epoch().decimal_year(T(0)));
  const T B_E = norm(Vec3<T>(refm::field_earth_fixed_nT(k, o.r_E_m)));
  RC_ASSERT(abs(norm(b) - B_E) <= ulps<T>(50, B_E));
  RC_ASSERT(abs(norm(o.B_I_nT) - B_E) <= ulps<T>(50, B_E));
  RC_ASSERT(B_E > T(15000));
  RC_ASSERT(B_E < T(70000));
  RC_ASSERT(abs(norm(o.r_I_m) - plant.environment().orbit().semi_major_axis_m()) <= ulps<T>(50, norm(o.r_I_m)));
}

/// The allocation (B.53) from a field, then the coils' saturation: within the limit per coil, the
/// dipole itself when it fits, and the scaled vector keeps the direction.
template <class T> void allocation_and_saturation() {
  const Vec3<T> u = random_vec<T>(-1e-3, 1e-3);
  Vec3<T> b = random_vec<T>(-6e-5, 6e-5);
  RC_PRE(norm(b) > T(1e-6));
  const Vec3<T> d = refm::dipole_for_torque(u, b);
  const double limit = grid(0.01, 100);
  const Vec3<T> clipped = refm::saturate_dipole<T>(d, limit, rcac::magnetic::DipoleClip::PerCoil);
  const Vec3<T> scaled = refm::saturate_dipole<T>(d, limit, rcac::magnetic::DipoleClip::ScaleVector);
  for (int i = 0; i < 3; ++i) {
    RC_ASSERT(abs(clipped(i)) <= T(limit));
    RC_ASSERT(abs(scaled(i)) <= T(limit));
    if (abs(d(i)) <= T(limit)) RC_ASSERT(clipped(i) == d(i));
  }
  if (d.cwiseAbs().maxCoeff() <= T(limit)) RC_ASSERT(scaled == d);
  RC_ASSERT(norm(Vec3<T>(scaled.cross(d))) <= ulps<T>(50, T(norm(scaled) * norm(d))));
  RC_ASSERT(scaled.dot(d) >= T(0));
  RC_ASSERT(refm::saturate_dipole<T>(d, std::nullopt, rcac::magnetic::DipoleClip::PerCoil) == d);
}

}  // namespace rcac::testing::magnetic_plant
