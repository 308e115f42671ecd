// `rcac golden generate|verify`: golden datasets, written by the reference path and checked.
#include "commands.hpp"

#include "rcac/engine/commands.hpp"
#include "rcac/engine/output.hpp"

#include <iostream>
#include <memory>

namespace rcac::cli {

namespace {

int print_golden_generate(const engine::GoldenGenerateArgs& a) {
  const engine::GoldenGenerated g = engine::golden_generate(a);
  const nlohmann::json& cert = g.certification;
  std::cout << engine::summary_text(g.scenario, g.outcome, g.summary, "rcac golden generate");
  if (!cert.is_null())
    std::cout << "  certified           " << cert["precision"].get<std::string>() << ": min digits "
              << engine::format_g(cert["min_digits"].get<double>(), 4) << " over all channels"
              << (cert.contains("Theta") ? ", Theta " + engine::format_g(cert["Theta"]["min_digits"].get<double>(), 4) : "")
              << "\n";
  std::cout << "  wrote               " << a.out << "/{trace.csv, Theta.csv, manifest.json}\n";
  return g.outcome.diverged ? engine::kExitDiverged : engine::kExitOk;
}

int print_golden_verify(const engine::GoldenVerifyArgs& a) {
  const engine::GoldenVerified v = engine::golden_verify(a);
  std::cout << "golden verify: OK: " << a.dir << "\n";
  std::cout << "  checksums           ";
  for (const std::string& f : v.files) std::cout << f << " ";
  std::cout << "(SHA-256 and size match)\n";
  std::cout << "  manifest            complete (" << engine::manifest_required_keys().size() << " required keys)\n";
  std::cout << "  trace               " << v.trace_rows << " rows x " << v.trace_columns << " columns, well-formed\n";
  std::cout << "  re-simulation       k = 0.." << v.samples << " in " << v.precision << " (" << v.path << " path)"
            << (v.same_precision ? "" : ", to " + v.precision + " agreement only") << ": within rtol = atol = "
            << engine::format_g(v.tolerance, 3) << ", min digits " << engine::format_g(v.min_digits, 4) << "\n";
  return engine::kExitOk;
}

}  // namespace

std::vector<Command> add_golden(CLI::App& app, const CommandContext& c) {
  CLI::App* golden = app.add_subcommand("golden", "golden datasets: generate (reference path), verify");
  golden->require_subcommand(1);
  const auto generate_args = std::make_shared<engine::GoldenGenerateArgs>();
  engine::GoldenGenerateArgs& ga = *generate_args;
  CLI::App* gen = golden->add_subcommand("generate", "run the reference path and write a golden dataset");
  if (c.define) {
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
    gen->add_option("--orbits", ga.orbits, "for a scenario that flies an orbit: run length in orbits, rounded up to whole samples (as for run)")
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
    gen->footer(gen_details + "\n\n" + c.status_help);
  }

  const auto verify_args = std::make_shared<engine::GoldenVerifyArgs>();
  engine::GoldenVerifyArgs& gv = *verify_args;
  CLI::App* ver = golden->add_subcommand("verify", "check a golden (or run --out) directory: checksums, completeness, re-simulation");
  if (c.define) {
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
    golden->footer(c.status_help);
    ver->footer(ver_details + "\n\n" + c.status_help);
  }
  return {{gen, [generate_args] { return print_golden_generate(*generate_args); }},
          {ver, [verify_args] { return print_golden_verify(*verify_args); }}};
}

}  // namespace rcac::cli
