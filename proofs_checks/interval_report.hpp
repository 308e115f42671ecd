// Certified identities: a proof check's claim "x = 0 at this point", stated as an enclosure of x in
// interval arithmetic (rcac/reference/interval.hpp) that contains 0 and is narrower than a bound.
// Unlike a residual in floating point, a pass is a proof that |x| ≤ the enclosure's width.
#pragma once

#include "proof_report.hpp"
#include "rcac/reference/interval.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace rcac::proofs {

/// How narrow a certified zero must be: the identity holds to 45 digits at the least (the papers'
/// claims checked in 50-digit arithmetic elsewhere; the enclosures here are some 1e-59 wide).
inline const interval kCertifiedZeroWidth("1e-45");

/// Passes when every entry's enclosure contains 0 and is at most `bound` wide.
template <class Derived>
void certify_zero(Report& rep, const std::string& name, const Eigen::MatrixBase<Derived>& x,
                  const interval& bound = kCertifiedZeroWidth) {
  bool contains_zero = true;
  double widest = 0;  // rounded up: the printed width is not smaller than the true one
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      contains_zero = contains_zero && zero_in(x(i, j));
      const interval w(boost::multiprecision::width(x(i, j)));
      widest = std::max(widest, mpfr_get_d(interval_detail::hi(w), MPFR_RNDU));
    }
  const double bound_d = mpfr_get_d(interval_detail::lo(bound), MPFR_RNDD);
  const bool ok = contains_zero && widest <= bound_d;
  std::printf("%-4s %-72s contains 0: %s, widest enclosure %.2e (bound %.0e)\n", ok ? "PASS" : "FAIL", name.c_str(),
              contains_zero ? "yes" : "NO", widest, bound_d);
  rep.count(ok);
}

}  // namespace rcac::proofs
