// A scenario as the commands take it: a name or file, then --set overrides, then --orbits.
#include "rcac/engine/commands.hpp"

#include "rcac/scenario/scenario_json.hpp"

#include <cmath>
#include <cstdlib>
#include <optional>


namespace rcac::engine {

Scenario load_scenario_with_overrides(const std::string& name_or_path, const std::vector<std::string>& sets,
                                      const std::string& orbits) {
  Scenario s = load_scenario(name_or_path);
  if (!sets.empty()) apply_overrides(s, sets);
  if (orbits.empty()) return s;
  const std::optional<double> period_s = orbit_period_s(s.system);
  if (!period_s)
    throw InputError("orbits", "scenario \"" + s.name + "\" is of system \"" + system_name(s.system) +
                                   "\", which has no orbit; give duration_s instead");
  char* end = nullptr;
  const double n = std::strtod(orbits.c_str(), &end);
  if (end == orbits.c_str() || *end != '\0' || !std::isfinite(n) || n <= 0 || n > 1000)
    throw InputError("orbits", "expected a number of orbits in (0, 1000], got \"" + orbits + "\"");
  // N orbits rounded up to whole samples (1 orbit of 5615 s at 10 s: 562 samples, 5620 s).
  const double h = s.sample_time_s, samples = std::ceil(n * *period_s / h * (1 - 1e-12));
  s.duration_s = samples * h;
  return s;
}

}  // namespace rcac::engine
