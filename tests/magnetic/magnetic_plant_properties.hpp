// Properties of System B's plant (B.1–B.2) in the field along the orbit, for any scalar T: random
// inertias, states, dipoles, dates and times (tests/magnetic/test_magnetic_plant*.cpp run them in long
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

namespace rcac::testing::magnetic_plant {

/// The retrospective control of one block (reference/.../magnetic/rcac.hpp) is the exact minimizer
/// of (z − H u_prev + H û)ᵀ R_Z (…) + ûᵀ R_U û: it solves the normal equations
/// (Hᵀ R_Z H + R_U) û = −Hᵀ R_Z (z − H u_prev) (B.23–B.26), and any perturbation raises the cost.
/// Weights from the paper's scale (ε = 1e-5, ε²) to 1.
template <class T> void retrospective_control_is_the_minimizer() {
  const int l_u = *rc::gen::element(1, 3), l_z = 2 * l_u;
  MatX<T> H(l_z, l_u);
  for (int i = 0; i < l_z; ++i)
    for (int j = 0; j < l_u; ++j) H(i, j) = T(grid(-10, 10));
  VecX<T> z(l_z), u_prev(l_u), R_Z(l_z), R_U(l_u);
  const double eps = std::pow(10.0, -grid(0, 5));
  for (int i = 0; i < l_z; ++i) {
    z(i) = T(grid(-1, 1));
    R_Z(i) = T(i < l_z / 2 ? eps : eps * eps);
  }
  for (int i = 0; i < l_u; ++i) {
    u_prev(i) = T(grid(-1e-3, 1e-3));
    R_U(i) = T(std::pow(10.0, -grid(0, 6)));
  }
  const VecX<T> u_hat = refm::retrospective_control<T>(H, z, u_prev, R_Z, R_U);
  const MatX<T> A = H.transpose() * R_Z.asDiagonal() * H + MatX<T>(R_U.asDiagonal());
  const VecX<T> b = -(H.transpose() * R_Z.asDiagonal() * (z - H * u_prev));
  const VecX<T> residual = A * u_hat - b;
  RC_ASSERT(residual.cwiseAbs().maxCoeff() <= ulps<T>(1e4, T(A.cwiseAbs().maxCoeff() * u_hat.cwiseAbs().maxCoeff() +
                                                            b.cwiseAbs().maxCoeff())));
  const auto cost = [&](const VecX<T>& v) {
    const VecX<T> r = z - H * u_prev + H * v;
    return T(r.dot(R_Z.asDiagonal() * r) + v.dot(R_U.asDiagonal() * v));
  };
  const T J0 = cost(u_hat);
  for (int i = 0; i < l_u; ++i) {
    VecX<T> d = VecX<T>::Zero(l_u);
    d(i) = T(1e-3) * (abs(u_hat(i)) + T(1e-6));
    RC_ASSERT(cost(VecX<T>(u_hat + d)) >= J0);
    RC_ASSERT(cost(VecX<T>(u_hat - d)) >= J0);
  }
}

}  // namespace rcac::testing::magnetic_plant

namespace rcac::testing::magnetic_plant {

/// The RLS step with the unit term, applied to a sequence (φ_j, û_j) from Θ₀ = 0, P₀ = p₀ I, gives
/// the batch minimizer Θ = (Σ û_j φ_jᵀ)(P₀⁻¹ + Σ φ_j φ_jᵀ)⁻¹ and P = (P₀⁻¹ + Σ φ_j φ_jᵀ)⁻¹ (B.31–B.33,
/// B-1 default); the printed normalization is a projection: Θφ = û and Pφ = 0 after the step.
template <class T> void rls_is_the_batch_minimizer() {
  const int l_u = *rc::gen::inRange(1, 4), n_phi = *rc::gen::inRange(2, 7), N = *rc::gen::inRange(1, 9);
  const T p0 = T(std::pow(10.0, grid(-1, 2)));
  MatX<T> Theta = MatX<T>::Zero(l_u, n_phi), P = MatX<T>(MatX<T>::Identity(n_phi, n_phi) * p0);
  MatX<T> info = MatX<T>(MatX<T>::Identity(n_phi, n_phi) / p0), cross = MatX<T>::Zero(l_u, n_phi);
  for (int j = 0; j < N; ++j) {
    VecX<T> phi(n_phi), u_hat(l_u);
    for (int i = 0; i < n_phi; ++i) phi(i) = T(grid(-1, 1));
    for (int i = 0; i < l_u; ++i) u_hat(i) = T(grid(-1, 1));
    refm::rls_step<T>(Theta, P, phi, u_hat, rcac::magnetic::RlsNormalization::UnitTerm);
    info += phi * phi.transpose();
    cross += u_hat * phi.transpose();
  }
  const MatX<T> batch_P = info.ldlt().solve(MatX<T>(MatX<T>::Identity(n_phi, n_phi)));
  const MatX<T> batch_Theta = cross * batch_P;
  const T scale = T(1) + batch_Theta.cwiseAbs().maxCoeff();
  RC_ASSERT((Theta - batch_Theta).cwiseAbs().maxCoeff() <= ulps<T>(1e5, T(scale * p0 * T(100))));
  RC_ASSERT((P - batch_P).cwiseAbs().maxCoeff() <= ulps<T>(1e5, T(p0 * T(100))));
  RC_ASSERT(P == MatX<T>(P.transpose()));  // the mirrored downdate keeps P exactly symmetric

  // B-1 as printed: a projection onto û along φ.
  VecX<T> phi(n_phi), u_hat(l_u);
  for (int i = 0; i < n_phi; ++i) phi(i) = T(grid(-1, 1));
  for (int i = 0; i < l_u; ++i) u_hat(i) = T(grid(-1, 1));
  RC_PRE(phi.squaredNorm() > T(1e-3));
  MatX<T> Theta2 = Theta, P2 = MatX<T>(MatX<T>::Identity(n_phi, n_phi) * p0);
  refm::rls_step<T>(Theta2, P2, phi, u_hat, rcac::magnetic::RlsNormalization::Printed);
  RC_ASSERT((Theta2 * phi - u_hat).cwiseAbs().maxCoeff() <= ulps<T>(1e4, T(scale * n_phi)));
  RC_ASSERT((P2 * phi).cwiseAbs().maxCoeff() <= ulps<T>(1e4, T(p0 * n_phi)));
}

}  // namespace rcac::testing::magnetic_plant

namespace rcac::testing::magnetic_plant {

/// B-3: with a constant H and a horizon longer than the run, "refit_all" (every retrospective
/// control refitted by the batch solve) and the default "newest" (the RLS step with the unit term)
/// minimize the same cost, so the two blocks give the same Θ and u at every step.
template <class T> void refit_all_with_a_constant_H_is_the_rls() {
  const int l_u = *rc::gen::element(1, 3), l_z = 2 * l_u, N = *rc::gen::inRange(2, 25);
  rcac::magnetic::Parameters p;
  p.n_c = *rc::gen::inRange(1, 4);
  p.P0 = std::pow(10.0, grid(-1, 2));
  p.R_U = std::pow(10.0, -grid(0, 3));
  rcac::magnetic::Parameters q = p;
  q.retrospective_fit = rcac::magnetic::RetrospectiveFit::RefitAll;
  refm::RcacBlock<T> newest(l_u, l_z, p, 1000), refit(l_u, l_z, q, 1000);
  MatX<T> H(l_z, l_u);
  for (int i = 0; i < l_z; ++i)
    for (int j = 0; j < l_u; ++j) H(i, j) = T(grid(-1, 1));
  const VecX<T> R_Z = VecX<T>::Ones(l_z), R_U = VecX<T>::Constant(l_u, T(p.R_U));
  for (int k = 0; k < N; ++k) {
    VecX<T> z(l_z);
    for (int i = 0; i < l_z; ++i) z(i) = T(grid(-1, 1));
    const VecX<T> u1 = newest.step(z, H, R_Z, R_U), u2 = refit.step(z, H, R_Z, R_U);
    const T scale = T(1) + newest.Theta().cwiseAbs().maxCoeff();
    RC_ASSERT((newest.Theta() - refit.Theta()).cwiseAbs().maxCoeff() <= ulps<T>(1e6, T(scale * T(p.P0) * T(100))));
    RC_ASSERT((u1 - u2).cwiseAbs().maxCoeff() <= ulps<T>(1e7, T(scale * T(p.P0) * T(100) * (T(1) + u1.cwiseAbs().maxCoeff()))));
  }
}

}  // namespace rcac::testing::magnetic_plant
