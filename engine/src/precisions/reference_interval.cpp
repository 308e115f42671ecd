// `rcac eval --precision interval`: every component's reference template on MPFI intervals
// (rcac/reference/interval.hpp), in one translation unit. Eval only: a closed loop in interval
// arithmetic widens step by step (the wrapping effect) and certifies nothing useful.
#include "rcac/reference/interval.hpp"
#include "../systems/dispatch.hpp"
#include "precision_units.hpp"

#include <stdexcept>

namespace rcac::engine::precision_units {
nlohmann::json eval_reference_interval(const nlohmann::json& rq, const Scenario& s) {
  // What the enclosures do not decide (UndecidedComparison, Boost's interval_error) or decide
  // against the formula (PlainCholesky's domain_error) is bad input for this request: exit status 2.
  const auto not_certified = [&](const std::exception& e) {
    return InputError(component_name_of(rq),
                      std::string("not certified: ") + e.what() + "; docs/CLI.md, \"Certified enclosures\"");
  };
  try {
    return eval_reference<interval>(rq, s);
  } catch (const UndecidedComparison& e) {
    throw not_certified(e);
  } catch (const boost::multiprecision::interval_error& e) {
    throw not_certified(e);
  } catch (const std::domain_error& e) {
    throw not_certified(e);
  }
}
}  // namespace rcac::engine::precision_units
