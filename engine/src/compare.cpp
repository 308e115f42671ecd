// `rcac compare`: a trace against a reference trace, channel by channel, optionally drawn.
#include "rcac/engine/commands.hpp"
#include "plot.hpp"

#include <algorithm>
#include <cmath>

namespace rcac::engine {

namespace {
// Digits drawn on --plot; identical values are drawn at the cap. 20 is beyond long double's 19.3
// digits, so every difference a long double trace can have is drawn where it is.
constexpr double kPlotDigitsCap = 20;
}  // namespace

CompareResult compare_command(const CompareArgs& a) {
  if (!std::isfinite(a.rtol) || a.rtol < 0) throw InputError("rtol", "must be a finite number >= 0");
  if (!std::isfinite(a.atol) || a.atol < 0) throw InputError("atol", "must be a finite number >= 0");
  std::vector<std::string> columns;
  for (const std::string& item : split_list(a.columns)) {
    columns.push_back(trim(item));
    if (columns.back().empty()) throw InputError("columns", "empty column name in \"" + a.columns + "\"");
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

}  // namespace rcac::engine
