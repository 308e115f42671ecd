// The entry points of the one translation unit per precision; listed in engine/src/precisions.cpp.
#pragma once

#include "rcac/engine/engine.hpp"

namespace rcac::engine::precision_units {
RunOutcome run_reference_double(const Scenario&, const RunRequest&);
RunOutcome run_reference_long_double(const Scenario&, const RunRequest&);
RunOutcome run_reference_mp50(const Scenario&, const RunRequest&);
RunOutcome run_reference_mp100(const Scenario&, const RunRequest&);
RunOutcome run_fast_double(const Scenario&, const RunRequest&);
nlohmann::json eval_reference_double(const nlohmann::json&, const Scenario&);
nlohmann::json eval_reference_long_double(const nlohmann::json&, const Scenario&);
nlohmann::json eval_reference_mp50(const nlohmann::json&, const Scenario&);
nlohmann::json eval_reference_mp100(const nlohmann::json&, const Scenario&);
nlohmann::json eval_reference_interval(const nlohmann::json&, const Scenario&);
nlohmann::json eval_fast_double(const nlohmann::json&, const Scenario&);
}  // namespace rcac::engine::precision_units
