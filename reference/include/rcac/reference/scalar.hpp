// The working precision of the reference path.
//
// The reference path is written once, as templates over a scalar type T, and instantiated with
// `long double` and with Boost.Multiprecision binary floats (expression templates off, which is
// what Eigen and `auto` need). Tolerances derive from numeric_limits<T>, never from double.
#pragma once

#include "rcac/reference/notation.hpp"

#include <Eigen/Dense>
#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace rcac {

/// 50 decimal digits (168-bit significand), the project's reference precision.
using mp50 = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<50>,
                                           boost::multiprecision::et_off>;
/// 100 decimal digits, used to certify the digits of mp50 results.
using mp100 = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<100>,
                                            boost::multiprecision::et_off>;

template <class T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T> using Mat3 = Eigen::Matrix<T, 3, 3>;
template <class T> using VecX = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <class T> using MatX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

template <class T> T pi() { return boost::math::constants::pi<T>(); }

/// Degrees to radians in the working precision (the input in degrees is exact, the conversion is not).
template <class T> T deg_to_rad(const T& deg) { return deg * pi<T>() / T(180); }
template <class T> T rad_to_deg(const T& rad) { return rad * T(180) / pi<T>(); }

template <class T> T epsilon() { return std::numeric_limits<T>::epsilon(); }

/// ε^(5/6), the reference integrator's default tolerance, computed with + − × ÷ only, so that it is
/// the same bits from every compiler. Not std::pow(ε, T(5)/T(6)): in long double that is the C
/// library's powl, which g++ folds at compile time and clang++ calls at run time, and the two
/// differ in the last bit (docs/TOOLCHAINS.md). ε = 2^−b, so ε^(5/6) = 2^−q · 2^−r/6
/// with 5b = 6q + r; the sixth root c = 2^−r/6 is Newton's iteration for c⁶ = 2^−r from c = 1,
/// which decreases to the root. Within an ulp of the exact value (pow is some ten ulps off in
/// long double, from the rounded exponent 5/6).
template <class T> T eps_five_sixths() {
  const int b = std::numeric_limits<T>::digits - 1;
  const int q = 5 * b / 6, r = 5 * b % 6;
  T target = T(1);
  for (int i = 0; i < r; ++i) target /= T(2);
  T c = T(1);
  for (int it = 0; it < 200; ++it) {
    const T c2 = c * c, c5 = c2 * c2 * c;
    const T next = (T(5) * c + target / c5) / T(6);
    if (!(next < c)) break;  // no longer decreasing: converged to the last bit
    c = next;
  }
  for (int i = 0; i < q; ++i) c /= T(2);  // exact: powers of two
  return c;
}

template <class T> std::string precision_name();
template <> inline std::string precision_name<double>() { return "double"; }
template <> inline std::string precision_name<long double>() { return "long-double"; }
template <> inline std::string precision_name<mp50>() { return "mp50"; }
template <> inline std::string precision_name<mp100>() { return "mp100"; }

/// True when every entry is finite.
template <class Derived> bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  using std::isfinite;
  using boost::multiprecision::isfinite;
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!isfinite(m(i, j))) return false;
  return true;
}

/// Convert an Eigen matrix of doubles (scenario inputs) exactly into T.
template <class T, class Derived> auto exact_cast(const Eigen::MatrixBase<Derived>& m) {
  return m.template cast<T>().eval();
}

}  // namespace rcac
