// The rcac command line: CLI11 definitions, dispatch, and the one place where errors become exit
// statuses (docs/CLI.md).
#include "rcac/cli/app.hpp"

#include "cli_internal.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <new>
#include <stdexcept>

namespace rcac::cli {

const std::vector<ExitStatusMeaning>& exit_status_meanings() {
  static const std::vector<ExitStatusMeaning> m = {
      {kExitOk, "success; `compare`: within tolerance; `golden verify`: verified"},
      {kExitBeyondTolerance,
       "`compare`: some value beyond tolerance, a reference column missing from the candidate, or different row counts"},
      {kExitBadInput,
       "bad usage or bad input: one line `rcac: error: <field>: <reason>` on standard error, nothing written"},
      {kExitDiverged,
       "`run`, `golden generate`: the closed loop diverged (state not finite, integrator step budget spent, or "
       "\\|ω\\| above `omega_divergence_bound_rad_s`); the summary is printed and the trace so far is written"},
      {kExitGoldenFailed,
       "`golden verify`: a checksum, size, manifest key, CSV format or re-simulation check failed (one line naming "
       "the file)"},
      {kExitInternal, "internal error (a bug; please report the message)"},
  };
  return m;
}

std::string exit_status_help() {
  std::string t = "Exit status:\n";
  for (const ExitStatusMeaning& e : exit_status_meanings()) {
    std::string plain;  // the Markdown without its code quotes and escapes
    for (const char* c = e.meaning; *c; ++c)
      if (*c != '`' && *c != '\\') plain += *c;
    t += "  " + std::to_string(static_cast<int>(e.status)) + " " + plain + "\n";
  }
  return t + "Documentation: docs/CLI.md (commands), docs/SCENARIO_FORMAT.md (scenario keys), docs/TRACE_FORMAT.md "
             "(trace columns).";
}

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

void print_error(const std::string& field_and_reason) {
  std::cout.flush();
  std::cerr << "rcac: error: " << one_line(field_and_reason) << std::endl;
}

const char* kPrecisionHelp =
    "working precision. Reference path: long-double (default), mp50 (50 digits), mp100 (100 digits, slow), double. "
    "Fast path: double only (default)";

int run_app(int argc, char** argv) {
  CLI::App app{
      "rcac " RCAC_VERSION ": retrospective cost adaptive control (RCAC) of spacecraft attitude with 4 single-gimbal "
      "CMGs (Zhao, Cruz, Bernstein, JGCD 2019), a verified numerical reference implementation.\n\n"
      "Commands:\n"
      "  run        one closed-loop run of a scenario: summary (settling time, final error, min singular value of "
      "B_CMG), optional trace and manifest\n"
      "  scenario   show a built-in scenario as a complete JSON file (to edit), or list them\n"
      "  eval       evaluate one component (plant, performance, rcac_step, igrf, orbit, dipole_allocation, magnetic_plant, magnetic_retrospective_control, magnetic_rls_step) for a JSON request on stdin\n"
      "  golden     generate or verify a golden dataset (trace, Theta snapshots, manifest with checksums)\n"
      "  compare    compare a trace (yours) against a reference trace (e.g. a golden one), channel by channel\n"
      "  sweep      a sweep of section VI (angle, inertia, rotated inertia, passthrough, misalignment) on every core\n\n"
      "Examples:\n"
      "  rcac run                                   # nominal scenario, reference path, long double\n"
      "  rcac run --scenario slew --path fast --json\n"
      "  rcac scenario show nominal > my.json       # edit, then: rcac run --scenario my.json\n"
      "  rcac run --set duration_s=20 --set options.covariance_update=joseph --out out/\n"
      "  rcac compare golden/nominal/trace.csv mytrace.csv --rtol 1e-6 --atol 1e-9\n"
      "Run 'rcac <command> --help' for the options of a command.",
      "rcac"};
  // Only the command named on the command line gets its options and help text: building all of
  // them took longer than a whole fast run (docs/SPEED.md, "Whole process"). Without a known
  // command (rcac --help, a typo), all are built, so the help and the errors are complete.
  const std::string first_arg = argc > 1 ? argv[1] : "";
  const bool known_command = first_arg == "run" || first_arg == "sweep" || first_arg == "scenario" ||
                             first_arg == "eval" || first_arg == "golden" || first_arg == "compare";
  auto define = [&](const char* command) { return !known_command || first_arg == command; };
  const std::string status_help = exit_status_help();
  if (!known_command) app.footer(status_help);
  app.set_version_flag("--version", std::string("rcac ") + RCAC_VERSION + " (precisions built: " + precisions_built() + ")");
  app.require_subcommand(1);
  app.get_formatter()->column_width(34);

  // ---- run ----
  RunArgs ra;
  CLI::App* run = app.add_subcommand("run", "one closed-loop run: settling time, final error, min singular value of B_CMG");
  if (define("run")) {
    const std::string run_details =
        "Run one closed-loop simulation (docs/MODEL.md §5) and print a summary: settling time (first sample time after which "
        "phi_eig <= 3 deg at every sample), final error (mean phi_eig over the last 1 s, deg), minimum singular value "
        "of B_CMG (N m s/rad) and its time, steps (samples k = 0..N), wall time, and whether the run diverged. With "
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
                    "System B: the run length in orbits (orbit_period_s, 5615 s by default), rounded up to whole "
                    "samples: --orbits 10 gives duration_s = 56150, --orbits 1 gives 5620; applied after --set")
        ->type_name("N");
    run->add_option("--tolerance", ra.tolerance,
                    "integrator tolerance (relative and absolute per component; decimal, parsed in the working "
                    "precision). Default: the scenario's integrator_tolerance if > 0, else the path's default "
                    "(reference: eps^(5/6), e.g. 1.6e-16 in long double; fast: rtol 1e-10, atol 1e-12)")
        ->type_name("TOL");
    run->add_flag("--json", ra.json,
                  "also print the summary as one JSON object on the last line of stdout: settling_time_s (null if it "
                  "never settles), final_error_deg, min_singular_value, min_singular_value_time_s, steps, diverged, "
                  "divergence_reason, path, precision, integrator, tolerance, wall_time_s, version, ...");
    run->footer(run_details + "\n\n" + status_help);
  }

  // ---- sweep ----
  SweepArgs sa;
  CLI::App* sweep = app.add_subcommand("sweep", "a sweep of section VI (System A): one closed loop per grid point, table + manifest");
  if (define("sweep")) {
    sweep->add_option("NAME", sa.name, "angle-sweep, inertia-grid, rotated-inertia, passthrough or misalignment")
        ->required()
        ->type_name("NAME");
    sweep->add_option("--path", sa.path, "fast (default: double, Dormand-Prince 5(4)) or reference")->type_name("fast|reference");
    sweep->add_option("--precision", sa.precision, kPrecisionHelp)->type_name("P");
    sweep->add_option("--tolerance", sa.tolerance, "integrator tolerance, as for rcac run")->type_name("TOL");
    sweep->add_option("--step", sa.step,
                      "grid step (A-12; docs/SWEEPS.md): angle-sweep and misalignment 1 deg, rotated-inertia 5 deg, "
                      "inertia-grid and passthrough 1 kg m^2 (defaults)")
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
        "Grids (SPEC section 7; docs/SWEEPS.md): angle-sweep phi_C = -180..180 deg about [1 1 1], e1, e2, e3 (1444 points); "
        "misalignment -40..25 deg about the same four axes (264); rotated-inertia -180..180 deg about [1 1 1], 300 s each "
        "(73); inertia-grid lambda1 in {8, 10, 20, 30}, lambda2 in [lambda1/2, lambda1], lambda3 <= lambda2, "
        "lambda2 + lambda3 >= lambda1 (434); passthrough the inertia grid without noise, reporting every run with min "
        "sv(B_CMG) < 0.1 and the smallest.\n"
        "table.csv is the same bit for bit whatever --jobs and number of MPI processes; the wall times are in timing.csv.\n"
        "MPI (docs/SWEEPS.md): mpirun -n N rcac sweep ... runs the sweep on N processes (one machine or many); rank 0 "
        "writes DIR and hands out the points one at a time; --jobs is per process. As root add --allow-run-as-root.\n"
        "Examples:\n"
        "  rcac sweep angle-sweep --jobs 2\n"
        "  rcac sweep inertia-grid --step 2 --out out/inertia\n"
        "  rcac sweep misalignment --path reference --precision double --jobs 2\n"
        "  mpirun --allow-run-as-root -n 3 rcac sweep angle-sweep\n\n" +
        status_help);
  }

  // ---- scenario ----
  CLI::App* scen = app.add_subcommand("scenario", "built-in scenarios (docs/MODEL.md §7) as JSON files: list, show");
  scen->require_subcommand(1);
  std::string show_name;
  std::vector<std::string> show_sets;
  CLI::App* show = scen->add_subcommand(
      "show", "print a scenario as a complete JSON file (every key, docs/SCENARIO_FORMAT.md); edit it and pass it "
              "to 'rcac run --scenario FILE'");
  CLI::App* list = scen->add_subcommand("list", "list the built-in scenarios with a one-line description");
  if (define("scenario")) {
    show->footer("Example:\n  rcac scenario show slew > my.json && rcac run --scenario my.json\n\n" + status_help);
    show->add_option("NAME", show_name, "built-in scenario name or scenario file")->required()->type_name("NAME|FILE");
    show->add_option("--set", show_sets, "override a key before printing (as for run)")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);
    list->footer(status_help);
    scen->footer(status_help);
  }

  // ---- eval ----
  EvalArgs ea;
  CLI::App* eval = app.add_subcommand("eval", "evaluate one component (plant, performance, rcac_step, igrf, orbit, dipole_allocation, magnetic_plant, magnetic_retrospective_control, magnetic_rls_step): JSON in, JSON out");
  if (define("eval")) {
    const std::string eval_details =
        "Read one JSON request on stdin, write one JSON response (one line) on stdout; with --lines, one request\n"
        "per line, one response line each, in order (many requests through one process).\n"
        "  {\"component\":\"plant\", \"state\":{\"R\":[[..],[..],[..]], \"omega\":[3], \"gimbal_angle\":[4]}, \"u\":[4]}\n"
        "     -> R_dot, omega_dot, gimbal_angle_dot, J, B1, B2, B_cmg (thrusters: no gimbal_angle, gimbal_angle_dot, B1, B2, B_cmg)\n"
        "  {\"component\":\"performance\", \"R_B\":3x3, \"omega\":[3], \"R_C\":3x3, \"omega_C\":[3]}\n"
        "     -> z, R_tilde, omega_tilde, S, s, eigenangle_deg\n"
        "  {\"component\":\"rcac_step\", \"k\":k, \"Theta\":[l_Theta], \"P\":l_Theta x l_Theta, \"phi_prev\":[..], "
        "\"u_prev\":[l_u], \"z\":[7], \"phi\":[..]}\n"
        "     -> Theta_next, P_next, u   (Theta: column-major vec of A-5; options A-1..A-4 from the scenario)\n"
        "System B's field and orbit (no scenario needed):\n"
        "  {\"component\":\"igrf\", \"decimal_year\":y (1900..2030), \"geocentric\":{\"colatitude_deg\", \"longitude_deg\", "
        "\"radius_km\"}}  or  \"geodetic\":{\"latitude_deg\", \"longitude_deg\", \"height_km\"} (WGS84), exactly one\n"
        "     -> X_nT (north), Y_nT (east), Z_nT (down) in the frame of the input, F_nT, earth_fixed_nT [3], frame (IGRF-14)\n"
        "  {\"component\":\"orbit\", \"t_s\":t, \"epoch_jd\":JD of t = 0 (optional, UT1 = UTC; default 2455197.5 = 2010-01-01T00:00)}\n"
        "     -> position_inertial_m, velocity_inertial_m_s, position_earth_fixed_m, velocity_earth_fixed_m_s "
        "(relative to the Earth: R3(ERA) (v - w_E z x r)), era_rad, earth_rotation_rate_rad_s   (Table 1 circular orbit)\n"
        "  {\"component\":\"dipole_allocation\", \"u\":[3] (desired torque, N m), \"b\":[3] (body-frame field, T)}\n"
        "     -> d_Am2 = b x u / |b|^2 (B.53), B_SC = -b^x b^x / |b|^2 (B.55), torque_Nm = d x b = B_SC u (B.51-B.54)\n"
        "  {\"component\":\"magnetic_retrospective_control\", \"H\":[l_z x l_u], \"z\":[l_z], \"u_prev\":[l_u], \"R_Z\":[l_z] (diagonal), \"R_U\":[l_u] (diagonal)}\n"
        "     -> u_hat = argmin (z - H u_prev + H u)^T R_Z (..) + u^T R_U u (B.21-B.26, one step, by QR), z_hat, cost\n"
        "  {\"component\":\"magnetic_rls_step\", \"Theta\":[l_u x n], \"P\":[n x n], \"phi\":[n], \"u_hat\":[l_u], \"normalization\":\"unit_term\"|\"printed\"}\n"
        "     -> Theta_next, P_next (B.32-B.33 with B-1: g = 1 + phi^T P phi, or phi^T P phi as printed)\n"
        "System B's plant (needs a System B scenario, e.g. \"scenario\":\"orbit-uncontrolled\"):\n"
        "  {\"component\":\"magnetic_plant\", \"t_s\":t, \"state\":{\"R\":3x3, \"omega\":[3]}, \"dipole_Am2\":[3]}\n"
        "     -> R_dot, omega_dot (B.1-B.2), b_nT (body field), torque_Nm = d x b, B_inertial_nT, position_inertial_m, era_rad, J\n"
        "Optional in every request: \"scenario\" (built-in name, file, or scenario object; default nominal), \"id\" "
        "(echoed). Matrices are lists of rows. Numbers: JSON numbers or decimal strings (strings keep every digit in "
        "long-double/mp50). Output: double -> JSON numbers (shortest round trip); long-double and mp50 -> decimal "
        "strings with max_digits10 digits; non-finite -> \"nan\", \"inf\", \"-inf\".\n"
        "Example:\n"
        "  echo '{\"component\":\"performance\",\"R_B\":[[1,0,0],[0,1,0],[0,0,1]],\"omega\":[0,0,0],"
        "\"R_C\":[[1,0,0],[0,0,-1],[0,1,0]],\"omega_C\":[0,0,0]}' | rcac eval --precision mp50";
    eval->add_option("--path", ea.path, "reference (default) or fast (double)")->type_name("fast|reference");
    eval->add_option("--precision", ea.precision,
                     "reference: long-double (default), mp50, double; fast: double")
        ->type_name("P");
    eval->add_option("--request", ea.request_file, "read the request from FILE instead of stdin")->type_name("FILE");
    eval->add_flag("--lines", ea.lines,
                   "one request per line in, one response per line out, in order, each as soon as it is ready; a "
                   "bad line gets {\"line\": N, \"error\": {\"field\", \"reason\"}} in its place and the rest go on "
                   "(exit 2 if any line failed)");
    eval->add_option("--jobs,-j", ea.jobs, "with --lines: lines evaluated at once, one thread each (default 1); the "
                     "responses keep the order of the lines")->type_name("N");
    eval->footer(eval_details + "\n\n" + status_help);
  }

  // ---- golden ----
  CLI::App* golden = app.add_subcommand("golden", "golden datasets: generate (reference path), verify");
  golden->require_subcommand(1);
  GoldenGenerateArgs ga;
  CLI::App* gen = golden->add_subcommand("generate", "run the reference path and write a golden dataset");
  if (define("golden")) {
    const std::string gen_details =
        "Run the reference path and write DIR/trace.csv, DIR/Theta.csv (Theta_{k+1} after step k, columns k, "
        "Theta_1..Theta_lTheta) and DIR/manifest.json (as for run, plus SHA-256 of every data file and, with "
        "--certify-precision, per-channel certified digits: the run repeated in a higher precision with a tighter "
        "tolerance, compared channel by channel, overall and per --certify-window seconds).\n"
        "Example:\n"
        "  rcac golden generate --scenario nominal --certify-precision mp100 --out golden/nominal";
    gen->add_option("--scenario", ga.scenario, "built-in scenario name or scenario file (required)")
        ->required()
        ->type_name("NAME|FILE");
    gen->add_option("--set", ga.sets, "override a scenario key (as for run); repeatable")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);
    gen->add_option("--precision", ga.precision, "mp50 (default), long-double, mp100 or double")->type_name("P");
    gen->add_option("--tolerance", ga.tolerance, "integrator tolerance; default: the precision's eps^(5/6)")
        ->type_name("TOL");
    gen->add_option("--duration", ga.duration, "run length in seconds (whole samples), i.e. --set duration_s=S")
        ->type_name("S");
    gen->add_option("--orbits", ga.orbits, "System B: run length in orbits, rounded up to whole samples (as for run)")
        ->type_name("N");
    gen->add_option("--Theta-steps", ga.Theta_steps,
                    "steps k at which Theta_{k+1} (the RCAC parameters) is stored in Theta.csv; default: every tenth of the run")
        ->type_name("k1,k2,...");
    gen->add_option("--certify-precision", ga.certify_precision,
                    "none (default), or a precision above --precision (long-double, mp50, mp100) to certify the "
                    "digits of the golden values (mp100 of a 50 s run takes a long time)")
        ->type_name("P|none");
    gen->add_option("--certify-tolerance", ga.certify_tolerance,
                    "integrator tolerance of the certification run; default: the golden run's tolerance / 1e6")
        ->type_name("TOL");
    gen->add_option("--certify-window", ga.certify_window_s,
                    "seconds per window of the digits-over-time record (default 10)")
        ->type_name("S");
    gen->add_option("--out", ga.out, "output directory (required; created if missing)")->required()->type_name("DIR");
    gen->footer(gen_details + "\n\n" + status_help);
  }

  GoldenVerifyArgs gv;
  CLI::App* ver = golden->add_subcommand("verify", "check a golden (or run --out) directory: checksums, completeness, re-simulation");
  if (define("golden")) {
    const std::string ver_details =
        "Verify a golden (or run --out) directory: manifest.json complete, every listed file present with its "
        "SHA-256 and size, CSV well-formed with the documented columns and row count, and a re-simulation of the "
        "first --samples sample intervals from the manifest's scenario agreeing with the stored trace (and Theta) to "
        "the digits the check's precision and integrator tolerance allow. Exit 0 verified, 4 failed (one-line reason).\n"
        "Example:\n"
        "  rcac golden verify golden/nominal";
    ver->add_option("DIR", gv.dir, "the directory")->required()->type_name("DIR");
    ver->add_option("--precision", gv.precision,
                    "precision of the re-simulation; default: the manifest's. A lower one (e.g. long-double for an "
                    "mp50 golden) is faster and checks agreement to that precision only")
        ->type_name("P");
    ver->add_option("--samples", gv.samples, "sample intervals to re-simulate (default 10)")->type_name("N");
    golden->footer(status_help);
    ver->footer(ver_details + "\n\n" + status_help);
  }

  // ---- compare ----
  CompareArgs ca;
  CLI::App* cmp = app.add_subcommand("compare", "compare a trace (yours) with a reference trace (e.g. golden), channel by channel");
  if (define("compare")) {
    const std::string cmp_details =
        "Compare CANDIDATE.csv against REFERENCE.csv (traces, docs/TRACE_FORMAT.md). Columns are matched by name in "
        "any order; extra candidate columns are ignored; rows by index. Per channel: max absolute and relative "
        "difference, digits of agreement (-log10 max_rel), first sample beyond tolerance (|c - r| > atol + rtol |r|). "
        "Within tolerance only if no value is beyond it, no column is missing and the row counts are equal. "
        "Your trace: a header line with the documented column names, one row per sample k = 0..N; '#' lines are "
        "comments; any decimal notation.\n"
        "Example (your trace against a golden one):\n"
        "  rcac compare golden/nominal/trace.csv my_trace.csv --rtol 1e-9 --atol 1e-12\n"
        "  rcac compare golden/nominal/trace.csv my_trace.csv --plot digits.png";
    cmp->add_option("REFERENCE", ca.reference, "reference trace, e.g. a golden trace.csv")->required()->type_name("REFERENCE.csv");
    cmp->add_option("CANDIDATE", ca.candidate, "trace to check (yours)")->required()->type_name("CANDIDATE.csv");
    cmp->add_option("--columns", ca.columns, "compare only these columns; default: every reference column except k")
        ->type_name("a,b,...");
    cmp->add_option("--rtol", ca.rtol, "relative tolerance (default 1e-6)")->type_name("R");
    cmp->add_option("--atol", ca.atol, "absolute tolerance (default 1e-9)")->type_name("A");
    cmp->add_flag("--json", ca.json, "print the report as JSON (compare_report_json) instead of text");
    cmp->add_option("--plot", ca.plot,
                    "also draw OUT.png or OUT.svg: the digits of agreement of each channel family (R_B, omega, theta, ...) "
                    "against time, each |candidate - reference| measured against the family's largest |reference| value "
                    "(python3 + matplotlib); shows where your trace departs from the reference")
        ->type_name("OUT.png");
    cmp->footer(cmp_details + "\n\n" + status_help);
  }

  if (argc <= 1) {
    std::cout << app.help();
    print_error("usage: a command is required (run, scenario, eval, golden, compare)");
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(std::string("usage: ") + e.what() + " (see rcac --help)");
    return kExitBadInput;
  }

  if (*run) return cmd_run(ra);
  if (*show) return cmd_scenario_show(show_name, show_sets);
  if (*list) return cmd_scenario_list();
  if (*eval) return cmd_eval(ea);
  if (*gen) return cmd_golden_generate(ga);
  if (*ver) return cmd_golden_verify(gv);
  if (*cmp) return cmd_compare(ca);
  if (*sweep) return cmd_sweep(sa);
  print_error("usage: a command is required (see rcac --help)");
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  set_command_line(std::vector<std::string>(argv, argv + argc));
  try {
    return run_app(argc, argv);
  } catch (const VerifyError& e) {
    print_error(e.what());
    return kExitGoldenFailed;
  } catch (const InputError& e) {
    print_error(e.what());
    return kExitBadInput;
  } catch (const nlohmann::json::exception& e) {  // a JSON value of the wrong type that slipped past a check
    print_error(std::string("input: ") + e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    print_error(std::string("input: ") + e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    print_error("memory: out of memory");
    return kExitInternal;
  } catch (const std::exception& e) {
    print_error(std::string("internal: ") + e.what());
    return kExitInternal;
  } catch (...) {
    print_error("internal: unknown exception");
    return kExitInternal;
  }
}

}  // namespace rcac::cli
