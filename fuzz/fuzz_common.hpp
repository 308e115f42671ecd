// Helpers shared by the fuzz targets (fuzz/README.md).
#pragma once

#include "rcac/common/errors.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcac_fuzz {

/// text cut at every occurrence of sep (the pieces, sep removed; one piece if sep is absent).
inline std::vector<std::string> split(const std::string& text, const std::string& sep) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t at = text.find(sep, start);
    if (at == std::string::npos) break;
    out.push_back(text.substr(start, at - start));
    start = at + sep.size();
  }
  out.push_back(text.substr(start));
  return out;
}

/// RCAC_FUZZ_STRICT=1: a nlohmann::json or std::invalid_argument exception is a finding too (the
/// readers promise an InputError naming the key; the CLI still maps those two to exit 2).
inline bool strict() {
  static const bool s = [] {
    const char* v = std::getenv("RCAC_FUZZ_STRICT");
    return v != nullptr && std::string(v) == "1";
  }();
  return s;
}

/// Runs f; the exceptions `rcac` reports as bad input (rcac/engine/status.hpp current_failure: InputError, and the
/// nlohmann::json and std::invalid_argument exceptions it maps to exit 2) are expected, anything
/// else escapes to libFuzzer (an uncaught exception is a crash, hence a finding).
template <class F>
void expect_input_errors(F&& f) {
  try {
    f();
  } catch (const rcac::InputError&) {
  } catch (const nlohmann::json::exception& e) {
    if (strict()) {
      std::fprintf(stderr, "rcac_fuzz: nlohmann::json exception past the checks: %s\n", e.what());
      std::abort();
    }
  } catch (const std::invalid_argument& e) {
    if (strict()) {
      std::fprintf(stderr, "rcac_fuzz: std::invalid_argument past the checks: %s\n", e.what());
      std::abort();
    }
  }
}

/// A property of the project that fails: a finding.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "rcac_fuzz: %s\n", what.c_str());
  std::abort();
}

}  // namespace rcac_fuzz
