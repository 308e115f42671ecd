// The entry points of the one translation unit per precision; listed in cli/src/precisions.cpp.
#pragma once

#include "rcac/cli/engine.hpp"

namespace rcac::cli::precision_units {
RunOutcome run_reference_double(const Scenario&, const RunRequest&);
RunOutcome run_reference_long_double(const Scenario&, const RunRequest&);
RunOutcome run_reference_mp50(const Scenario&, const RunRequest&);
RunOutcome run_reference_mp100(const Scenario&, const RunRequest&);
RunOutcome run_fast_double(const Scenario&, const RunRequest&);
nlohmann::json eval_reference_double(const nlohmann::json&, const Scenario&);
nlohmann::json eval_reference_long_double(const nlohmann::json&, const Scenario&);
nlohmann::json eval_reference_mp50(const nlohmann::json&, const Scenario&);
nlohmann::json eval_fast_double(const nlohmann::json&, const Scenario&);
}  // namespace rcac::cli::precision_units
