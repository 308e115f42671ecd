// The registry of precisions: the one list of (path, precision, digits, how to run, how to evaluate).
#include "precisions/precision_units.hpp"
#include "rcac/reference/scalar.hpp"
#if RCAC_HAVE_INTERVAL
#include "rcac/reference/interval.hpp"
#endif

#include <limits>

namespace rcac::engine {

const std::vector<Precision>& precisions() {
  namespace u = precision_units;
  static const std::vector<Precision> list = {
      {"reference", "long-double", std::numeric_limits<long double>::digits10, u::run_reference_long_double,
       u::eval_reference_long_double, true},
      {"reference", "double", std::numeric_limits<double>::digits10, u::run_reference_double, u::eval_reference_double,
       false},
#if RCAC_HAVE_MULTIPRECISION
      {"reference", "mp50", std::numeric_limits<mp50>::digits10, u::run_reference_mp50, u::eval_reference_mp50, false},
      {"reference", "mp100", std::numeric_limits<mp100>::digits10, u::run_reference_mp100, u::eval_reference_mp100,
       false},
#endif
#if RCAC_HAVE_INTERVAL  // eval only (reference_interval.cpp)
      {"reference", "interval", static_cast<int>(kIntervalDigits10), {}, u::eval_reference_interval, false},
#endif
      {"fast", "double", std::numeric_limits<double>::digits10, u::run_fast_double, u::eval_fast_double, true},
  };
  return list;
}

const Precision& resolve_path_precision(std::string& path, std::string& precision, bool eval) {
  bool path_known = false;
  for (const Precision& p : precisions()) path_known |= p.path == path;
  if (!path_known) throw InputError("path", "must be \"reference\" or \"fast\", got \"" + path + "\"");
  std::vector<std::string> known;
  for (const Precision& p : precisions()) {
    if (p.path != path || (eval ? !p.eval : !p.run)) continue;
    if (precision.empty() && p.is_default) precision = p.name;
    if (p.name == precision) return p;
    known.push_back(p.name);
  }
  if (!eval && precision == "interval")
    throw InputError("precision", "\"interval\" is for rcac eval only (a closed loop in interval arithmetic widens "
                                  "step by step and certifies nothing); use mp50 or mp100 for runs");
#if !RCAC_HAVE_INTERVAL
  if (eval && path == "reference" && precision == "interval")
    throw InputError("precision", "\"interval\" is not built into this rcac: MPFI was not found when it was configured "
                                  "(install libmpfi-dev, then reconfigure)");
#endif
#if !RCAC_HAVE_MULTIPRECISION
  if (path == "reference" && (precision == "mp50" || precision == "mp100"))
    throw InputError("precision", "\"" + precision +
                                      "\" is not built into this rcac: it was configured with -DRCAC_MULTIPRECISION=OFF "
                                      "(reconfigure with -DRCAC_MULTIPRECISION=ON, the default)");
#endif
  if (path == "fast")
    throw InputError("precision", "the fast path computes in double only, got \"" + precision +
                                      "\" (use --path reference for long-double or mp50)");
  throw InputError("precision", "unknown precision \"" + precision + "\" for the reference path (known: " + comma_list(known) + ")");
}

RunOutcome run_engine(const std::string& path, const std::string& precision, const Scenario& s, const RunRequest& r) {
  std::string p = path, q = precision;
  return resolve_path_precision(p, q, false).run(s, r);
}

std::string precisions_built() {
  std::vector<std::string> built;
  for (const Precision& p : precisions()) built.push_back(p.path + " " + p.name);
  return comma_list(built);
}

}  // namespace rcac::engine
