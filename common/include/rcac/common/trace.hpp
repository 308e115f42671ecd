// Trace tables (docs/TRACE_FORMAT.md): CSV with a header of column names and rows of decimal
// strings, kept as strings so multiprecision values keep every digit; atomic file output; SHA-256
// for golden-file checksums; and the comparison behind `rcac compare REFERENCE.csv CANDIDATE.csv`.
#pragma once

#include "rcac/common/errors.hpp"

#include <nlohmann/json.hpp>

#include <limits>
#include <string>
#include <vector>

namespace rcac {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  ///< each as many fields as columns
};

/// The whole file as bytes; InputError(field, "cannot read <path>: <reason>").
std::string read_text_file(const std::string& path, const std::string& field);

/// Writes a temporary file in the same directory, then renames it over path, so that readers see
/// the old file or the whole new one. On failure the temporary is removed and
/// InputError("out", "cannot write <path>: <reason>") is thrown.
void write_file_atomically(const std::string& path, const std::string& content);

/// Header line and rows, ',' separated, each line ended by '\n'. Throws InputError("trace", ...) if a
/// name or value could not be read back (empty or duplicate column name, a ',', '"', '#' at the
/// start of a line, a line break, or a row of the wrong length).
std::string table_to_csv(const Table& t);

/// Parses CSV text; source names it in errors ("<source> line N: expected K fields, found M").
/// Blank lines and lines starting with '#' are skipped; fields are trimmed of spaces, tabs and a
/// trailing '\r'; text not ending in '\n' is a truncated last line and an error.
Table parse_csv(const std::string& text, const std::string& source);
/// read_text_file + parse_csv; every error is InputError("trace", ...).
Table read_csv(const std::string& path);

/// SHA-256 (FIPS 180-4) of bytes, as 64 lowercase hex digits.
std::string sha256_hex(const std::string& bytes);

/// The family of a trace channel: its name without the index (R_B_12 → R_B, omega_3_rad_s →
/// omega_rad_s, theta_17 → theta). Digits of channels that are zero in exact arithmetic by symmetry
/// are measured against their family's scale, not against their own rounding noise.
std::string channel_family(const std::string& column);

/// Smallest scale a family is measured against, in the channel's unit (1e-3 rad/s, rad, …).
constexpr double kFamilyScaleFloor = 1e-3;

struct ChannelDiff {
  std::string column;
  double max_abs = 0;                ///< max |c − r|
  double max_rel = 0;                ///< max |c − r| / max(|r|, floor), floor = 1e-30 · max|r| of the channel
  double digits_of_agreement = 40;   ///< −log10(max_rel), clamped to [0, 40]
  long first_row_beyond_tol = -1;    ///< first row with |c − r| > atol + rtol |r|; −1 none
  double t_first_beyond = std::numeric_limits<double>::quiet_NaN();  ///< t_s (reference) of that row; NaN if none
  long worst_row = -1;               ///< first row attaining max_rel; −1 if no value differs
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
CompareResult compare_tables(const Table& ref, const Table& cand, const std::vector<std::string>& columns,
                             double rtol, double atol);

/// One line per channel and a verdict.
std::string compare_report_text(const CompareResult& r);
/// The same as JSON; non-finite numbers are written as the strings "inf", "-inf", "nan".
nlohmann::json compare_report_json(const CompareResult& r);

}  // namespace rcac
