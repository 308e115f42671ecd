#include "rcac/reference/systems/magnetic/igrf_table.hpp"

#include <cstdlib>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace rcac::magnetic {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

[[noreturn]] void fail(int line_no, const std::string& why) {
  throw std::runtime_error("IGRF table, line " + std::to_string(line_no) + ": " + why);
}

// The whole field must be a decimal number; the value itself is converted later, per scalar type.
bool is_decimal(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  (void)std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

int to_int(const std::string& s, int line_no) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size()) fail(line_no, "'" + s + "' is not an integer");
  return static_cast<int>(v);
}

}  // namespace

IgrfTable parse_igrf_table(std::string_view text) {
  IgrfTable t;
  std::istringstream in{std::string(text)};
  std::set<std::tuple<char, int, int>> seen;
  bool have_header = false;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const std::vector<std::string> f = split_fields(line);
    if (f.empty() || f[0][0] == '#') continue;
    if (f[0] == "c/s") continue;  // IGRF/DGRF/SV labels of the columns
    if (f[0] == "g/h") {
      // "g/h n m 1900.0 ... 2025.0 2025-30": the epochs, then the SV column label.
      if (f.size() < 6 || f[1] != "n" || f[2] != "m") fail(line_no, "malformed g/h header");
      for (std::size_t i = 3; i + 1 < f.size(); ++i) {
        if (!is_decimal(f[i])) fail(line_no, "epoch '" + f[i] + "' is not a decimal year");
        if (!t.epochs.empty() && !(std::strtod(f[i].c_str(), nullptr) > std::strtod(t.epochs.back().c_str(), nullptr)))
          fail(line_no, "epochs are not ascending");
        t.epochs.push_back(f[i]);
      }
      have_header = true;
      continue;
    }
    if (!have_header) fail(line_no, "coefficient row before the g/h header");
    if (f[0] != "g" && f[0] != "h") fail(line_no, "row kind '" + f[0] + "' is neither g nor h");
    if (f.size() != t.epochs.size() + 4) fail(line_no, "expected " + std::to_string(t.epochs.size() + 4) + " fields");
    IgrfRow r;
    r.kind = f[0][0];
    r.n = to_int(f[1], line_no);
    r.m = to_int(f[2], line_no);
    if (r.n < 1 || r.m < 0 || r.m > r.n) fail(line_no, "degree/order out of range");
    if (r.kind == 'h' && r.m == 0) fail(line_no, "h with m = 0");
    if (!seen.insert({r.kind, r.n, r.m}).second) fail(line_no, "duplicate coefficient");
    for (std::size_t i = 3; i < f.size(); ++i)
      if (!is_decimal(f[i])) fail(line_no, "'" + f[i] + "' is not a number");
    r.epoch_values_nT.assign(f.begin() + 3, f.end() - 1);
    r.secular_variation_nT_per_yr = f.back();
    if (r.n > t.max_degree) t.max_degree = r.n;
    t.rows.push_back(std::move(r));
  }
  if (!have_header) fail(line_no, "no g/h header");
  // Complete to max_degree: (N+1)(N+2)/2 − 1 g rows (no n = 0) and N(N+1)/2 h rows, N(N+2) in all.
  const int N = t.max_degree;
  if (static_cast<int>(t.rows.size()) != N * (N + 2))
    fail(line_no, "expected " + std::to_string(N * (N + 2)) + " coefficient rows, found " + std::to_string(t.rows.size()));
  return t;
}

const IgrfTable& igrf14_table() {
  static const IgrfTable table = parse_igrf_table(igrf14_text());
  return table;
}

}  // namespace rcac::magnetic
