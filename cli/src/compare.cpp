// `rcac compare` and `rcac scenario show|list`.
#include "cli_internal.hpp"
#include "plot.hpp"

#include "rcac/scenario/scenario_json.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace rcac::cli {

namespace {
// Digits drawn on --plot; identical values are drawn at the cap. 20 is beyond long double's 19.3
// digits, so every difference a long double trace can have is drawn where it is.
constexpr double kPlotDigitsCap = 20;
}  // namespace

CompareResult compare_command(const CompareArgs& a) {
  if (!std::isfinite(a.rtol) || a.rtol < 0) throw InputError("rtol", "must be a finite number >= 0");
  if (!std::isfinite(a.atol) || a.atol < 0) throw InputError("atol", "must be a finite number >= 0");
  std::vector<std::string> columns;
  size_t start = 0;
  while (!a.columns.empty()) {
    const size_t comma = a.columns.find(',', start);
    const std::string c = trim(a.columns.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (c.empty()) throw InputError("columns", "empty column name in \"" + a.columns + "\"");
    columns.push_back(c);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (!a.plot.empty()) check_plot_path(a.plot);
  const Table ref = read_csv(a.reference);
  const Table cand = read_csv(a.candidate);
  CompareResult r = compare_tables(ref, cand, columns, a.rtol, a.atol, !a.plot.empty());
  if (!a.plot.empty())
    plot_digits_against_time(family_digits_against_time(ref, r, kPlotDigitsCap), a.plot,
                             "rcac compare: " + a.candidate + " against " + a.reference, a.rtol);
  return r;
}

int cmd_compare(const CompareArgs& a) {
  const CompareResult r = compare_command(a);
  if (a.json) std::cout << compare_report_json(r).dump(2) << "\n";
  else std::cout << compare_report_text(r);
  std::cout.flush();
  return r.within_tolerance ? 0 : 1;
}

int cmd_scenario_show(const std::string& name, const std::vector<std::string>& sets) {
  const Scenario s = load_scenario_with_overrides(name, sets);
  std::cout << scenario_to_json(s).dump(2) << "\n";
  return 0;
}

int cmd_scenario_list() {
  const std::vector<std::string> names = builtin_scenario_names();
  size_t width = 0;
  for (const std::string& n : names) width = std::max(width, n.size());
  for (const std::string& n : names) {
    const Scenario s = builtin_scenario(n);
    const std::string system = system_name(s.system);
    std::cout << n << std::string(width + 2 - n.size(), ' ') << system << std::string(system.size() < 10 ? 10 - system.size() : 1, ' ')
              << s.description << "\n";
  }
  return 0;
}

}  // namespace rcac::cli
