// `rcac golden generate` and `rcac golden verify`.
#include "rcac/engine/commands.hpp"
#include "rcac/engine/output.hpp"
#include "numeric_io.hpp"

#include "rcac/scenario/scenario_json.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <cmath>
#include <cstdlib>
#include <set>

namespace rcac::engine {
namespace {

std::vector<int> parse_steps(const std::string& text, int N) {
  std::vector<int> steps;
  for (const std::string& item : split_list(text)) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || errno != 0)
      throw InputError("Theta-steps", "expected a comma-separated list of step indices, got \"" + item + "\"");
    if (v < 0 || v > N)
      throw InputError("Theta-steps", "step " + item + " is outside 0.." + std::to_string(N) + " (the run's samples)");
    steps.push_back(static_cast<int>(v));
  }
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  return steps;
}

Table Theta_table(const RunOutcome& o) {
  Table t;
  t.columns.push_back("k");
  for (int i = 1; i <= o.Theta_dim; ++i) t.columns.push_back("Theta_" + std::to_string(i));
  for (const auto& [k, v] : o.Theta_snapshots) {
    std::vector<std::string> row{std::to_string(k)};
    row.insert(row.end(), v.begin(), v.end());
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table rows_subset(const Table& t, size_t begin, size_t end) {
  Table s;
  s.columns = t.columns;
  s.rows.assign(t.rows.begin() + static_cast<long>(std::min(begin, t.rows.size())),
                t.rows.begin() + static_cast<long>(std::min(end, t.rows.size())));
  return s;
}

/// Per channel digits of candidate (the golden) against reference (the certification run).
nlohmann::json certify_channels(const Table& ref, const Table& cand, double cap, double& min_digits) {
  const CompareResult r = compare_tables(ref, cand, {}, 0, 0);
  nlohmann::json ch = nlohmann::json::object();
  const std::map<std::string, double> family_scale = family_scales<double>(ref);
  WorstChannel worst(cap);
  for (const ChannelDiff& d : r.channels) {
    const size_t col = static_cast<size_t>(std::find(ref.columns.begin(), ref.columns.end(), d.column) - ref.columns.begin());
    const double scale = column_max_abs<double>(ref, col);
    const double relative = digits_of_agreement(d.max_rel, 1.0, cap);
    const double scaled = digits_of_agreement(d.max_abs, scale > 0 ? scale : 1.0, cap);
    const double family = digits_of_agreement(d.max_abs, family_scale.at(channel_family(d.column)), cap);
    ch[d.column] = {{"family_digits", family}, {"relative_digits", relative}, {"scaled_digits", scaled},
                    {"max_abs", json_number(d.max_abs)}, {"max_rel", json_number(d.max_rel)}};
    worst.add(d.column, family);
  }
  min_digits = worst.digits;
  return ch;
}

nlohmann::json certification(const Scenario& s, const RunOutcome& golden, const GoldenGenerateArgs& a,
                             const std::vector<int>& Theta_steps) {
  RunRequest rq;
  rq.tolerance = a.certify_tolerance.empty() ? format_g(golden.tolerance * 1e-6, 17) : a.certify_tolerance;
  rq.Theta_steps = Theta_steps;
  rq.progress = progress_printer("rcac golden certify " + a.certify_precision);
  const RunOutcome c = run_engine("reference", a.certify_precision, s, rq);
  progress_finish();
  const double cap = golden.digits;  // no more digits than the golden file holds
  nlohmann::json j;
  j["precision"] = c.precision;
  j["tolerance"] = c.tolerance_text;
  j["integrator"] = c.integrator;
  j["method"] = "the same scenario re-run in " + c.precision + " with integrator tolerance " + rq.tolerance +
                "; per channel, family_digits = -log10(max |golden - certified| / S) with S the largest |certified| of "
                "the channel's family (R_B, omega, z, u, ...; at least the floor of its unit: 1e-3, 1e-12 for N m, 1e-8 for "
                "A m^2), the certified figure and the one min_digits takes the minimum of (the measured channels *_meas_* "
                "excluded: each is a true channel plus exact noise); relative_digits = "
                "-log10(max |golden - certified| / |certified|) per sample (large near zeros: channels that are zero "
                "by symmetry hold rounding noise only); scaled_digits = -log10(max |golden - certified| / max "
                "|certified| of the channel); all capped at the digits written (" + std::to_string(golden.digits) + ")";
  j["diverged"] = c.diverged;
  j["rows_certified"] = std::min(c.trace.rows.size(), golden.trace.rows.size());
  if (c.trace.rows.size() != golden.trace.rows.size())
    j["warning"] = "row counts differ: golden " + std::to_string(golden.trace.rows.size()) + ", certification " +
                   std::to_string(c.trace.rows.size());
  const size_t n = std::min(c.trace.rows.size(), golden.trace.rows.size());
  const Table ref = rows_subset(c.trace, 0, n), cand = rows_subset(golden.trace, 0, n);
  double min_digits = cap;
  j["channels"] = certify_channels(ref, cand, cap, min_digits);
  j["min_digits"] = min_digits;
  // How the digits evolve: per window (t_prev, t_w] of certify_window_s seconds.
  nlohmann::json ev;
  ev["window_s"] = a.certify_window_s;
  nlohmann::json t_end = nlohmann::json::array(), overall = nlohmann::json::array();
  std::map<std::string, nlohmann::json> per;
  size_t begin = 0;
  for (int w = 1; begin < n; ++w) {
    const double edge = w * a.certify_window_s;
    size_t end = begin;
    while (end < n && golden.t_s[end] <= edge * (1 + 1e-12)) ++end;
    if (end == begin) continue;
    double md = cap;
    const nlohmann::json chw = certify_channels(rows_subset(ref, begin, end), rows_subset(cand, begin, end), cap, md);
    t_end.push_back(golden.t_s[end - 1]);
    overall.push_back(md);
    for (auto it = chw.begin(); it != chw.end(); ++it) per[it.key()].push_back(it.value()["family_digits"]);
    begin = end;
  }
  ev["t_end_s"] = t_end;
  ev["min_digits"] = overall;
  ev["channels"] = per;
  j["evolution"] = ev;
  if (!Theta_steps.empty()) {
    const Table tr = Theta_table(c), tc = Theta_table(golden);
    if (tr.rows.size() == tc.rows.size()) {
      double md = cap;
      nlohmann::json per_step = nlohmann::json::object();
      for (size_t i = 0; i < tr.rows.size(); ++i) {
        double mdi = cap;
        certify_channels(rows_subset(tr, i, i + 1), rows_subset(tc, i, i + 1), cap, mdi);
        per_step[tr.rows[i][0]] = mdi;
        md = std::min(md, mdi);
      }
      j["Theta"] = {{"min_digits", md}, {"per_step", per_step}};
    }
  }
  return j;
}

}  // namespace

GoldenGenerated golden_generate(const GoldenGenerateArgs& a) {
  if (a.scenario.empty()) throw InputError("scenario", "required (a built-in name or a scenario file)");
  if (a.out.empty()) throw InputError("out", "required (the golden directory to write)");
  std::string path = "reference", precision = a.precision;
  const Precision& golden = resolve_path_precision(path, precision, false);
  if (a.certify_precision != "none") {
    // A reference precision above double, and above the golden one (the precisions' one order: digits10).
    const Precision* certify = nullptr;
    for (const Precision& p : precisions())
      if (p.path == "reference" && p.name == a.certify_precision && p.name != "double") certify = &p;
    if (certify == nullptr)
      throw InputError("certify-precision", "must be none, long-double, mp50 or mp100, got \"" + a.certify_precision + "\"");
    if (certify->digits10 <= golden.digits10)
      throw InputError("certify-precision", "must be more precise than --precision " + precision);
  }
  // Checked now, not after the (long) golden run.
  if (!a.certify_tolerance.empty() && !is_decimal_literal(a.certify_tolerance))
    throw InputError("certify-tolerance", "expected a decimal number, got \"" + a.certify_tolerance + "\"");
  if (!a.tolerance.empty() && !is_decimal_literal(a.tolerance))
    throw InputError("tolerance", "expected a decimal number, got \"" + a.tolerance + "\"");
  if (!std::isfinite(a.certify_window_s) || a.certify_window_s <= 0)
    throw InputError("certify-window", "must be > 0 seconds");
  std::vector<std::string> sets = a.sets;
  if (!a.duration.empty()) sets.push_back("duration_s=" + a.duration);
  const Scenario s = load_scenario_with_overrides(a.scenario, sets, a.orbits);
  const int N = sample_intervals(s);
  std::vector<int> steps;
  if (!a.Theta_steps.empty()) {
    steps = parse_steps(a.Theta_steps, N);
  } else {  // default: every tenth of the run
    for (int i = 1; i <= 10; ++i) steps.push_back(static_cast<int>(std::lround(double(i) * N / 10)));
    steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  }
  OutDir out = prepare_out_dir(a.out, 1.2 * estimated_trace_bytes(s, path, precision) + 16384);  // trace, Theta.csv, manifest
  try {
    RunRequest rq;
    rq.tolerance = a.tolerance;
    rq.Theta_steps = steps;
    rq.progress = progress_printer("rcac golden " + s.name);
    const auto t0 = std::chrono::steady_clock::now();
    GoldenGenerated g;
    g.scenario = s;
    g.outcome = run_engine(path, precision, s, rq);
    const RunOutcome& o = g.outcome;
    progress_finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    g.summary = run_summary(s, o, wall);
    g.certification = nullptr;
    if (a.certify_precision != "none") g.certification = certification(s, o, a, steps);
    const std::string trace = trace_csv_text(s, o);
    const std::string Theta = "# rcac " + std::string(RCAC_VERSION) + " golden, scenario " + s.name +
                              ": row k holds " + o.Theta_layout + "\n" +
                              table_to_csv(Theta_table(o));
    nlohmann::json m = make_manifest("golden", s, o, g.summary, {{"trace.csv", trace}, {"Theta.csv", Theta}});
    m["Theta_steps"] = steps;
    m["Theta_dim"] = o.Theta_dim;
    m["certification"] = g.certification;
    write_outputs(out, {{"trace.csv", trace}, {"Theta.csv", Theta}, {"manifest.json", m.dump(2) + "\n"}});
    return g;
  } catch (...) {
    progress_finish();
    abandon_out_dir(out);
    throw;
  }
}

// ------------------------------------------------------------------ verify

namespace {

nlohmann::json parse_manifest(const std::string& text, const std::string& dir) {
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw VerifyError("manifest.json", "not valid JSON (truncated or edited?) at byte " + std::to_string(e.byte));
  }
  if (!m.is_object()) throw VerifyError("manifest.json", "not a JSON object");
  if (m.contains("format") && m["format"] == "rcac-manifest/1")
    throw VerifyError("manifest.json", "format rcac-manifest/1 (theta names) is older than this rcac reads; convert it "
                                       "with tools/migrate_golden_format2.py " + dir + " (names only, numbers unchanged)");
  for (const std::string& k : manifest_required_keys())
    if (!m.contains(k)) throw VerifyError("manifest.json", "missing key \"" + k + "\"");
  if (m["format"] != "rcac-manifest/2") throw VerifyError("manifest.json", "format is not rcac-manifest/2");
  if (!m["files"].is_object()) throw VerifyError("manifest.json", "files: expected an object");
  if (!m["precision"].is_string()) throw VerifyError("manifest.json", "precision: expected a string");
  if (!m["path"].is_string()) throw VerifyError("manifest.json", "path: expected a string");
  if (!m["kind"].is_string()) throw VerifyError("manifest.json", "kind: expected a string");
  if (!m["trace_columns"].is_array()) throw VerifyError("manifest.json", "trace_columns: expected an array");
  for (const auto& c : m["trace_columns"])
    if (!c.is_string()) throw VerifyError("manifest.json", "trace_columns: expected an array of strings");
  if (!m["results"].is_object() || !m["results"].contains("steps") || !m["results"]["steps"].is_number_unsigned())
    throw VerifyError("manifest.json", "results.steps: missing or not a count");
  if (m["results"].contains("diverged") && !m["results"]["diverged"].is_boolean())
    throw VerifyError("manifest.json", "results.diverged: expected true or false");
  if (!m["integrator"].is_object()) throw VerifyError("manifest.json", "integrator: expected an object");
  for (const char* k : {"tolerance", "rtol", "atol"})
    if (m["integrator"].contains(k) && !m["integrator"][k].is_string())
      throw VerifyError("manifest.json", std::string("integrator.") + k + ": expected a decimal string");
  for (auto it = m["files"].begin(); it != m["files"].end(); ++it) {
    // A plain file name in the directory: a manifest cannot make verify read /dev/zero or ../x.
    const std::string& name = it.key();
    const bool plain = !name.empty() && name[0] != '.' && name.size() <= 64 &&
                       name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") ==
                           std::string::npos;
    if (!plain) throw VerifyError("manifest.json", "files: \"" + name + "\" is not a plain file name of the directory");
    const nlohmann::json& entry = it.value();
    if (!entry.is_object() || !entry.contains("sha256") || !entry["sha256"].is_string() || !entry.contains("bytes") ||
        !entry["bytes"].is_number_unsigned())
      throw VerifyError("manifest.json", "files." + name + ": needs sha256 and bytes");
  }
  return m;
}

Table checked_csv(const std::string& name, const nlohmann::json& entry, const std::string& text) {
  const auto bytes = entry["bytes"].get<unsigned long long>();
  if (text.size() < bytes)
    throw VerifyError(name, "truncated: " + std::to_string(text.size()) + " bytes, the manifest records " +
                                std::to_string(bytes));
  const std::string sha = sha256_hex(text);
  if (sha != entry["sha256"].get<std::string>() || text.size() != bytes)
    throw VerifyError(name, "SHA-256 mismatch: the file was modified (file " + sha.substr(0, 16) + "..., manifest " +
                                entry["sha256"].get<std::string>().substr(0, 16) + "...)");
  try {
    return parse_csv(text, name);
  } catch (const InputError& e) {
    throw VerifyError(name, e.reason());
  }
}

std::string read_case_file(const std::string& dir, const std::string& name) {
  try {
    return read_text_file(dir + "/" + name, name);
  } catch (const InputError& e) {
    throw VerifyError(name, e.reason());
  }
}

/// A count in the manifest: a non-negative integer no larger than limit (a float such as 1e300
/// would make the conversion undefined).
size_t manifest_count(const nlohmann::json& v, const std::string& field, size_t limit) {
  if (!v.is_number_unsigned() || v.get<unsigned long long>() > limit)
    throw VerifyError("manifest.json", field + ": expected a count from 0 to " + std::to_string(limit));
  return v.get<size_t>();
}

}  // namespace

GoldenCase golden_case_from_texts(const std::string& dir, const std::string& manifest_text,
                                  const std::function<std::string(const std::string&)>& read_file) {
  GoldenCase g;
  g.manifest = parse_manifest(manifest_text, dir);
  const nlohmann::json& m = g.manifest;
  try {
    g.scenario = scenario_from_json(m["scenario"]);
  } catch (const InputError& e) {
    throw VerifyError("manifest.json", "scenario." + std::string(e.what()));
  }
  g.golden = m["kind"] == "golden";
  const nlohmann::json& files = m["files"];
  if (!files.contains("trace.csv")) throw VerifyError("manifest.json", "files: trace.csv is not listed");
  if (g.golden && !files.contains("Theta.csv")) throw VerifyError("manifest.json", "files: Theta.csv is not listed");
  if (g.golden && !(m.contains("Theta_steps") && m["Theta_steps"].is_array()))
    throw VerifyError("manifest.json", "missing key \"Theta_steps\"");
  for (auto it = files.begin(); it != files.end(); ++it)
    g.tables[it.key()] = checked_csv(it.key(), it.value(), read_file(it.key()));
  return g;
}

GoldenCase read_golden_case(const std::string& dir) {
  const std::string text = read_case_file(dir, "manifest.json");
  return golden_case_from_texts(dir, text, [&](const std::string& name) { return read_case_file(dir, name); });
}

std::vector<int> check_golden_case(const GoldenCase& g) {
  const nlohmann::json& m = g.manifest;
  const Scenario& s = g.scenario;
  // Well-formed trace: the documented columns for this plant, as recorded, rows k = 0, 1, ...
  const Table& trace = g.tables.at("trace.csv");
  const std::vector<std::string> expected = trace_columns(s);
  if (trace.columns != expected) throw VerifyError("trace.csv", "columns differ from docs/TRACE_FORMAT.md for this scenario");
  if (m["trace_columns"].get<std::vector<std::string>>() != expected)
    throw VerifyError("manifest.json", "trace_columns differ from the trace");
  const size_t steps = m["results"]["steps"].get<size_t>();
  if (trace.rows.size() != steps)
    throw VerifyError("trace.csv", std::to_string(trace.rows.size()) + " rows, the manifest records " + std::to_string(steps));
  const int N = sample_intervals(s);
  const bool diverged = m["results"].value("diverged", false);
  if (!diverged && trace.rows.size() != static_cast<size_t>(N) + 1)
    throw VerifyError("trace.csv", std::to_string(trace.rows.size()) + " rows for " + std::to_string(N + 1) + " samples");
  for (size_t i = 0; i < trace.rows.size(); ++i)
    if (trace.rows[i][0] != std::to_string(i)) throw VerifyError("trace.csv", "row " + std::to_string(i) + ": k is not " + std::to_string(i));
  std::vector<int> Theta_steps;
  if (g.golden) {
    for (const auto& k : m["Theta_steps"])
      Theta_steps.push_back(static_cast<int>(manifest_count(k, "Theta_steps", static_cast<size_t>(N))));
    const Table& th = g.tables.at("Theta.csv");
    if (th.columns.empty() || th.columns[0] != "k") throw VerifyError("Theta.csv", "first column must be k");
    if (m.contains("Theta_dim")) {
      const size_t dim = manifest_count(m["Theta_dim"], "Theta_dim", 1u << 20);
      if (th.columns.size() != dim + 1)
        throw VerifyError("Theta.csv", "expected k and " + std::to_string(dim) + " Theta columns");
    }
    for (const auto& r : th.rows)
      if (std::find(Theta_steps.begin(), Theta_steps.end(), std::atoi(r[0].c_str())) == Theta_steps.end())
        throw VerifyError("Theta.csv", "row k = " + r[0] + " is not in Theta_steps");
  }
  return Theta_steps;
}

GoldenVerified golden_verify(const GoldenVerifyArgs& a) {
  if (a.samples < 0) throw InputError("samples", "must be >= 0");
  GoldenCase g = read_golden_case(a.dir);
  const std::vector<int> Theta_steps = check_golden_case(g);
  const nlohmann::json& m = g.manifest;
  const Scenario& s = g.scenario;
  const bool golden = g.golden;
  const nlohmann::json& files = m["files"];
  std::map<std::string, Table>& tables = g.tables;
  const Table& trace = tables["trace.csv"];

  // Re-simulation of the first samples.
  std::string path = m["path"].get<std::string>();
  std::string precision = a.precision.empty() ? m["precision"].get<std::string>() : a.precision;
  try {
    resolve_path_precision(path, precision, false);
  } catch (const InputError& e) {
    if (a.precision.empty()) throw VerifyError("manifest.json", e.what());
    throw;
  }
  const bool same_precision = precision == m["precision"].get<std::string>();
  const int K = std::min<int>(a.samples, static_cast<int>(trace.rows.size()) - 1);
  RunRequest rq;
  rq.max_intervals = K;
  if (same_precision) {
    const nlohmann::json& integ = m["integrator"];
    if (path == "reference") rq.tolerance = integ.value("tolerance", "");
    else if (integ.value("rtol", "") == integ.value("atol", "")) rq.tolerance = integ.value("rtol", "");
  }
  for (int k : Theta_steps)
    if (k <= K) rq.Theta_steps.push_back(k);
  RunOutcome v;
  try {
    v = run_engine(path, precision, s, rq);
  } catch (const InputError& e) {
    throw VerifyError("manifest.json", std::string("re-simulation: ") + e.what());
  }
  // Agreement to what the check's precision and integrator tolerance allow.
  const double tol = std::max(std::pow(10.0, -(v.digits10 - 3)), 1000 * v.tolerance);
  const Table stored = rows_subset(trace, 0, static_cast<size_t>(K) + 1);
  const CompareResult r = compare_tables(stored, rows_subset(v.trace, 0, static_cast<size_t>(K) + 1), {}, tol, tol);
  double worst_digits = 40;
  for (const ChannelDiff& d : r.channels) {
    worst_digits = std::min(worst_digits, d.digits_of_agreement);
    if (d.first_row_beyond_tol >= 0)
      throw VerifyError("trace.csv", "re-simulation in " + precision + " disagrees: " + d.column + " at k = " +
                                         std::to_string(d.first_row_beyond_tol) + " (max |diff| " + format_g(d.max_abs, 3) +
                                         " > tolerance " + format_g(tol, 3) + ")");
  }
  if (!r.within_tolerance) throw VerifyError("trace.csv", "re-simulation produced " + std::to_string(v.trace.rows.size()) + " rows, expected " + std::to_string(K + 1));
  if (golden && !rq.Theta_steps.empty()) {
    Table stored_Theta = tables["Theta.csv"];
    stored_Theta.rows.erase(std::remove_if(stored_Theta.rows.begin(), stored_Theta.rows.end(),
                                           [&](const std::vector<std::string>& row) { return std::atoi(row[0].c_str()) > K; }),
                            stored_Theta.rows.end());
    const CompareResult rt = compare_tables(stored_Theta, Theta_table(v), {}, tol, tol);
    if (!rt.within_tolerance) throw VerifyError("Theta.csv", "re-simulated Theta disagrees at the stored steps <= " + std::to_string(K));
  }
  GoldenVerified report;
  for (auto it = files.begin(); it != files.end(); ++it) report.files.push_back(it.key());
  report.trace_rows = trace.rows.size();
  report.trace_columns = trace.columns.size();
  report.samples = K;
  report.path = path;
  report.precision = precision;
  report.same_precision = same_precision;
  report.tolerance = tol;
  report.min_digits = worst_digits;
  return report;
}

}  // namespace rcac::engine
