// `rcac run`: one closed-loop run of a scenario, its summary, and with --out its trace and manifest.
#include "commands.hpp"

#include "rcac/engine/commands.hpp"
#include "rcac/engine/output.hpp"

#include <iostream>
#include <memory>

namespace rcac::cli {

const char* const kPrecisionHelp =
    "working precision. Reference path: long-double (default), mp50 (50 digits), mp100 (100 digits, slow), double. "
    "Fast path: double only (default)";

namespace {

int print_run(const engine::RunArgs& a) {
  const engine::RunResult r = engine::run_command(a);
  std::cout << engine::summary_text(r.scenario, r.outcome, r.summary);
  if (!a.out.empty()) std::cout << "  wrote               " << a.out << "/trace.csv, " << a.out << "/manifest.json\n";
  if (a.json) std::cout << r.summary.dump() << "\n";
  std::cout.flush();
  return r.outcome.diverged ? engine::kExitDiverged : engine::kExitOk;
}

}  // namespace

std::vector<Command> add_run(CLI::App& app, const CommandContext& c) {
  const auto args = std::make_shared<engine::RunArgs>();
  engine::RunArgs& ra = *args;
  CLI::App* run = app.add_subcommand("run", "one closed-loop run: settling time, final error, the system's own figures");
  if (c.define) {
    const std::string run_details =
        "Run one closed-loop simulation (docs/MODEL.md §5) and print a summary: settling time (first sample time after which "
        "phi_eig <= 3 deg at every sample), final error (mean phi_eig over the last 1 s, deg), the system's own figures "
        "(" + engine::summary_figures_help() + "), steps (samples k = 0..N), wall time, and whether the run diverged. With "
        "no options: the built-in nominal scenario, reference path, long double.\n"
        "Examples:\n"
        "  rcac run\n"
        "  rcac run --scenario gimbal-lock --path fast --json\n"
        "  rcac run --set duration_s=20 --set options.covariance_update=literal --out out/literal\n"
        "  rcac run --scenario my.json --precision mp50 --out out/my";
    run->add_option("--scenario", ra.scenario,
                    "built-in scenario name (see 'rcac scenario list') or a scenario JSON file "
                    "(docs/SCENARIO_FORMAT.md). Default: nominal")
        ->type_name("NAME|FILE");
    run->add_option("--path", ra.path,
                    "reference (templates in long double / multiprecision, extrapolation integrator; default) or "
                    "fast (double, Dormand-Prince 5(4))")
        ->type_name("fast|reference");
    run->add_option("--precision", ra.precision, kPrecisionHelp)->type_name("P");
    run->add_option("--set", ra.sets,
                    "override one scenario key, e.g. --set duration_s=20 --set options.covariance_update=literal "
                    "--set wheels[0].spin_rad_s=500 (VALUE is JSON, or a bare string; keys, units and defaults: "
                    "docs/SCENARIO_FORMAT.md or 'rcac scenario show nominal'). Repeatable; all are applied "
                    "together, then validated")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);
    run->add_option("--out", ra.out,
                    "write DIR/trace.csv (columns: docs/TRACE_FORMAT.md, max_digits10 digits of the precision) and "
                    "DIR/manifest.json (scenario, options, errata choices, integrator, noise, version, checksums, "
                    "command line). DIR is created if missing; files are written atomically")
        ->type_name("DIR");
    run->add_option("--orbits", ra.orbits,
                    "for a scenario that flies an orbit: the run length in orbits of orbit_period_s, rounded up to "
                    "whole samples (at orbit_period_s = 5615 and sample_time_s = 10: --orbits 10 gives duration_s = "
                    "56150, --orbits 1 gives 5620); applied after --set")
        ->type_name("N");
    run->add_option("--tolerance", ra.tolerance,
                    "integrator tolerance (relative and absolute per component; decimal, parsed in the working "
                    "precision). Default: the scenario's integrator_tolerance if > 0, else the path's default "
                    "(reference: eps^(5/6), e.g. 1.6e-16 in long double; fast: rtol 1e-10, atol 1e-12)")
        ->type_name("TOL");
    run->add_flag("--json", ra.json,
                  "also print the summary as one JSON object on the last line of stdout: settling_time_s (null if it "
                  "never settles), final_error_deg, the system's own figures (above), steps, diverged, "
                  "divergence_reason, path, precision, integrator, tolerance, wall_time_s, version, ... (docs/CLI.md)");
    run->footer(run_details + "\n\n" + c.status_help);
  }
  return {{run, [args] { return print_run(*args); }}};
}

}  // namespace rcac::cli
