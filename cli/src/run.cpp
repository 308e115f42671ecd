// `rcac run`: one closed-loop run, a summary, optionally the trace and its manifest.
#include "cli_internal.hpp"

#include <chrono>
#include <iostream>

namespace rcac::cli {

int cmd_run(const RunArgs& a) {
  std::string path = a.path, precision = a.precision;
  resolve_path_precision(path, precision, false);
  const Scenario s = load_scenario_with_overrides(a.scenario, a.sets, a.orbits);
  // Checked before the run, so a long run does not end in "cannot write".
  OutDir out;
  if (!a.out.empty()) out = prepare_out_dir(a.out, 1.1 * estimated_trace_bytes(s, path, precision) + 16384);  // + the manifest

  RunRequest rq;
  rq.tolerance = a.tolerance;
  rq.trace = !a.out.empty();  // the decimal trace only when it is written
  rq.progress = progress_printer("rcac run " + s.name);
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome o;
  try {
    o = run_engine(path, precision, s, rq);
    progress_finish();
  } catch (...) {
    progress_finish();
    abandon_out_dir(out);
    throw;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json summary = run_summary(s, o, wall);

  if (!a.out.empty()) {
    // trace.csv first, manifest.json (which holds its checksum) last.
    const std::string trace = trace_csv_text(s, o);
    summary["out"] = a.out;
    const nlohmann::json manifest = make_manifest("run", s, o, summary, {{"trace.csv", trace}});
    write_outputs(out, {{"trace.csv", trace}, {"manifest.json", manifest.dump(2) + "\n"}});
  }
  std::cout << summary_text(s, o, summary);
  if (!a.out.empty()) std::cout << "  wrote               " << a.out << "/trace.csv, " << a.out << "/manifest.json\n";
  if (a.json) std::cout << summary.dump() << "\n";
  std::cout.flush();
  return o.diverged ? 3 : 0;
}

}  // namespace rcac::cli
