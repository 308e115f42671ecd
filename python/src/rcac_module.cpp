// rcac._core: the Python face of the rcac command line (python/rcac/__init__.py wraps it).
//
// Every function calls the function the command calls (rcac/engine/commands.hpp): eval_request_text
// (`rcac eval`), run_command (`rcac run`), sweep_command (`rcac sweep`), read_golden_case (`rcac golden verify`, before its checks)
// and compare_command (`rcac compare`). JSON crosses the boundary as the text the command prints,
// so a response is the same dictionary as the command's JSON; trace values cross as the decimal
// strings of trace.csv, with a float64 view parsed from them (correctly rounded, as Python's float()).
#include "rcac/engine/commands.hpp"
#include "rcac/engine/output.hpp"

#include "rcac/common/csv.hpp"
#include "rcac/scenario/scenario_json.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <charconv>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace rcac;

namespace {

// Raised from the progress callback when Python has a pending signal (Ctrl-C): not a
// std::exception, so no catch inside the engines takes it for a numerical failure.
struct Interrupted {};

/// Whether Python has a pending signal (Ctrl-C), checked from any thread: KeyboardInterrupt is then
/// set, for py::error_already_set to raise once the engine has returned.
bool interrupt_pending() {
  py::gil_scoped_acquire gil;
  return PyErr_CheckSignals() != 0;
}

// The exception classes of rcac/_errors.py (InputError(field, reason) subclasses ValueError).
py::handle input_error_type, verify_error_type;

void raise_input_error(py::handle type, const std::string& field, const std::string& reason) {
  py::object exc = type(field, reason);
  PyErr_SetObject(type.ptr(), exc.ptr());
}

double parse_double(const std::string& text, const std::string& column) {
  double x = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, x);
  if (r.ec != std::errc() || r.ptr != end)
    throw InputError("trace", "column " + column + ": \"" + text + "\" is not a number");
  return x;
}

/// {"columns": [...], "values": float64 array rows × columns, "text": [column-major lists of str] or None}.
py::dict table_to_python(const Table& t, bool text) {
  const size_t n = t.rows.size(), m = t.columns.size();
  py::array_t<double> values({n, m});
  auto v = values.mutable_unchecked<2>();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < m; ++j) v(i, j) = parse_double(t.rows[i][j], t.columns[j]);
  py::dict d;
  d["columns"] = t.columns;
  d["values"] = values;
  if (text) {
    py::list cols;
    for (size_t j = 0; j < m; ++j) {
      py::list c(n);
      for (size_t i = 0; i < n; ++i) c[i] = py::str(t.rows[i][j]);
      cols.append(c);
    }
    d["text"] = cols;
  } else {
    d["text"] = py::none();
  }
  return d;
}

std::vector<std::string> scenario_names() { return builtin_scenario_names(); }

/// The command line's exit-status mapping (engine::current_failure), as exceptions: bad input
/// (status 2) as InputError, a failed golden verification (4) as VerifyError; any other exception
/// goes on to pybind11's own translators (MemoryError, RuntimeError).
void register_errors() {
  const py::module_ errors = py::module_::import("rcac._errors");
  input_error_type = py::object(errors.attr("InputError")).release();
  verify_error_type = py::object(errors.attr("VerifyError")).release();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (...) {
      const engine::Failure f = engine::current_failure();
      if (f.status == engine::kExitGoldenFailed) raise_input_error(verify_error_type, f.field, f.reason);
      else if (f.status == engine::kExitBadInput) raise_input_error(input_error_type, f.field, f.reason);
      else throw;
    }
  });
}

/// `rcac eval`, one request or --lines; the text is the line the command prints.
void bind_eval(py::module_& m) {
  m.def(
      "eval_json",
      [](const std::string& request, const std::string& path, const std::string& precision) {
        return engine::eval_request_text(request, path, precision).dump();
      },
      py::arg("request"), py::arg("path"), py::arg("precision"),
      "The line `rcac eval --path PATH --precision P` prints for the request text (\"\" = default precision).");

  // `rcac eval --lines` over a list: each request text's response line, or its error object, in order.
  m.def(
      "eval_lines_json",
      [](const std::vector<std::string>& requests, const std::string& path, const std::string& precision) {
        std::string p = path, q = precision;
        engine::resolve_path_precision(p, q, true);
        std::vector<std::pair<std::string, bool>> out;
        out.reserve(requests.size());
        for (std::size_t i = 0; i < requests.size(); ++i) {
          bool failed = false;
          out.emplace_back(engine::eval_line(requests[i], static_cast<long>(i) + 1, p, q, failed).dump(), failed);
        }
        return out;
      },
      py::arg("requests"), py::arg("path"), py::arg("precision"),
      "The lines `rcac eval --lines --path PATH --precision P` prints for these request texts, each with whether it failed.");
}

/// `rcac run`, interruptible by Ctrl-C, its result as a dict.
void bind_run(py::module_& m) {
  m.def(
      "run",
      [](const std::string& scenario, const std::string& path, const std::string& precision,
         const std::vector<std::string>& sets, const std::string& tolerance, const std::string& orbits,
         const std::string& out, const std::vector<int>& Theta_steps, bool text,
         const std::vector<std::string>& command_line) {
        engine::RunArgs a;
        a.scenario = scenario;
        a.path = path;
        a.precision = precision;
        a.sets = sets;
        a.tolerance = tolerance;
        a.orbits = orbits;
        a.out = out;
        if (!out.empty()) engine::set_command_line(command_line);  // the manifest's record of the call
        engine::RunCommandOptions opt;
        opt.trace_rows = true;
        opt.Theta_steps = Theta_steps;
        opt.progress = [](int, int) {
          if (interrupt_pending()) throw Interrupted{};
        };
        std::optional<engine::RunResult> r;
        try {
          py::gil_scoped_release nogil;
          r = engine::run_command(a, opt);
        } catch (const Interrupted&) {
          throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals set
        }
        const engine::RunOutcome& o = r->outcome;
        py::dict d;
        d["summary"] = r->summary.dump();
        d["trace"] = table_to_python(o.trace, text);
        py::dict Theta;
        for (const auto& [k, v] : o.Theta_snapshots) Theta[py::int_(k)] = v;
        d["Theta"] = Theta;
        d["Theta_dim"] = o.Theta_dim;
        d["Theta_layout"] = o.Theta_layout;
        d["digits"] = o.digits;
        d["digits10"] = o.digits10;
        d["integrator"] = o.integrator.dump();
        return d;
      },
      py::arg("scenario"), py::arg("path"), py::arg("precision"), py::arg("sets"), py::arg("tolerance"),
      py::arg("orbits"), py::arg("out"), py::arg("Theta_steps"), py::arg("text"), py::arg("command_line"),
      "`rcac run` (engine::run_command): summary (JSON text), trace table, Theta snapshots.");
}

/// `rcac sweep`.
void bind_sweep(py::module_& m) {
  m.def(
      "sweep",
      [](const std::string& name, const std::string& path, const std::string& precision, const std::string& tolerance,
         const std::string& step, const std::vector<std::string>& sets, const std::string& out, int jobs) {
        engine::SweepArgs a;
        a.name = name;
        a.path = path;
        a.precision = precision;
        a.tolerance = tolerance;
        a.step = step;
        a.sets = sets;
        a.out = out;
        a.jobs = jobs;
        a.stop_requested = interrupt_pending;
        engine::SweepReport r;
        try {
          py::gil_scoped_release nogil;
          r = engine::sweep_command(a);
        } catch (const engine::SweepStopped&) {
          throw py::error_already_set();
        }
        py::dict d;
        d["name"] = r.name;
        d["path"] = r.path;
        d["precision"] = r.precision;
        d["dir"] = r.dir;
        d["points"] = r.points;
        d["resumed"] = r.resumed;
        d["computed"] = r.computed;
        d["settled"] = r.settled;
        d["diverged"] = r.diverged;
        d["jobs"] = r.jobs;
        d["watched_label"] = r.watched_label;
        d["watched_unit"] = r.watched_unit;
        d["smallest_point"] = r.smallest_point;
        d["smallest"] = r.smallest;
        d["below_threshold"] = r.below_threshold;
        d["below"] = r.below;
        d["wall_time_s"] = r.wall_time_s;
        return d;
      },
      py::arg("name"), py::arg("path"), py::arg("precision"), py::arg("tolerance"), py::arg("step"), py::arg("sets"),
      py::arg("out"), py::arg("jobs"), "`rcac sweep` (engine::sweep_command): the report.");
}

/// Reading a golden directory and `rcac compare`.
void bind_golden_compare(py::module_& m) {
  m.def(
      "read_golden",
      [](const std::string& dir, bool text) {
        const engine::GoldenCase g = engine::read_golden_case(dir);
        py::dict tables;
        for (const auto& [name, t] : g.tables) tables[py::str(name)] = table_to_python(t, text);
        py::dict d;
        d["manifest"] = g.manifest.dump();
        d["golden"] = g.golden;
        d["tables"] = tables;
        return d;
      },
      py::arg("dir"), py::arg("text"),
      "A golden (or run --out) directory as `rcac golden verify` reads it (checksums checked).");

  m.def(
      "compare",
      [](const std::string& reference, const std::string& candidate, const std::string& columns, double rtol,
         double atol, const std::string& plot) {
        engine::CompareArgs a;
        a.reference = reference;
        a.candidate = candidate;
        a.columns = columns;
        a.rtol = rtol;
        a.atol = atol;
        a.plot = plot;
        return compare_report_json(engine::compare_command(a)).dump();
      },
      py::arg("reference"), py::arg("candidate"), py::arg("columns"), py::arg("rtol"), py::arg("atol"),
      py::arg("plot"), "`rcac compare --json`: the report (JSON text).");
}

/// The scenarios (`rcac scenario show|list`) and the precisions.
void bind_scenarios_and_precisions(py::module_& m) {
  m.def(
      "scenario_json",
      [](const std::string& name, const std::vector<std::string>& sets) {
        return scenario_to_json(engine::load_scenario_with_overrides(name, sets)).dump();
      },
      py::arg("name"), py::arg("sets"), "`rcac scenario show NAME --set ...` (JSON text).");

  m.def("scenario_names", &scenario_names, "The built-in scenario names (`rcac scenario list`).");

  m.def(
      "precisions",
      [] {
        py::list l;
        for (const engine::Precision& p : engine::precisions()) {
          py::dict d;
          d["path"] = p.path;
          d["precision"] = p.name;
          d["digits10"] = p.digits10;
          d["eval"] = static_cast<bool>(p.eval);
          d["default"] = p.is_default;
          l.append(d);
        }
        return l;
      },
      "The paths and precisions (engine::precisions()).");
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "rcac._core: the compiled part of the rcac package (use the functions of rcac instead).";
  m.attr("__version__") = RCAC_VERSION;
  register_errors();
  bind_eval(m);
  bind_run(m);
  bind_sweep(m);
  bind_golden_compare(m);
  bind_scenarios_and_precisions(m);
}
