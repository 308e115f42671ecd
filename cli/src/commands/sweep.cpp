// `rcac sweep NAME`: a sweep of section VI, one closed loop per grid point (docs/SWEEPS.md).
#include "commands.hpp"

#include "rcac/engine/commands.hpp"
#include "rcac/engine/output.hpp"

#include <iostream>
#include <memory>

namespace rcac::cli {

namespace {

int print_sweep(const engine::SweepArgs& a) {
  const engine::SweepReport r = engine::sweep_command(a);
  if (r.worker_rank) return engine::kExitOk;  // rank 0 reports
  // "  label" padded to 22 columns (at least one space), then the value.
  const auto field = [](const std::string& label) { return "  " + label + std::string(label.size() < 20 ? 20 - label.size() : 1, ' '); };
  std::cout << "rcac sweep " << r.name << ": " << r.points << " points (" << r.resumed << " resumed, " << r.computed
            << " computed), " << r.path << " path, " << r.precision << ", --jobs " << r.jobs
            << (r.mpi_processes > 1 ? ", " + std::to_string(r.mpi_processes) + " MPI processes" : std::string()) << "\n"
            << field("settled") << r.settled << " of " << r.points << "\n"
            << field("diverged") << r.diverged << "\n";
  if (r.smallest_point >= 0)
    std::cout << field("smallest " + r.watched_label) << r.smallest << " " << r.watched_unit << " at point "
              << r.smallest_point << "\n";
  if (r.below >= 0)
    std::cout << field(r.watched_label + " below " + engine::format_g(r.below_threshold)) << r.below << " runs\n";
  std::cout << field("wall time") << engine::format_g(r.wall_time_s, 4) << " s";
  if (r.computed > 0) std::cout << " (" << engine::format_g(r.computed / r.wall_time_s, 4) << " points/s)";
  std::cout << "\n" << field("wrote") << r.dir << "/{table.csv, timing.csv, manifest.json}\n";
  return engine::kExitOk;
}

}  // namespace

std::vector<Command> add_sweep(CLI::App& app, const CommandContext& c) {
  const auto args = std::make_shared<engine::SweepArgs>();
  engine::SweepArgs& sa = *args;
  CLI::App* sweep = app.add_subcommand("sweep", "one closed loop per point of a grid (the sweeps of the papers), table + manifest");
  if (c.define) {
    sweep->add_option("NAME", sa.name, "one of " + engine::sweep_names())
        ->required()
        ->type_name("NAME");
    sweep->add_option("--path", sa.path, "fast (default: double, Dormand-Prince 5(4)) or reference")->type_name("fast|reference");
    sweep->add_option("--precision", sa.precision, kPrecisionHelp)->type_name("P");
    sweep->add_option("--tolerance", sa.tolerance, "integrator tolerance, as for rcac run")->type_name("TOL");
    sweep->add_option("--step", sa.step, "grid step (A-12; docs/SWEEPS.md), in the unit of the sweep's grid (below)")
        ->type_name("STEP");
    sweep->add_option("--set", sa.sets, "override a scenario key at every point, as for rcac run (the swept keys are set last)")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);
    sweep->add_option("--jobs,-j", sa.jobs, "closed loops run at once, one thread each (default 1)")->type_name("N");
    sweep->add_option("--out", sa.out,
                      "DIR (default sweep-NAME): table.csv, timing.csv, manifest.json, and points/ (one file per "
                      "finished point). Run the same command again to resume: finished points are skipped")
        ->type_name("DIR");
    sweep->footer(
        "Grids (docs/SWEEPS.md):\n" + engine::sweeps_help() +
        "table.csv is the same bit for bit whatever --jobs and number of MPI processes; the wall times are in timing.csv.\n"
        "MPI (docs/SWEEPS.md): mpirun -n N rcac sweep ... runs the sweep on N processes (one machine or many); rank 0 "
        "writes DIR and hands out the points one at a time; --jobs is per process. As root add --allow-run-as-root.\n"
        "Examples:\n"
        "  rcac sweep angle-sweep --jobs 2\n"
        "  rcac sweep inertia-grid --step 2 --out out/inertia\n"
        "  rcac sweep misalignment --path reference --precision double --jobs 2\n"
        "  mpirun --allow-run-as-root -n 3 rcac sweep angle-sweep\n\n" +
        c.status_help);
  }
  return {{sweep, [args] { return print_sweep(*args); }}};
}

}  // namespace rcac::cli
