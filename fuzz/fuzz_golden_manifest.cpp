// Golden manifests, read and checked as `rcac golden verify` does before it re-simulates
// (engine/src/golden.cpp golden_case_from_texts, check_golden_case).
// Input: the manifest's JSON text, then optionally the listed files, each after a line
// "=== NAME" (a file the input does not give reads as empty):
//   {"format": "rcac-manifest/2", ...}
//   === trace.csv
//   k,t_s,...
// If the input starts with '#', that first line is dropped and the manifest's files.NAME.sha256 and
// .bytes are set to those of the given files, so that the fuzzer reaches the checks behind the
// checksums (the seed corpus is made that way from the golden cases, fuzz/make_corpus.sh).
// Findings: a crash, a sanitizer report, an exception other than the input errors.
#include "fuzz_common.hpp"

#include "rcac/engine/commands.hpp"
#include "rcac/common/sha256.hpp"

#include <map>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string input(reinterpret_cast<const char*>(data), size);
  bool fix_checksums = false;
  if (!input.empty() && input[0] == '#') {
    fix_checksums = true;
    const size_t nl = input.find('\n');
    input = nl == std::string::npos ? std::string() : input.substr(nl + 1);
  }
  const std::vector<std::string> parts = rcac_fuzz::split(input, "\n=== ");
  std::string manifest = parts[0];
  std::map<std::string, std::string> files;
  for (size_t i = 1; i < parts.size(); ++i) {
    const size_t nl = parts[i].find('\n');
    if (nl == std::string::npos) files[parts[i]] = "";
    else files[parts[i].substr(0, nl)] = parts[i].substr(nl + 1);
  }
  if (fix_checksums) {
    nlohmann::json m = nlohmann::json::parse(manifest, nullptr, false);
    if (m.is_object() && m.contains("files") && m["files"].is_object()) {
      for (auto& [name, text] : files) {
        nlohmann::json& entry = m["files"][name];
        if (!entry.is_object()) entry = nlohmann::json::object();
        entry["sha256"] = rcac::sha256_hex(text);
        entry["bytes"] = text.size();
      }
      manifest = m.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
  }
  rcac_fuzz::expect_input_errors([&] {
    const rcac::engine::GoldenCase g = rcac::engine::golden_case_from_texts("fuzz", manifest, [&](const std::string& name) {
      const auto it = files.find(name);
      return it == files.end() ? std::string() : it->second;
    });
    (void)rcac::engine::check_golden_case(g);
  });
  return 0;
}
