#include "rcac/common/compare.hpp"

#include "rcac/common/accuracy.hpp"
#include "rcac/common/decimal.hpp"
#include "rcac/common/json.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <map>
#include <set>
#include <stdexcept>
#include <sstream>

namespace rcac {
namespace {

struct Value {
  long double v = 0;
  std::optional<ExactDecimal> decimal;
};

Value parse_value(const std::string& s, const std::string& column, long row, const char* table) {
  Value out;
  errno = 0;
  char* end = nullptr;
  out.v = std::strtold(s.c_str(), &end);
  // strtold also accepts leading white space, which the CSV reader has trimmed already.
  if (s.empty() || end != s.c_str() + s.size() || std::isspace(static_cast<unsigned char>(s[0])))
    throw InputError("trace", std::string(table) + " column " + column + " row " + std::to_string(row) +
                                  ": not a number: \"" + s + "\"");
  out.decimal = parse_exact_decimal(s);
  return out;
}

struct Difference {
  long double abs = 0;
  bool beyond = false;
};

Difference difference(const Value& r, const Value& c, double rtol, double atol) {
  if (!std::isfinite(r.v) || !std::isfinite(c.v)) {
    const bool equal = (std::isnan(r.v) && std::isnan(c.v)) || (std::isinf(r.v) && r.v == c.v);
    if (equal) return {0, false};
    return {INFINITY, true};
  }
  long double d;
  std::optional<long double> exact;
  if (r.decimal && c.decimal) exact = exact_abs_difference(*r.decimal, *c.decimal);
  d = exact ? *exact : std::fabs(c.v - r.v);
  return {d, d > static_cast<long double>(atol) + static_cast<long double>(rtol) * std::fabs(r.v)};
}

std::string format_number(double x, const char* fmt = "%.3e") {
  if (!std::isfinite(x)) return non_finite_text(std::isnan(x), x < 0);
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

/// The index of column `name` in t, or −1; a name that t has twice is InputError("trace").
long column_index(const Table& t, const std::string& name) {
  long found = -1;
  for (size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) {
      if (found >= 0) throw InputError("trace", "duplicate column name \"" + name + "\"");
      found = static_cast<long>(i);
    }
  return found;
}

/// Every row of t has one field per column.
void check_row_lengths(const Table& t, const char* which) {
  for (size_t r = 0; r < t.rows.size(); ++r)
    if (t.rows[r].size() != t.columns.size())
      throw InputError("trace", std::string(which) + " row " + std::to_string(r) + ": expected " +
                                    std::to_string(t.columns.size()) + " fields, found " +
                                    std::to_string(t.rows[r].size()));
}

/// The columns asked for (each once, each a column of the reference), or, if none is, every column
/// of the reference but k.
std::vector<std::string> columns_to_compare(const Table& ref, const std::vector<std::string>& columns) {
  std::vector<std::string> wanted = columns;
  if (wanted.empty()) {
    for (const auto& c : ref.columns)
      if (c != "k") wanted.push_back(c);
  } else {
    std::set<std::string> seen;
    for (const auto& c : wanted) {
      if (!seen.insert(c).second) throw InputError("columns", "\"" + c + "\" is listed twice");
      if (column_index(ref, c) < 0) throw InputError("columns", "\"" + c + "\" is not a column of the reference");
    }
  }
  return wanted;
}

/// One channel's values in both tables over the rows compared, and its scale (the largest finite
/// |reference value|).
struct ChannelValues {
  std::vector<Value> r, c;
  long double scale = 0;
};

ChannelValues parse_channel(const Table& ref, const Table& cand, const std::string& name, long ri, long ci,
                            long rows) {
  ChannelValues v;
  v.r.resize(rows);
  v.c.resize(rows);
  for (long k = 0; k < rows; ++k) {
    v.r[k] = parse_value(ref.rows[k][ri], name, k, "reference");
    v.c[k] = parse_value(cand.rows[k][ci], name, k, "candidate");
    if (std::isfinite(v.r[k].v)) v.scale = std::max(v.scale, std::fabs(v.r[k].v));
  }
  return v;
}

/// The differences of one channel: the largest, the first row beyond tolerance (and its t_s, the
/// reference's column t_col if >= 0), the digits of agreement.
ChannelDiff diff_channel(const std::string& name, const ChannelValues& v, const Table& ref, long t_col, double rtol,
                         double atol, bool keep_rows) {
  const long rows = static_cast<long>(v.r.size());
  // Relative differences are taken against max(|r|, floor); the floor only keeps exact zeros of
  // the reference from dividing by zero, so it is tiny against the channel's own scale.
  const long double floor = 1e-30L * v.scale;
  ChannelDiff ch;
  ch.column = name;
  long double max_abs = 0;
  WorstRow worst;  // of the relative difference
  if (keep_rows) ch.abs_by_row.resize(static_cast<size_t>(rows));
  for (long k = 0; k < rows; ++k) {
    const Difference d = difference(v.r[k], v.c[k], rtol, atol);
    if (keep_rows) ch.abs_by_row[static_cast<size_t>(k)] = d.abs;
    const long double denom = std::max(std::fabs(v.r[k].v), floor);
    const long double rel = d.abs == 0 ? 0.0L : (denom > 0 && std::isfinite(denom) ? d.abs / denom : INFINITY);
    max_abs = std::max(max_abs, d.abs);
    worst.add(rel, k);
    if (d.beyond && ch.first_row_beyond_tol < 0) {
      ch.first_row_beyond_tol = k;
      if (t_col >= 0) ch.t_first_beyond = static_cast<double>(std::strtold(ref.rows[k][t_col].c_str(), nullptr));
    }
  }
  ch.max_abs = static_cast<double>(max_abs);
  ch.max_rel = static_cast<double>(worst.error);
  ch.worst_row = worst.row;
  ch.digits_of_agreement = digits_of_agreement(worst.error, 1.0L, 40.0);
  return ch;
}

}  // namespace

CompareResult compare_tables(const Table& ref, const Table& cand, const std::vector<std::string>& columns,
                             double rtol, double atol, bool keep_rows) {
  if (!(rtol >= 0) || !(atol >= 0) || !std::isfinite(rtol) || !std::isfinite(atol))
    throw InputError("tolerance", "rtol and atol must be finite and >= 0");
  check_row_lengths(ref, "reference");
  check_row_lengths(cand, "candidate");
  const std::vector<std::string> wanted = columns_to_compare(ref, columns);

  CompareResult result;
  result.rtol = rtol;
  result.atol = atol;
  result.reference_rows = static_cast<long>(ref.rows.size());
  result.candidate_rows = static_cast<long>(cand.rows.size());
  result.rows_compared = std::min(result.reference_rows, result.candidate_rows);
  const long t_col = column_index(ref, "t_s");

  for (const auto& name : wanted) {
    const long ri = column_index(ref, name);
    const long ci = column_index(cand, name);
    if (ci < 0) {
      result.missing_in_candidate.push_back(name);
      continue;
    }
    const ChannelValues v = parse_channel(ref, cand, name, ri, ci, result.rows_compared);
    ChannelDiff ch = diff_channel(name, v, ref, t_col, rtol, atol, keep_rows);
    if (ch.first_row_beyond_tol >= 0) result.within_tolerance = false;
    result.channels.push_back(ch);
  }
  if (!result.missing_in_candidate.empty() || result.reference_rows != result.candidate_rows)
    result.within_tolerance = false;
  return result;
}

std::string compare_report_text(const CompareResult& r) {
  std::ostringstream o;
  o << "rows compared: " << r.rows_compared << " (reference " << r.reference_rows << ", candidate "
    << r.candidate_rows << ")\n";
  o << "tolerance: |c - r| <= atol + rtol |r|, rtol = " << format_number(r.rtol, "%.1e")
    << ", atol = " << format_number(r.atol, "%.1e") << "\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-20s %11s %11s %7s %12s %12s %10s\n", "column", "max_abs", "max_rel", "digits",
                "first_beyond", "t_s", "worst_row");
  o << buf;
  for (const auto& c : r.channels) {
    const std::string first = c.first_row_beyond_tol < 0 ? "-" : std::to_string(c.first_row_beyond_tol);
    const std::string t = c.first_row_beyond_tol < 0 ? "-" : format_number(c.t_first_beyond, "%.6g");
    const std::string worst = c.worst_row < 0 ? "-" : std::to_string(c.worst_row);
    std::snprintf(buf, sizeof buf, "%-20s %11s %11s %7.2f %12s %12s %10s\n", c.column.c_str(),
                  format_number(c.max_abs).c_str(), format_number(c.max_rel).c_str(), c.digits_of_agreement,
                  first.c_str(), t.c_str(), worst.c_str());
    o << buf;
  }
  if (!r.missing_in_candidate.empty()) {
    o << "missing in candidate:";
    for (const auto& m : r.missing_in_candidate) o << ' ' << m;
    o << "\n";
  }
  if (r.reference_rows != r.candidate_rows) o << "row counts differ: only the common prefix was compared\n";
  o << "result: " << (r.within_tolerance ? "within tolerance" : "NOT within tolerance") << "\n";
  return o.str();
}

nlohmann::json compare_report_json(const CompareResult& r) {
  nlohmann::json j = nlohmann::json::object();
  j["within_tolerance"] = r.within_tolerance;
  j["rows_compared"] = r.rows_compared;
  j["reference_rows"] = r.reference_rows;
  j["candidate_rows"] = r.candidate_rows;
  j["rtol"] = json_number(r.rtol);
  j["atol"] = json_number(r.atol);
  j["missing_in_candidate"] = r.missing_in_candidate;
  nlohmann::json channels = nlohmann::json::array();
  for (const auto& c : r.channels) {
    nlohmann::json o = nlohmann::json::object();
    o["column"] = c.column;
    o["max_abs"] = json_number(c.max_abs);
    o["max_rel"] = json_number(c.max_rel);
    o["digits_of_agreement"] = c.digits_of_agreement;
    o["first_row_beyond_tol"] = c.first_row_beyond_tol;
    o["t_first_beyond"] = c.first_row_beyond_tol < 0 ? nlohmann::json(nullptr) : json_number(c.t_first_beyond);
    o["worst_row"] = c.worst_row;
    channels.push_back(std::move(o));
  }
  j["channels"] = std::move(channels);
  return j;
}

DigitsAgainstTime family_digits_against_time(const Table& ref, const CompareResult& r, double cap) {
  DigitsAgainstTime out;
  out.cap = cap;
  const auto t = std::find(ref.columns.begin(), ref.columns.end(), "t_s");
  out.x_label = t == ref.columns.end() ? "row" : "t_s";
  for (long k = 0; k < r.rows_compared; ++k)
    out.x.push_back(t == ref.columns.end() ? static_cast<double>(k)
                                           : std::strtod(ref.rows[static_cast<size_t>(k)][static_cast<size_t>(t - ref.columns.begin())].c_str(), nullptr));
  const std::map<std::string, long double> scale = family_scales<long double>(ref);
  std::map<std::string, size_t> index;
  for (const ChannelDiff& ch : r.channels) {
    if (ch.column == "t_s") continue;  // the abscissa
    if (ch.abs_by_row.size() != static_cast<size_t>(r.rows_compared))
      throw std::logic_error("family_digits_against_time needs compare_tables(..., keep_rows = true)");
    const std::string f = channel_family(ch.column);
    if (index.emplace(f, out.families.size()).second) {
      out.families.push_back(f);
      out.digits.emplace_back(out.x.size(), cap);
    }
    std::vector<double>& d = out.digits[index[f]];
    for (size_t k = 0; k < d.size(); ++k) d[k] = std::min(d[k], digits_of_agreement(ch.abs_by_row[k], scale.at(f), cap));
  }
  return out;
}

}  // namespace rcac
