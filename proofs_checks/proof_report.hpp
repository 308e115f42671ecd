// A small harness for proof checks: each check reports its residual, the scale it is measured
// against, the digits it certifies (−log10(residual / scale)), and whether it met its bound.
#pragma once

#include "rcac/common/accuracy.hpp"

#include <Eigen/Dense>
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <cstdio>
#include <string>

namespace rcac::proofs {

/// Deterministic inputs for proof checks: integers from a fixed-seed engine mapped exactly into T
/// (k / 2^30 on [lo, hi]), so a check reads the same numbers whatever the precision.
template <class T> class ExactUniform {
 public:
  explicit ExactUniform(std::uint64_t seed) : engine_(seed) {}
  T operator()(double lo, double hi) {
    const long n = 1L << 30;
    return T(lo) + (T(hi) - T(lo)) * T(static_cast<long>(engine_() % n)) / T(n);
  }
  /// m entries on [−scale, scale], drawn in order.
  Eigen::Matrix<T, Eigen::Dynamic, 1> vector(int m, double scale) {
    Eigen::Matrix<T, Eigen::Dynamic, 1> v(m);
    for (int i = 0; i < m; ++i) v(i) = (*this)(-scale, scale);
    return v;
  }

 private:
  std::mt19937_64 engine_;
};

class Report {
 public:
  /// residual and scale in any real type; passes when residual ≤ bound.
  template <class T> void check(const std::string& name, const T& residual, const T& scale, const T& bound) {
    const long double r = static_cast<long double>(residual), s = static_cast<long double>(scale);
    const bool ok = residual <= bound;  // NaN fails
    // rcac::digits_of_agreement in long double (T may be multiprecision), not capped above: a check
    // may certify a few digits more than T's digits10; an exact zero certifies digits10.
    const double digits = r > 0 ? rcac::digits_of_agreement(r, s, std::numeric_limits<double>::infinity())
                                : std::numeric_limits<T>::digits10;
    std::printf("%-4s %-72s residual %.3Le  (scale %.2Le)  certifies %5.1f digits\n", ok ? "PASS" : "FAIL",
                name.c_str(), r, s, digits);
    failures_ += ok ? 0 : 1;
  }
  void note(const std::string& text) { std::printf("     %s\n", text.c_str()); }
  /// A check that reports itself (interval_report.hpp).
  void count(bool passed) { failures_ += passed ? 0 : 1; }
  int exit_code() const {
    std::printf("%s: %d check(s) failed\n", failures_ ? "FAILED" : "ALL PASSED", failures_);
    return failures_ ? 1 : 0;
  }

 private:
  int failures_ = 0;
};

}  // namespace rcac::proofs
