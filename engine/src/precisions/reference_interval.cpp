// `rcac eval --precision interval`: every component's reference template on MPFI intervals
// (rcac/reference/interval.hpp), in one translation unit. Eval only: a closed loop in interval
// arithmetic widens step by step (the wrapping effect) and certifies nothing useful.
#include "rcac/reference/interval.hpp"
#include "../systems/dispatch.hpp"
#include "precision_units.hpp"

#include <stdexcept>

namespace rcac::engine::precision_units {
nlohmann::json eval_reference_interval(const nlohmann::json& rq, const Scenario& s) {
  try {
    return eval_reference<interval>(rq, s);
  } catch (const UndecidedComparison& e) {
    throw InputError(component_name_of(rq), std::string("not certified: ") + e.what() +
                                                "; docs/CLI.md, \"Certified enclosures\"");
  } catch (const InputError&) {
    throw;
  } catch (const std::domain_error& e) {  // a decided "no" where the formula needs "yes" (PlainCholesky)
    throw InputError(component_name_of(rq), std::string("not certified: ") + e.what());
  } catch (const boost::multiprecision::interval_error& e) {
    throw InputError(component_name_of(rq), std::string("not certified: ") + e.what() +
                                                "; docs/CLI.md, \"Certified enclosures\"");
  }
}
}  // namespace rcac::engine::precision_units
