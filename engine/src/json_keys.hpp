// The scan behind the "unknown key" checks of `rcac eval` requests; each check keeps its own message.
#pragma once

#include "rcac/common/errors.hpp"  // comma_list, for the messages

#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace rcac::engine {

/// The first key of the object j, in j's order, that is in neither allowed nor also_allowed.
inline std::optional<std::string> first_unknown_key(const nlohmann::json& j, const std::vector<std::string>& allowed,
                                                    const std::vector<std::string>& also_allowed = {}) {
  auto in = [](const std::vector<std::string>& keys, const std::string& key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
  };
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!in(also_allowed, it.key()) && !in(allowed, it.key())) return it.key();
  return std::nullopt;
}

}  // namespace rcac::engine
