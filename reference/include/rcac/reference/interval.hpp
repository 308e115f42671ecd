// The certified precision of the reference path: interval arithmetic (MPFI over MPFR), so that each
// result is an enclosure [lo, hi] that provably contains the exact real value of the documented
// formula at the exact inputs (docs/CLI.md, "Certified enclosures").
//
// The same reference templates as every other precision run on this type; only two things are its
// own, both here:
// - Comparisons. An interval comparison is decided only when every pair of points in the two
//   enclosures gives the same answer. Boost 1.74's own operators throw from a noexcept function
//   when they cannot decide, which ends the process (docs/ERRATA.md, E-26); the overloads below
//   are found first (non-template, exact match) and throw UndecidedComparison instead, which the
//   engine turns into an error naming the component (exit status 2), never a guess.
// - Output. Each endpoint is printed rounded outward (lo down, hi up), so the printed interval
//   still contains the exact value.
#pragma once

#include "rcac/reference/scalar.hpp"

#include <boost/multiprecision/mpfi.hpp>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace rcac {

/// Endpoints of 60 decimal digits (200-bit significands): results of the well-conditioned
/// components are some 1e-55 wide relative, far inside the 1e-30 the enclosure tests require.
inline constexpr unsigned kIntervalDigits10 = 60;
using interval = boost::multiprecision::number<boost::multiprecision::mpfi_float_backend<kIntervalDigits10>,
                                               boost::multiprecision::et_off>;

template <> inline std::string precision_name<interval>() { return "interval"; }

/// A comparison that the enclosures do not decide: some points of them give true, others false.
class UndecidedComparison : public std::runtime_error {
 public:
  /// `what`: the decision, e.g. "the sign of φᵀPφ (B.32)"; `comparison`: the enclosures compared.
  UndecidedComparison(const std::string& what, const std::string& comparison)
      : std::runtime_error(what + " is not decided by the enclosures (" + comparison + ")"), comparison_(comparison) {}
  const std::string& comparison() const { return comparison_; }

 private:
  std::string comparison_;
};

namespace interval_detail {

inline mpfr_srcptr lo(const interval& x) { return &x.backend().data()->left; }
inline mpfr_srcptr hi(const interval& x) { return &x.backend().data()->right; }
inline bool has_nan(const interval& x) { return mpfr_nan_p(lo(x)) || mpfr_nan_p(hi(x)); }

/// One endpoint as decimal text with `digits` significant digits, rounded toward `rnd`.
inline std::string endpoint_text(mpfr_srcptr x, mpfr_rnd_t rnd, int digits) {
  if (mpfr_nan_p(x)) return "nan";
  if (mpfr_inf_p(x)) return mpfr_sgn(x) < 0 ? "-inf" : "inf";
  if (mpfr_zero_p(x)) return "0";  // MPFI writes [0, 0] as [+0, -0]; the sign of zero says nothing here
  char* text = nullptr;
  const char* format = rnd == MPFR_RNDD ? "%.*RDe" : "%.*RUe";
  if (mpfr_asprintf(&text, format, digits - 1, x) < 0 || text == nullptr) throw std::bad_alloc();
  std::string out(text);
  mpfr_free_str(text);
  return out;
}

[[noreturn]] inline void undecided(const interval& a, const char* op, const interval& b) {
  const int d = 8;  // enough to show why the enclosures overlap
  const auto text = [&](const interval& x) {
    return "[" + endpoint_text(lo(x), MPFR_RNDD, d) + ", " + endpoint_text(hi(x), MPFR_RNDU, d) + "]";
  };
  throw UndecidedComparison("a comparison", text(a) + " " + op + " " + text(b));
}

/// a < b for every point pair (true), for none (false), or undecided.
inline bool less(const interval& a, const interval& b, const char* op, const interval& left, const interval& right) {
  if (has_nan(a) || has_nan(b)) return false;
  if (mpfr_cmp(hi(a), lo(b)) < 0) return true;
  if (mpfr_cmp(lo(a), hi(b)) >= 0) return false;
  undecided(left, op, right);
}
inline bool less_equal(const interval& a, const interval& b, const char* op, const interval& left,
                       const interval& right) {
  if (has_nan(a) || has_nan(b)) return false;
  if (mpfr_cmp(hi(a), lo(b)) <= 0) return true;
  if (mpfr_cmp(lo(a), hi(b)) > 0) return false;
  undecided(left, op, right);
}
/// a == b is decided true only for two equal points, false for disjoint enclosures.
inline bool equal(const interval& a, const interval& b) {
  if (has_nan(a) || has_nan(b)) return false;
  if (mpfr_cmp(hi(a), lo(b)) < 0 || mpfr_cmp(hi(b), lo(a)) < 0) return false;
  if (mpfr_equal_p(lo(a), hi(a)) && mpfr_equal_p(lo(b), hi(b)) && mpfr_equal_p(lo(a), lo(b))) return true;
  undecided(a, "==", b);
}

}  // namespace interval_detail

template <> struct IntervalTraits<interval> {
  static constexpr bool is_interval = true;
  /// The endpoints of x as decimal text rounded outward, with enough digits to keep the
  /// enclosure's width: ["lo", "hi"].
  static std::pair<std::string, std::string> endpoints_text(const interval& x) {
    const int digits = static_cast<int>(kIntervalDigits10) + 2;
    return {interval_detail::endpoint_text(interval_detail::lo(x), MPFR_RNDD, digits),
            interval_detail::endpoint_text(interval_detail::hi(x), MPFR_RNDU, digits)};
  }
  template <class Compare> static bool decide(const char* what, Compare&& compare) {
    try {
      return compare();
    } catch (const UndecidedComparison& e) {
      throw UndecidedComparison(what, e.comparison());
    }
  }
};

}  // namespace rcac

// The decided comparisons, in the namespace where argument-dependent lookup finds them beside
// Boost's own (which they outrank: non-templates, or templates more specialized in the interval).
namespace boost::multiprecision {

#define RCAC_INTERVAL_COMPARISONS(A, B, TO_A, TO_B)                                                               \
  inline bool operator<(const A& a, const B& b) { return rcac::interval_detail::less(TO_A, TO_B, "<", TO_A, TO_B); } \
  inline bool operator>(const A& a, const B& b) { return rcac::interval_detail::less(TO_B, TO_A, ">", TO_A, TO_B); } \
  inline bool operator<=(const A& a, const B& b) {                                                                  \
    return rcac::interval_detail::less_equal(TO_A, TO_B, "<=", TO_A, TO_B);                                         \
  }                                                                                                                 \
  inline bool operator>=(const A& a, const B& b) {                                                                  \
    return rcac::interval_detail::less_equal(TO_B, TO_A, ">=", TO_A, TO_B);                                         \
  }                                                                                                                 \
  inline bool operator==(const A& a, const B& b) { return rcac::interval_detail::equal(TO_A, TO_B); }               \
  inline bool operator!=(const A& a, const B& b) { return !rcac::interval_detail::equal(TO_A, TO_B); }

RCAC_INTERVAL_COMPARISONS(rcac::interval, rcac::interval, a, b)
RCAC_INTERVAL_COMPARISONS(rcac::interval, int, a, rcac::interval(b))
RCAC_INTERVAL_COMPARISONS(int, rcac::interval, rcac::interval(a), b)
RCAC_INTERVAL_COMPARISONS(rcac::interval, long, a, rcac::interval(b))
RCAC_INTERVAL_COMPARISONS(long, rcac::interval, rcac::interval(a), b)
RCAC_INTERVAL_COMPARISONS(rcac::interval, long long, a, rcac::interval(b))
RCAC_INTERVAL_COMPARISONS(long long, rcac::interval, rcac::interval(a), b)
RCAC_INTERVAL_COMPARISONS(rcac::interval, unsigned, a, rcac::interval(b))
RCAC_INTERVAL_COMPARISONS(unsigned, rcac::interval, rcac::interval(a), b)
RCAC_INTERVAL_COMPARISONS(rcac::interval, unsigned long, a, rcac::interval(b))
RCAC_INTERVAL_COMPARISONS(unsigned long, rcac::interval, rcac::interval(a), b)
RCAC_INTERVAL_COMPARISONS(rcac::interval, double, a, rcac::interval(b))
RCAC_INTERVAL_COMPARISONS(double, rcac::interval, rcac::interval(a), b)
#undef RCAC_INTERVAL_COMPARISONS

}  // namespace boost::multiprecision
