// Rotations: cross-product matrix, Rodrigues' formula (A.33), eigenangle (A.36).
#pragma once

#include "rcac/reference/scalar.hpp"

#include <stdexcept>

namespace rcac::reference {

/// x^×, so that x^× y = x × y (docs/MODEL.md §1).
template <class T> Mat3<T> cross_matrix(const Vec3<T>& x) {
  Mat3<T> m;
  m << T(0), -x(2), x(1),
       x(2), T(0), -x(0),
      -x(1), x(0), T(0);
  return m;
}

/// Inverse of cross_matrix: the vector of the skew part, vee(M) = ½ [M32 − M23, M13 − M31, M21 − M12].
template <class T> Vec3<T> vee(const Mat3<T>& m) {
  return Vec3<T>(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)) / T(2);
}

/// Unit vector along `axis`; throws if the axis is zero or not finite (non-unit axes are normalized,
/// docs/MODEL.md §1).
template <class T> Vec3<T> unit_axis(const Vec3<T>& axis) {
  using std::sqrt;
  if (!all_finite(axis)) throw std::invalid_argument("rotation axis is not finite");
  const T n = sqrt(axis.squaredNorm());
  if (!(n > T(0))) throw std::invalid_argument("rotation axis is zero");
  return axis / n;
}

/// (A.33) R(φ, ξ) = cos φ I₃ + (1 − cos φ) ξ ξᵀ + sin φ ξ^×, ξ = axis / |axis|, φ in radians.
template <class T> Mat3<T> rodrigues(const T& phi_rad, const Vec3<T>& axis) {
  using std::cos;
  using std::sin;
  const Vec3<T> xi = unit_axis(axis);
  const T c = cos(phi_rad), s = sin(phi_rad);
  return c * Mat3<T>::Identity() + (T(1) - c) * xi * xi.transpose() + s * cross_matrix(xi);
}

/// (A.36) eigenangle φ = acos((tr R − 1)/2), in radians, in [0, π].
/// Evaluated as atan2(|vee(R)|, (tr R − 1)/2), vee(R) = ½ [R32 − R23, R13 − R31, R21 − R12], which
/// equals (A.36) on SO(3) (sin φ = |vee(R)|)
/// and keeps full relative accuracy near 0 and π, where acos loses half the digits.
template <class T> T eigenangle_rad(const Mat3<T>& R) {
  using std::atan2;
  using std::sqrt;
  const T c = (R.trace() - T(1)) / T(2);
  const T s = sqrt(vee(R).squaredNorm());
  return atan2(s, c);
}

}  // namespace rcac::reference
