// The summary of a run (docs/MODEL.md §6 metrics, provenance) as JSON and as text; trace.csv's text.
#include "rcac/engine/output.hpp"
#include "../numeric_io.hpp"
#include "system_units.hpp"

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

std::string format_g(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

nlohmann::json run_summary(const Scenario& s, const RunOutcome& o, double wall_time_s) {
  // A diverged run never settles, whatever its last samples were.
  const std::optional<double> settling = o.diverged ? std::nullopt : settling_time_s(o.t_s, o.phi_eig_deg);
  // null = absent (docs/CLI.md, "JSON output"): no settling, no sample. A value that exists is
  // json_number, "nan" if it is one.
  const nlohmann::json absent = nullptr;
  nlohmann::json j;
  j["scenario"] = s.name;
  j["settling_time_s"] = settling ? json_number(*settling) : absent;
  j["final_error_deg"] = o.t_s.empty() ? absent : json_number(final_error_deg(o.t_s, o.phi_eig_deg));
  j["steps"] = o.t_s.size();  // one per sample, whether or not the trace rows were built
  j["t_end_s"] = o.t_s.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.t_s.back());
  j["duration_s"] = s.duration_s;
  j["sample_time_s"] = s.sample_time_s;
  j["diverged"] = o.diverged;
  j["divergence_reason"] = o.diverged ? nlohmann::json(o.divergence_reason) : nlohmann::json(nullptr);
  j["path"] = o.path;
  j["precision"] = o.precision;
  j["integrator"] = o.integrator.value("method", "");
  j["tolerance"] = o.tolerance;
  j["rcac_update"] = o.rcac_update;
  j["wall_time_s"] = wall_time_s;
  j["version"] = RCAC_VERSION;
  if (o.system_report.is_object()) j.update(o.system_report);
  return j;
}

std::string summary_line(const std::string& label, const std::string& text) {
  return "  " + label + std::string(label.size() < 20 ? 20 - label.size() : 1, ' ') + text + "\n";
}

std::string summary_text(const Scenario& s, const RunOutcome& o, const nlohmann::json& j, const std::string& command) {
  std::string t;
  auto line = [&](const std::string& k, const std::string& v) { t += summary_line(k, v); };
  // The scenario's system's unit (engine/src/systems/<system>/unit.cpp) adds its own lines.
  auto unit = [&](auto&& f) { return std::visit([&](const auto& part) { return f(Unit<std::decay_t<decltype(part)>>{}); }, s.system); };
  t += command + ": scenario " + s.name + ", " + o.path + " path, " + o.precision + "\n";
  if (!j["settling_time_s"].is_null())
    line("settling time", format_g(j["settling_time_s"].get<double>(), 10) + " s (phi_eig <= 3 deg at every sample from then on)");
  else
    line("settling time", o.diverged ? "never (the run diverged)" : "never (phi_eig > 3 deg at the last sample)");
  // A number, or the "nan" / "inf" of a value that is not finite.
  auto value = [](const nlohmann::json& v, int digits) {
    return v.is_number() ? format_g(v.get<double>(), digits) : v.get<std::string>();
  };
  line("final error", j["final_error_deg"].is_null() ? "n/a"
                                                      : value(j["final_error_deg"], 6) +
                                                            " deg (mean phi_eig over the last 1 s)");
  t += unit([&](auto u) { return u.summary_lines(s, j); });
  const size_t rows = o.t_s.size();
  line("steps", std::to_string(rows) + " samples (k = 0.." + std::to_string(rows ? rows - 1 : 0) +
                    ", T_s = " + format_g(s.sample_time_s, 10) + " s, t_end = " +
                    (o.t_s.empty() ? std::string("n/a") : format_g(o.t_s.back(), 10) + " s") + ")");
  line("integrator", o.integrator.value("method", "") + ", tolerance " + format_g(o.tolerance, 3));
  line("rcac update", o.rcac_update);
  line("wall time", format_g(j["wall_time_s"].get<double>(), 4) + " s");
  line("diverged", o.diverged ? "yes: " + o.divergence_reason : "no");
  t += unit([&](auto u) { return u.summary_report(j); });
  return t;
}

std::string trace_csv_text(const Scenario& s, const RunOutcome& o) {
  return "# rcac " + std::string(RCAC_VERSION) + " trace, scenario " + s.name + ", " + o.path + " path, " +
         o.precision + ", integrator tolerance " + o.tolerance_text + " (columns: docs/TRACE_FORMAT.md)\n" +
         table_to_csv(o.trace);
}

}  // namespace rcac::engine
