// Shared pieces of the rcac commands: output directories, manifests, summaries, dispatch.
#include "cli_internal.hpp"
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

namespace rcac::cli {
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

// ------------------------------------------------------------------ output directories

OutDir prepare_out_dir(const std::string& dir, double needed_bytes) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw InputError("out", "the output directory name is empty");
  OutDir od;
  od.path = dir;
  auto cleanup = [&] {
    for (auto it = od.created.rbegin(); it != od.created.rend(); ++it) ::rmdir(it->c_str());
  };
  // Create missing components one by one, remembering which, so a failure can undo them.
  fs::path acc;
  for (const fs::path& part : fs::path(dir)) {
    acc /= part;
    if (part.empty() || part == "/") continue;
    const std::string p = acc.string();
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) {
        cleanup();
        throw InputError("out", "cannot create directory " + dir + ": " + p + " exists and is not a directory");
      }
      continue;
    }
    if (::mkdir(p.c_str(), 0777) != 0) {
      const int err = errno;
      cleanup();
      throw InputError("out", "cannot create directory " + dir + ": " + p + ": " + std::strerror(err));
    }
    od.created.push_back(p);
  }
  // Probe: a file that can be created can be written (root ignores permission bits, access() lies).
  const std::string probe = dir + "/.rcac-probe." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    const int err = errno;
    cleanup();
    throw InputError("out", "cannot write in directory " + dir + ": " + std::strerror(err));
  }
  ::close(fd);
  ::unlink(probe.c_str());
  struct statvfs fs_info {};
  if (needed_bytes > 0 && ::statvfs(dir.c_str(), &fs_info) == 0) {
    const double available = static_cast<double>(fs_info.f_bavail) * static_cast<double>(fs_info.f_frsize);
    if (available < needed_bytes) {
      cleanup();
      throw InputError("out", dir + " has " + bytes_text(available) + " free on its file system; the output needs about " +
                                  bytes_text(needed_bytes));
    }
  }
  return od;
}

double estimated_trace_bytes(const Scenario& s, const std::string& path, const std::string& precision) {
  std::string p = path, q = precision;
  const int digits = resolve_path_precision(p, q, false).digits10 + 3;  // max_digits10
  const double rows = static_cast<double>(sample_intervals(s)) + 1;
  // Each value: its digits, sign, point, exponent and separator.
  return rows * static_cast<double>(trace_columns(s).size()) * (digits + 8);
}

void write_outputs(const OutDir& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  // One writer at a time replaces the set in dir: an exclusive flock on the directory itself, held to the
  // end of this call (a second rcac writing the same directory waits, then replaces the whole set, so the
  // directory ends with one complete set, the last writer's). Best effort: where directories cannot be
  // locked (some network file systems) the files are written unlocked, as before.
  const int dir_fd = ::open(dir.path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0)
    while (::flock(dir_fd, LOCK_EX) != 0 && errno == EINTR) {
    }
  struct CloseOnExit {
    int fd;
    ~CloseOnExit() {
      if (fd >= 0) ::close(fd);  // releases the lock
    }
  } close_on_exit{dir_fd};
  // Temporaries of these names (write_file_atomically's NAME.tmp.PID.N) are only created under the lock,
  // so any found now were left by a writer killed mid-write: never read, removed.
  if (DIR* d = ::opendir(dir.path.c_str())) {
    std::vector<std::string> stale;
    while (const struct dirent* e = ::readdir(d)) {
      const std::string entry = e->d_name;
      for (const auto& file : files) {
        const std::string prefix = file.first + ".tmp.";
        if (entry.size() > prefix.size() && entry.compare(0, prefix.size(), prefix) == 0) stale.push_back(entry);
      }
      if (entry.rfind(".rcac-probe.", 0) == 0 && entry != ".rcac-probe." + std::to_string(::getpid()))
        stale.push_back(entry);  // a probe of prepare_out_dir whose process was killed in that microsecond
    }
    ::closedir(d);
    for (const std::string& entry : stale) ::unlink((dir.path + "/" + entry).c_str());
  }
  // The last file is the manifest, which holds the others' checksums: the previous one is removed before any
  // file of the set is replaced, and the new one is renamed into place last. Killed at any moment, the
  // directory holds the previous complete set, data files without a manifest (no result: golden verify
  // refuses it), or the new complete set; never a manifest beside another run's data files.
  if (!files.empty()) ::unlink((dir.path + "/" + files.back().first).c_str());
  std::vector<std::string> written;
  try {
    for (const auto& [name, content] : files) {
      const std::string path = dir.path + "/" + name;
      write_file_atomically(path, content);
      written.push_back(path);
    }
  } catch (...) {
    for (const std::string& p : written) ::unlink(p.c_str());
    for (auto it = dir.created.rbegin(); it != dir.created.rend(); ++it) ::rmdir(it->c_str());
    throw;
  }
}

void abandon_out_dir(const OutDir& dir) {
  for (auto it = dir.created.rbegin(); it != dir.created.rend(); ++it) ::rmdir(it->c_str());
}

// ------------------------------------------------------------------ progress

namespace {
bool progress_line_open = false;  // a progress line without its newline is on the terminal
}  // namespace

std::function<void(int, int)> progress_printer(const std::string& label) {
  if (!::isatty(STDERR_FILENO)) return {};
  using clock = std::chrono::steady_clock;
  auto last = std::make_shared<clock::time_point>(clock::now());
  return [label, last](int k, int N) {
    const auto now = clock::now();
    // Quiet for short runs: the first line after 200 ms, the final one only if a line is open.
    if (k != N ? now - *last < std::chrono::milliseconds(200) : !progress_line_open) return;
    *last = now;
    std::fprintf(stderr, "\r%s: sample %d/%d (%3.0f%%)%s", label.c_str(), k, N, N > 0 ? 100.0 * k / N : 100.0,
                 k == N ? "\n" : "");
    std::fflush(stderr);
    progress_line_open = k != N;
  };
}

void progress_finish() {
  if (progress_line_open) std::fputc('\n', stderr);
  progress_line_open = false;
}

// ------------------------------------------------------------------ summaries

std::string format_g(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

nlohmann::json run_summary(const Scenario& s, const RunOutcome& o, double wall_time_s) {
  // A diverged run never settles, whatever its last samples were.
  const std::optional<double> settling = o.diverged ? std::nullopt : settling_time_s(o.t_s, o.phi_eig_deg);
  double min_sv = std::numeric_limits<double>::quiet_NaN(), min_sv_t = min_sv;
  for (size_t i = 0; i < o.min_sv.size(); ++i)
    if (std::isfinite(o.min_sv[i]) && !(o.min_sv[i] >= min_sv)) {
      min_sv = o.min_sv[i];
      min_sv_t = o.t_s[i];
    }
  // null = absent (docs/CLI.md, "JSON output"): no settling, no sample, no B_CMG (thruster plant:
  // min_sv_B_cmg is nan at every sample). A value that exists is json_number, "nan" if it is one.
  const nlohmann::json absent = nullptr;
  nlohmann::json j;
  j["scenario"] = s.name;
  j["settling_time_s"] = settling ? json_number(*settling) : absent;
  j["final_error_deg"] = o.t_s.empty() ? absent : json_number(final_error_deg(o.t_s, o.phi_eig_deg));
  j["min_singular_value"] = std::isnan(min_sv) ? absent : json_number(min_sv);
  j["min_singular_value_time_s"] = std::isnan(min_sv) ? absent : json_number(min_sv_t);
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

std::string summary_text(const Scenario& s, const RunOutcome& o, const nlohmann::json& j, const std::string& command) {
  std::string t;
  auto line = [&](const std::string& k, const std::string& v) {
    t += "  " + k + std::string(k.size() < 20 ? 20 - k.size() : 1, ' ') + v + "\n";
  };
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
  if (std::holds_alternative<sgcmg::Parameters>(s.system)) {  // System B has no CMGs: no line
    if (j["min_singular_value"].is_null())
      line("min sv of B_CMG", std::string("n/a (") +
                                  (s.sgcmg().variant == sgcmg::Variant::Thrusters ? "thruster plant" : "no sample") + ")");
    else
      line("min sv of B_CMG", format_g(j["min_singular_value"].get<double>(), 6) + " N m s/rad at t = " +
                                  format_g(j["min_singular_value_time_s"].get<double>(), 10) + " s");
  }
  const size_t rows = o.t_s.size();
  line("steps", std::to_string(rows) + " samples (k = 0.." + std::to_string(rows ? rows - 1 : 0) +
                    ", T_s = " + format_g(s.sample_time_s, 10) + " s, t_end = " +
                    (o.t_s.empty() ? std::string("n/a") : format_g(o.t_s.back(), 10) + " s") + ")");
  line("integrator", o.integrator.value("method", "") + ", tolerance " + format_g(o.tolerance, 3));
  line("rcac update", o.rcac_update);
  line("wall time", format_g(j["wall_time_s"].get<double>(), 4) + " s");
  line("diverged", o.diverged ? "yes: " + o.divergence_reason : "no");
  if (j.contains("per_orbit") && j["per_orbit"].is_array()) {
    t += "  per orbit           end t (s)   phi_eig at end (deg)   max phi_eig (deg)   max |omega~| (rad/s)   max |d_i| (A m^2)\n";
    // A number, or the "nan" / "inf" of a value that is not finite (JSON output policy).
    const auto num = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); };
    for (const auto& r : j["per_orbit"]) {
      char row[200];
      std::snprintf(row, sizeof row, "    orbit %-3d       %10.1f   %20.6g   %17.6g   %20.6g   %17.6g\n", r["orbit"].get<int>(),
                    num(r["t_end_s"]), num(r["phi_eig_deg_at_end"]), num(r["max_phi_eig_deg"]),
                    num(r["max_omega_tilde_rad_s"]), num(r["max_dipole_Am2"]));
      t += row;
    }
  }
  if (j.contains("settling") && j["settling"].is_object()) {
    const nlohmann::json& st = j["settling"];
    const std::string bound = format_g(st["bound_deg"].get<double>(), 6) + " deg";
    line("settling (orbits)", st["time_s"].is_null()
                                  ? "never within " + bound + " (settling_bound_deg)"
                                  : format_g(st["orbits"].get<double>(), 4) + " orbits = " +
                                        format_g(st["time_s"].get<double>(), 10) + " s (phi_eig <= " + bound +
                                        " from then on; settling_bound_deg)");
  }
  return t;
}

std::string trace_csv_text(const Scenario& s, const RunOutcome& o) {
  return "# rcac " + std::string(RCAC_VERSION) + " trace, scenario " + s.name + ", " + o.path + " path, " +
         o.precision + ", integrator tolerance " + o.tolerance_text + " (columns: docs/TRACE_FORMAT.md)\n" +
         table_to_csv(o.trace);
}

// ------------------------------------------------------------------ manifests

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

Scenario load_scenario_with_overrides(const std::string& name_or_path, const std::vector<std::string>& sets,
                                      const std::string& orbits) {
  Scenario s = load_scenario(name_or_path);
  if (!sets.empty()) apply_overrides(s, sets);
  if (orbits.empty()) return s;
  if (!std::holds_alternative<magnetic::Parameters>(s.system))
    throw InputError("orbits", "only a scenario of System B (magnetic) has an orbit; give duration_s instead");
  char* end = nullptr;
  const double n = std::strtod(orbits.c_str(), &end);
  if (end == orbits.c_str() || *end != '\0' || !std::isfinite(n) || n <= 0 || n > 1000)
    throw InputError("orbits", "expected a number of orbits in (0, 1000], got \"" + orbits + "\"");
  // N orbits rounded up to whole samples (1 orbit of 5615 s at 10 s: 562 samples, 5620 s).
  const double h = s.sample_time_s, samples = std::ceil(n * s.magnetic().orbit_period_s / h * (1 - 1e-12));
  s.duration_s = samples * h;
  return s;
}

// ------------------------------------------------------------------ request helpers

void check_request_keys(const nlohmann::json& request, const std::vector<std::string>& allowed,
                        const std::string& component) {
  for (auto it = request.begin(); it != request.end(); ++it) {
    const std::string& key = it.key();
    if (key == "component" || key == "scenario" || key == "id") continue;
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError(key, "unknown key for component \"" + component + "\" (expected " + list +
                              "; optional: scenario, id)");
  }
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

}  // namespace rcac::cli
