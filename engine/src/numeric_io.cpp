// The checks of `rcac eval` request keys shared by every component.
#include "numeric_io.hpp"

#include "rcac/common/bytes_text.hpp"
#include "rcac/common/metrics.hpp"
#include "rcac/common/noise.hpp"
#include "rcac/scenario/scenario_json.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <optional>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>


namespace rcac::engine {

void check_request_keys(const nlohmann::json& request, const std::vector<std::string>& allowed,
                        const std::string& component) {
  if (const auto key = first_unknown_key(request, allowed, {"component", "scenario", "id"}))
    throw InputError(*key, "unknown key for component \"" + component + "\" (expected " + comma_list(allowed) +
                               "; optional: scenario, id)");
}

const nlohmann::json& require_key(const nlohmann::json& request, const std::string& key, const std::string& component,
                                  const std::string& prefix) {
  const auto it = request.find(key);
  if (it == request.end()) throw InputError(prefix + key, "missing (required by " + component + ")");
  return *it;
}

int parse_step_index(const nlohmann::json& j, const std::string& field) {
  if (!j.is_number()) throw InputError(field, "expected a non-negative integer, got " + std::string(j.type_name()));
  const double d = j.get<double>();
  if (!std::isfinite(d) || d != std::floor(d) || d < 0 || d > 2147483647.0)
    throw InputError(field, "expected a non-negative integer, got " + j.dump());
  return static_cast<int>(d);
}

}  // namespace rcac::engine
