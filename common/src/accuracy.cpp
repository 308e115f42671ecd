#include "rcac/common/accuracy.hpp"

#include <cctype>
#include <cstdlib>
#include <type_traits>

namespace rcac {

std::string channel_family(const std::string& name) {
  std::string f;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '_' && i + 1 < name.size() && std::isdigit(static_cast<unsigned char>(name[i + 1]))) {
      while (i + 1 < name.size() && std::isdigit(static_cast<unsigned char>(name[i + 1]))) ++i;
      continue;
    }
    f += name[i];
  }
  return f;
}

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

double family_scale_floor(const std::string& family) {
  if (ends_with(family, "_Nm")) return 1e-12;
  if (ends_with(family, "_Am2")) return 1e-8;
  return kFamilyScaleFloor;
}

template <class R> R column_max_abs(const Table& t, size_t column) {
  R m = 0;
  for (const auto& row : t.rows) {
    // Read directly in R: a double scale from strtod, not a long double rounded again.
    R v;
    if constexpr (std::is_same_v<R, double>) v = std::fabs(std::strtod(row[column].c_str(), nullptr));
    else v = std::fabs(std::strtold(row[column].c_str(), nullptr));
    if (std::isfinite(v)) m = std::max(m, v);
  }
  return m;
}

template <class R> std::map<std::string, R> family_scales(const Table& t) {
  std::map<std::string, R> scale;
  for (size_t c = 0; c < t.columns.size(); ++c) {
    const std::string family = channel_family(t.columns[c]);
    R& s = scale[family];
    s = std::max({s, column_max_abs<R>(t, c), static_cast<R>(family_scale_floor(family))});
  }
  return scale;
}

template double column_max_abs<double>(const Table&, size_t);
template long double column_max_abs<long double>(const Table&, size_t);
template std::map<std::string, double> family_scales<double>(const Table&);
template std::map<std::string, long double> family_scales<long double>(const Table&);

bool counts_toward_min_digits(const std::string& column) { return column.find("_meas_") == std::string::npos; }

}  // namespace rcac
