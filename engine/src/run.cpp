// `rcac run`: one closed-loop run, its summary, and with --out the trace and its manifest.
#include "rcac/engine/commands.hpp"
#include "rcac/engine/output.hpp"

#include <chrono>

namespace rcac::engine {

RunResult run_command(const RunArgs& a, const RunCommandOptions& opt) {
  std::string path = a.path, precision = a.precision;
  resolve_path_precision(path, precision, false);
  RunResult res;
  res.scenario = load_scenario_with_overrides(a.scenario, a.sets, a.orbits);
  const Scenario& s = res.scenario;
  // Checked before the run, so a long run does not end in "cannot write".
  OutDir out;
  if (!a.out.empty()) out = prepare_out_dir(a.out, 1.1 * estimated_trace_bytes(s, path, precision) + 16384);  // + the manifest

  RunRequest rq;
  rq.tolerance = a.tolerance;
  rq.trace = !a.out.empty() || opt.trace_rows;  // the decimal trace only when it is written or asked for
  rq.Theta_steps = opt.Theta_steps;
  rq.progress = opt.progress ? *opt.progress : progress_printer("rcac run " + s.name);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    res.outcome = run_engine(path, precision, s, rq);
    progress_finish();
  } catch (...) {
    progress_finish();
    abandon_out_dir(out);
    throw;
  }
  const RunOutcome& o = res.outcome;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.summary = run_summary(s, o, wall);

  if (!a.out.empty()) {
    // trace.csv first, manifest.json (which holds its checksum) last.
    const std::string trace = trace_csv_text(s, o);
    res.summary["out"] = a.out;
    const nlohmann::json manifest = make_manifest("run", s, o, res.summary, {{"trace.csv", trace}});
    write_outputs(out, {{"trace.csv", trace}, {"manifest.json", manifest.dump(2) + "\n"}});
  }
  return res;
}

}  // namespace rcac::engine
