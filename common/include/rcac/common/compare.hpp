// The comparison behind `rcac compare REFERENCE.csv CANDIDATE.csv` (docs/TRACE_FORMAT.md,
// "Comparison"), built on exact decimal differences (decimal.hpp) and the accuracy module.
#pragma once

#include "rcac/common/csv.hpp"

#include <nlohmann/json.hpp>

#include <limits>
#include <string>
#include <vector>

namespace rcac {

struct ChannelDiff {
  std::string column;
  double max_abs = 0;                ///< max |c − r|
  double max_rel = 0;                ///< max |c − r| / max(|r|, floor), floor = 1e-30 · max|r| of the channel
  double digits_of_agreement = 40;   ///< −log10(max_rel), clamped to [0, 40]
  long first_row_beyond_tol = -1;    ///< first row with |c − r| > atol + rtol |r|; −1 none
  double t_first_beyond = std::numeric_limits<double>::quiet_NaN();  ///< t_s (reference) of that row; NaN if none
  long worst_row = -1;               ///< first row attaining max_rel; −1 if no value differs
  std::vector<long double> abs_by_row;  ///< |c − r| of every compared row (only when asked: keep_rows)
};

struct CompareResult {
  std::vector<ChannelDiff> channels;
  bool within_tolerance = true;  ///< no value beyond tolerance, no missing column, equal row counts
  std::vector<std::string> missing_in_candidate;
  long rows_compared = 0;  ///< the common prefix
  long reference_rows = 0;
  long candidate_rows = 0;
  double rtol = 0, atol = 0;
};

/// Compares cand against ref. Columns are matched by name (order free; extra candidate columns are
/// ignored); columns empty = every column of ref except "k". Rows are matched by index over the
/// common prefix. A value is beyond tolerance if |c − r| > atol + rtol |r|; "nan" equals "nan" and
/// nothing else. |c − r| is computed exactly from the decimal strings, so agreement beyond long
/// double's 19 digits is resolved. A value that is not a number is InputError("trace", ...).
/// keep_rows: also keep every row's |c − r| (ChannelDiff::abs_by_row), for digits against time.
CompareResult compare_tables(const Table& ref, const Table& cand, const std::vector<std::string>& columns,
                             double rtol, double atol, bool keep_rows = false);

/// Digits of agreement of each channel family against time (`rcac compare --plot`): at row k, the
/// fewest digits of the family's channels, each |c − r| measured against the family's scale
/// (family_scales of the reference, as golden certification measures families). Needs r from
/// compare_tables(…, keep_rows = true).
struct DigitsAgainstTime {
  std::string x_label;              ///< "t_s", or "row" when the reference has no t_s column
  std::vector<double> x;
  std::vector<std::string> families;
  std::vector<std::vector<double>> digits;  ///< [family][row], in [0, cap]; cap = identical
  double cap = 0;
};
DigitsAgainstTime family_digits_against_time(const Table& ref, const CompareResult& r, double cap);

/// One line per channel and a verdict.
std::string compare_report_text(const CompareResult& r);
/// The same as JSON; non-finite numbers as json_number writes them ("inf", "-inf", "nan"), an
/// absent t_first_beyond as null.
nlohmann::json compare_report_json(const CompareResult& r);

}  // namespace rcac
