// eps_five_sixths<T>() (reference/include/rcac/reference/scalar.hpp), the reference integrator's
// default tolerance ε^(5/6), against its exact value: within an ulp in every working precision.
// (Not std::pow: it is ~10 ulps off in long double and differs between g++ and clang++,
// docs/TOOLCHAINS.md.) The exact value is ε^(5/6) = 2^(−5b/6) with b = digits − 1, computed as the
// real sixth root of 2^(−5b) by Newton's iteration in a type of 300 decimal digits, where its
// rounding error is far below any ulp checked here.
#include <gtest/gtest.h>

#include "rcac/reference/scalar.hpp"

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

namespace {

using Exact = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<300>, boost::multiprecision::et_off>;

/// 2^(−5b/6) in Exact: the positive root of c⁶ = 2^(−5b), by Newton from above.
Exact exact_eps_five_sixths(int b) {
  const Exact target = boost::multiprecision::ldexp(Exact(1), -5 * b);
  Exact c = boost::multiprecision::ldexp(Exact(1), -(5 * b) / 6);  // ≥ the root (2^(−⌊5b/6⌋))
  for (int it = 0; it < 500; ++it) {
    const Exact c5 = c * c * c * c * c;
    const Exact next = (5 * c + target / c5) / 6;
    if (!(next < c)) break;
    c = next;
  }
  return c;
}

/// |got − exact| in units of T's last place at exact ε^(5/6).
template <class T> double ulps_from_exact(const T& value) {
  const int b = std::numeric_limits<T>::digits - 1;
  const Exact exact = exact_eps_five_sixths(b);
  const Exact got(value);
  int e = 0;
  boost::multiprecision::frexp(exact, &e);  // exact = m 2^e, m in [0.5, 1)
  const Exact ulp = boost::multiprecision::ldexp(Exact(1), e - std::numeric_limits<T>::digits);
  return static_cast<double>(boost::multiprecision::abs(got - exact) / ulp);
}

TEST(ReferenceScalar, EpsFiveSixthsIsWithinAnUlpOfTheExactValue) {
  const double d = ulps_from_exact(rcac::eps_five_sixths<double>());
  const double ld = ulps_from_exact(rcac::eps_five_sixths<long double>());
  const double m50 = ulps_from_exact(rcac::eps_five_sixths<rcac::mp50>());
  const double m100 = ulps_from_exact(rcac::eps_five_sixths<rcac::mp100>());
  std::printf("eps_five_sixths: %.3f ulp (double), %.3f (long double), %.3f (mp50), %.3f (mp100)\n", d, ld, m50, m100);
  // std::pow's value, as this compiler evaluates it (printed, not checked: it depends on the
  // compiler and the C library; the exponent 5/6 itself is rounded).
  const volatile long double eps_ld = std::numeric_limits<long double>::epsilon();  // volatile: not folded
  std::printf("std::pow(eps, 5/6L) in long double: %.3f ulp\n", ulps_from_exact(std::pow(eps_ld, 5.0L / 6.0L)));
  EXPECT_LE(d, 1.0);
  EXPECT_LE(ld, 1.0);
  EXPECT_LE(m50, 1.0);
  EXPECT_LE(m100, 1.0);
}

// The exact value itself: its sixth power is ε⁵ (a check of the check, and of b).
TEST(ReferenceScalar, TheExactValueIsTheSixthRootOfEpsToTheFifth) {
  for (int b : {52, 63, std::numeric_limits<rcac::mp50>::digits - 1}) {
    const Exact c = exact_eps_five_sixths(b);
    const Exact eps5 = boost::multiprecision::ldexp(Exact(1), -5 * b);
    EXPECT_LT(static_cast<double>(boost::multiprecision::abs(c * c * c * c * c * c / eps5 - 1)), 1e-280) << b;
  }
}

}  // namespace
