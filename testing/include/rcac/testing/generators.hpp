// RapidCheck generators for property tests of RCAC attitude code (this project's and yours).
//
// Every generator builds its value from integers, so the same counterexample is exact in double,
// long double and multiprecision, and shrinks towards simple values (small angles, axes on e_i).
// Physical meaning first: rotations come from an axis and an angle, inertias from principal moments
// that satisfy the triangle inequality and a rotation, RCAC data from bounded regressors.
//
// Example (your own implementation `my_rodrigues`, checked for RᵀR = I):
//
//   #include <rapidcheck.h>
//   #include "rcac/testing/generators.hpp"
//   int main() {
//     rc::check("R(phi, xi) is orthogonal", [] {
//       const auto [axis, angle] = *rcac::testing::axis_angle<double>();
//       const Eigen::Matrix3d R = my_rodrigues(angle, axis);
//       RC_ASSERT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-14);
//     });
//   }
#pragma once

#include <rapidcheck.h>

#include <Eigen/Dense>
#include <utility>

#include "rcac/reference/rotation.hpp"

namespace rcac::testing {

/// k / 2^bits for an integer k in [-2^bits, 2^bits]: a number in [-1, 1] exact in every binary type.
template <class T> rc::Gen<T> signed_unit(int bits = 20) {
  const int n = 1 << bits;
  return rc::gen::map(rc::gen::inRange(-n, n + 1), [n](int k) { return T(k) / T(n); });
}

/// A number in [lo, hi] on a grid of (hi − lo)/2^bits.
template <class T> rc::Gen<T> in_range(double lo, double hi, int bits = 20) {
  return rc::gen::map(signed_unit<T>(bits), [lo, hi](const T& x) { return T(lo) + (T(hi) - T(lo)) * (x + T(1)) / T(2); });
}

/// A non-zero axis with integer components in [-1000, 1000] (not normalized: callers normalize).
template <class T> rc::Gen<Vec3<T>> axis() {
  return rc::gen::suchThat(
      rc::gen::map(rc::gen::tuple(rc::gen::inRange(-1000, 1001), rc::gen::inRange(-1000, 1001),
                                  rc::gen::inRange(-1000, 1001)),
                   [](const std::tuple<int, int, int>& t) {
                     return Vec3<T>(T(std::get<0>(t)), T(std::get<1>(t)), T(std::get<2>(t)));
                   }),
      [](const Vec3<T>& v) { return v.squaredNorm() > T(0); });
}

/// An angle in radians from an integer number of millidegrees in [-max_deg, max_deg].
template <class T> rc::Gen<T> angle_rad(int max_deg = 180) {
  return rc::gen::map(rc::gen::inRange(-max_deg * 1000, max_deg * 1000 + 1),
                      [](int mdeg) { return deg_to_rad(T(mdeg) / T(1000)); });
}

/// (axis, angle in radians).
template <class T> rc::Gen<std::pair<Vec3<T>, T>> axis_angle(int max_deg = 180) {
  return rc::gen::pair(axis<T>(), angle_rad<T>(max_deg));
}

/// A rotation R(φ, ξ) (A.33) from a random axis and angle.
template <class T> rc::Gen<Mat3<T>> rotation() {
  return rc::gen::map(axis_angle<T>(), [](const std::pair<Vec3<T>, T>& p) {
    return reference::rodrigues(p.second, p.first);
  });
}

/// Principal moments in [lo, hi], kg·m², satisfying the triangle inequality λ_i + λ_j ≥ λ_k.
template <class T> rc::Gen<Vec3<T>> principal_moments(double lo = 1, double hi = 30) {
  return rc::gen::suchThat(
      rc::gen::map(rc::gen::tuple(in_range<T>(lo, hi, 12), in_range<T>(lo, hi, 12), in_range<T>(lo, hi, 12)),
                   [](const std::tuple<T, T, T>& l) { return Vec3<T>(std::get<0>(l), std::get<1>(l), std::get<2>(l)); }),
      [](const Vec3<T>& l) { return l(0) + l(1) >= l(2) && l(0) + l(2) >= l(1) && l(1) + l(2) >= l(0); });
}

/// An inertia Rᵀ diag(λ) R, kg·m², from principal moments and a rotation.
template <class T> rc::Gen<Mat3<T>> inertia(double lo = 1, double hi = 30) {
  return rc::gen::map(rc::gen::pair(principal_moments<T>(lo, hi), rotation<T>()),
                      [](const std::pair<Vec3<T>, Mat3<T>>& p) {
                        return Mat3<T>(p.second.transpose() * p.first.asDiagonal() * p.second);
                      });
}

/// A vector with entries in [-scale, scale].
template <class T> rc::Gen<VecX<T>> vector(int n, double scale = 1) {
  return rc::gen::map(rc::gen::container<std::vector<T>>(n, signed_unit<T>()), [scale](const std::vector<T>& v) {
    VecX<T> x(v.size());
    for (size_t i = 0; i < v.size(); ++i) x(i) = T(scale) * v[i];
    return x;
  });
}

}  // namespace rcac::testing
