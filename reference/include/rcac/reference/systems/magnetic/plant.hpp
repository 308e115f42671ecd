// System B's plant (Cruz & Bernstein (B.1–B.2); docs/MODEL.md §8), generic in the scalar type and
// in the environment that supplies the field (the reference one, environment.hpp, or the fast
// path's, built on GeographicLib):
//   J ω̇ = (J ω) × ω + τ,   Ṙ = R ω^×,   τ = d × b(t) = −b(t)^× d,   b(t) = R(t)ᵀ B_I(t) (T),
// with R the body-to-inertial attitude, J constant, and the coil dipole d (A·m²) held over the
// sample interval while the field b(t) changes along the orbit: f(t, x, d).
#pragma once

#include "rcac/reference/rotation.hpp"
#include "rcac/reference/systems/magnetic/allocation.hpp"

#include <Eigen/Dense>

namespace rcac::reference::magnetic {

/// 1 nT in tesla (the field model gives nT; the torque of a dipole in A·m² needs T).
template <class T> T tesla_per_nT() { return T(1) / T(1000000000); }

/// State layout x = [vec R (9, column-major); ω (3)]: the reference path holds it in VecX<T>
/// (its integrator's type), the fast path in a fixed-size vector; the code below takes either.
inline constexpr int kStateDim = 12;
template <class State> auto state_R(const State& x) {
  using T = typename State::Scalar;
  return Eigen::Map<const Mat3<T>>(x.data());
}
template <class State> auto state_omega(const State& x) { return x.template segment<3>(9); }
template <class State, class T> State pack_state(const Mat3<T>& R, const Vec3<T>& omega) {
  State x(kStateDim);
  Eigen::Map<Mat3<T>>(x.data()) = R;
  x.template segment<3>(9) = omega;
  return x;
}

template <class T, class Environment> class Plant {
 public:
  Plant(const Mat3<T>& J_kgm2, Environment environment)
      : J_(J_kgm2), J_inv_(J_kgm2.inverse()), environment_(std::move(environment)) {}

  /// The body-frame field b = Rᵀ B_I(t), nT.
  Vec3<T> body_field_nT(const T& t_s, const Mat3<T>& R) const {
    return R.transpose() * environment_.field_inertial_nT(t_s);
  }

  /// ẋ = f(t, x, d) of (B.1–B.2) with the torque of the held dipole d in the field at t.
  template <class State> void rhs(const T& t_s, const State& x, const Vec3<T>& dipole_Am2, State& xdot) const {
    rhs_in_field(x, dipole_Am2, Vec3<T>(body_field_nT(t_s, state_R(x)) * tesla_per_nT<T>()), xdot);
  }

  /// The same, given the body-frame field b (T) at the state's time.
  template <class State>
  void rhs_in_field(const State& x, const Vec3<T>& dipole_Am2, const Vec3<T>& b_T, State& xdot) const {
    const Mat3<T> R = state_R(x);
    const Vec3<T> omega = state_omega(x);
    const Vec3<T> tau = magnetic_torque(dipole_Am2, b_T);
    xdot.resize(kStateDim);
    Eigen::Map<Mat3<T>>(xdot.data()) = R * cross_matrix(omega);              // (B.2)
    xdot.template segment<3>(9) = J_inv_ * (Vec3<T>((J_ * omega).cross(omega)) + tau);  // (B.1)
  }

  const Mat3<T>& J() const { return J_; }
  const Environment& environment() const { return environment_; }

 private:
  Mat3<T> J_, J_inv_;
  Environment environment_;
};

/// Kinetic energy ½ ωᵀ J ω (J) and inertial angular momentum R J ω (N·m·s): both constant when
/// τ = 0 (the conservation proof check).
template <class T> T kinetic_energy_J(const Mat3<T>& J, const Vec3<T>& omega) { return T(omega.dot(J * omega)) / T(2); }
template <class T> Vec3<T> inertial_momentum_Nms(const Mat3<T>& J, const Mat3<T>& R, const Vec3<T>& omega) {
  return R * (J * omega);
}

}  // namespace rcac::reference::magnetic
