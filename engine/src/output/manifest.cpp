// The provenance of every result file: the command line as given, and the manifest of `rcac run --out`,
// `rcac golden generate` and `rcac sweep` (docs/CLI.md, "Manifest").
#include "rcac/engine/output.hpp"
#include "../numeric_io.hpp"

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

namespace {
std::vector<std::string>& argv_storage() {
  static std::vector<std::string> v;
  return v;
}
}  // namespace

const std::vector<std::string>& command_line() { return argv_storage(); }
void set_command_line(std::vector<std::string> argv) { argv_storage() = std::move(argv); }

std::string command_line_text() {
  // POSIX shell quoting, so the recorded line can be pasted back.
  std::string out;
  for (const std::string& a : command_line()) {
    if (!out.empty()) out += ' ';
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                          "0123456789_-+=.,/:@%") == std::string::npos;
    if (plain) {
      out += a;
    } else {
      out += '\'';
      for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
      out += '\'';
    }
  }
  return out;
}

const std::vector<std::string>& manifest_required_keys() {
  static const std::vector<std::string> keys = {"format",    "kind",      "version", "command_line", "scenario",
                                                "errata",    "path",      "precision", "integrator", "noise",
                                                "seed",      "results",   "files",   "trace_columns", "system"};
  return keys;
}

nlohmann::json make_manifest(const std::string& kind, const Scenario& s, const RunOutcome& o,
                             const nlohmann::json& summary,
                             const std::vector<std::pair<std::string, std::string>>& files) {
  nlohmann::json m;
  m["format"] = "rcac-manifest/2";  // 2: Theta / gimbal_angle names (tools/migrate_golden_format2.py)
  m["kind"] = kind;
  m["version"] = RCAC_VERSION;
  m["command_line"] = command_line_text();
  m["argv"] = command_line();
  m["scenario"] = scenario_to_json(s);  // every parameter and option: reads back to the same scenario
  m["system"] = system_name(s.system);
  m["errata"] = std::visit([&](const auto& part) { return errata_json(s, part, o.tolerance_text); }, s.system);
  m["path"] = o.path;
  m["precision"] = o.precision;
  m["digits"] = o.digits;
  m["integrator"] = o.integrator;
  m["rcac_update"] = o.rcac_update;
  m["noise"] = {{"algorithm", NoiseStream::algorithm()}, {"seed", s.noise_seed}};
  std::visit([&](const auto& part) { m["noise"].update(noise_json(part)); }, s.system);
  m["seed"] = s.noise_seed;
  m["results"] = summary;
  m["trace_columns"] = o.trace.columns;
  m["rows"] = o.trace.rows.size();
  nlohmann::json f = nlohmann::json::object();
  for (const auto& [name, content] : files) f[name] = {{"sha256", sha256_hex(content)}, {"bytes", content.size()}};
  m["files"] = f;
  return m;
}

}  // namespace rcac::engine
