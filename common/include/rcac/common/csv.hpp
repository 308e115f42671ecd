// The CSV codec of trace tables (docs/TRACE_FORMAT.md): a header of column names and rows of
// decimal strings, kept as strings so that multiprecision values keep every digit.
#pragma once

#include "rcac/common/errors.hpp"

#include <string>
#include <vector>

namespace rcac {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  ///< each as many fields as columns
};

/// s without leading and trailing ' ', '\t' and '\r'. The '\r' is what a CRLF line end leaves
/// behind (CSV from Windows tools, arguments from CRLF scripts); none of the three can belong to a
/// column name, a scenario key or a number, so the one set serves CSV fields and command-line lists.
std::string trim(const std::string& s);

/// The items of a comma-separated list as given (not trimmed); none for the empty text. The lists of
/// the command line (--columns, --Theta-steps).
std::vector<std::string> split_list(const std::string& text);

/// Header line and rows, ',' separated, each line ended by '\n'. Throws InputError("trace", ...) if a
/// name or value could not be read back (empty or duplicate column name, a ',', '"', '#' at the
/// start of a line, a line break, or a row of the wrong length).
std::string table_to_csv(const Table& t);

/// Parses CSV text; source names it in errors ("<source> line N: expected K fields, found M").
/// Blank lines and lines starting with '#' are skipped; fields are trimmed (trim); text not ending
/// in '\n' is a truncated last line and an error.
Table parse_csv(const std::string& text, const std::string& source);
/// read_text_file + parse_csv; every error is InputError("trace", ...).
Table read_csv(const std::string& path);

}  // namespace rcac
