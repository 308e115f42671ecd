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
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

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

/// Whether T is an interval type (rcac/reference/interval.hpp): its numbers are enclosures, printed
/// as two outward-rounded endpoints.
template <class T> struct IntervalTraits {
  static constexpr bool is_interval = false;
  template <class Compare> static bool decide(const char*, Compare&& compare) { return compare(); }
};
template <class T> inline constexpr bool is_interval_v = IntervalTraits<T>::is_interval;

/// A branch of a formula: `compare()`, which in interval arithmetic is an error naming `what` (for
/// example "the sign of φᵀPφ (B.32)") when the enclosures do not decide it. The plain comparison
/// in every other precision.
template <class T, class Compare> bool decide(const char* what, Compare&& compare) {
  return IntervalTraits<T>::decide(what, std::forward<Compare>(compare));
}

/// Cholesky A = L Lᵀ with plain substitutions: no pivoting and nothing on the side. The interval
/// precision's solver (SpdFactorization): Eigen's LDLT pivots and its LLT takes the L1 norm of A
/// (for rcond()), and its triangular solves skip zero right-hand sides; each is a comparison that
/// overlapping enclosures may not decide and the exact solution does not depend on. The one
/// decision here, that each pivot is positive, is a real one and is named.
template <class M> class PlainCholesky {
 public:
  using Scalar = typename M::Scalar;
  explicit PlainCholesky(const M& A) : L_(MatX<Scalar>::Zero(A.rows(), A.cols())) {
    using std::sqrt;
    for (Eigen::Index j = 0; j < A.rows(); ++j) {
      Scalar d = A(j, j);
      for (Eigen::Index k = 0; k < j; ++k) d -= L_(j, k) * L_(j, k);
      if (!decide<Scalar>("the positive definiteness of the matrix (a Cholesky pivot)", [&] { return d > Scalar(0); }))
        throw std::domain_error("the matrix is not positive definite (a Cholesky pivot is not positive)");
      L_(j, j) = sqrt(d);
      for (Eigen::Index i = j + 1; i < A.rows(); ++i) {
        Scalar s = A(i, j);
        for (Eigen::Index k = 0; k < j; ++k) s -= L_(i, k) * L_(j, k);
        L_(i, j) = s / L_(j, j);
      }
    }
  }
  /// X = A⁻¹ B, by L Y = B, then Lᵀ X = Y.
  template <class D> Eigen::Matrix<Scalar, Eigen::Dynamic, D::ColsAtCompileTime> solve(const Eigen::MatrixBase<D>& B) const {
    Eigen::Matrix<Scalar, Eigen::Dynamic, D::ColsAtCompileTime> X = B;
    const Eigen::Index n = L_.rows();
    for (Eigen::Index c = 0; c < X.cols(); ++c) {
      for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index k = 0; k < i; ++k) X(i, c) -= L_(i, k) * X(k, c);
        X(i, c) /= L_(i, i);
      }
      for (Eigen::Index i = n - 1; i >= 0; --i) {
        for (Eigen::Index k = i + 1; k < n; ++k) X(i, c) -= L_(k, i) * X(k, c);
        X(i, c) /= L_(i, i);
      }
    }
    return X;
  }

 private:
  MatX<Scalar> L_;
};

/// The factorization that solves with a symmetric positive definite matrix of type M: LDLT, whose
/// diagonal pivoting helps in floating point; in interval arithmetic PlainCholesky.
template <class M>
using SpdFactorization = std::conditional_t<is_interval_v<typename M::Scalar>, PlainCholesky<typename M::PlainObject>,
                                            Eigen::LDLT<typename M::PlainObject>>;

/// A⁻¹ for a symmetric positive definite A: Eigen's inverse (LU with partial pivoting), or in
/// interval arithmetic PlainCholesky's.
template <class Derived> typename Derived::PlainObject inverse_spd(const Eigen::MatrixBase<Derived>& A) {
  using Plain = typename Derived::PlainObject;
  if constexpr (is_interval_v<typename Derived::Scalar>)
    return Plain(PlainCholesky<Plain>(A).solve(Plain::Identity(A.rows(), A.cols())));
  else return A.inverse();
}

/// argmin_x ‖A x − B‖ for A of full column rank: Householder QR; in interval arithmetic the normal
/// equations AᵀA x = AᵀB by PlainCholesky (QR's sign choice of each reflection is, like a pivot, a
/// choice the enclosures may not decide and the exact minimizer does not depend on).
template <class DA, class DB>
auto least_squares_solve(const Eigen::MatrixBase<DA>& A, const Eigen::MatrixBase<DB>& B) {
  using Scalar = typename DA::Scalar;
  using Result = Eigen::Matrix<Scalar, Eigen::Dynamic, DB::ColsAtCompileTime>;
  if constexpr (is_interval_v<Scalar>) {
    const MatX<Scalar> AtA = A.transpose() * A;
    return Result(PlainCholesky<MatX<Scalar>>(AtA).solve(MatX<Scalar>(A.transpose() * B)));
  } else {
    return Result(Eigen::HouseholderQR<typename DA::PlainObject>(A).solve(B));
  }
}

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
