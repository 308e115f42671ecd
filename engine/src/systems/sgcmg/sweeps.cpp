// System A's sweeps of section VI (docs/SWEEPS.md): the grids and their default steps (A-12: the
// paper publishes none).
#include "unit.hpp"

#include "../../shortest_decimal.hpp"

#include <cmath>
#include <string>

namespace rcac::engine {
namespace {

struct Axis {
  const char* label;
  const char* json;
};
const Axis kAxes[] = {{"111", "[1,1,1]"}, {"e1", "[1,0,0]"}, {"e2", "[0,1,0]"}, {"e3", "[0,0,1]"}};

/// lo, lo + step, …, hi (as multiples of step, so no rounding accumulates); hi is included when the
/// range is a whole number of steps.
std::vector<double> range(double lo, double hi, double step) {
  const long n = static_cast<long>(std::floor((hi - lo) / step * (1 + 1e-12))) + 1;
  std::vector<double> v;
  for (long i = 0; i < n; ++i) v.push_back(lo + static_cast<double>(i) * step);
  return v;
}

/// The definition's name and step, the step checked, and about span/step points checked against kMaxSweepPoints.
SweepDefinition start(const std::string& name, double step, double span) {
  if (!(std::isfinite(step) && step > 0)) throw InputError("step", "must be a finite number > 0, got " + shortest_decimal(step));
  if (span / step + 1 > static_cast<double>(kMaxSweepPoints) / 4)
    throw InputError("step", shortest_decimal(step) + " gives more than " + std::to_string(kMaxSweepPoints) +
                                 " points; a sweep that large needs its own grid file");
  SweepDefinition d;
  d.name = name;
  d.step = step;
  d.base_scenario = name;
  // σ_min(B_CMG) over the run and its first time (the unit's summary keys), watched: how near a
  // point comes to a singularity of the CMG array.
  d.own_metrics = {"min_singular_value", "min_singular_value_time_s"};
  d.watched_label = "min sv";
  d.watched_unit = "N m s/rad";
  return d;
}

/// angle-sweep: the command attitude φ_C about each of four axes; misalignment: the CMG
/// misalignment angle about the same axes.
SweepDefinition axis_angle_grid(const std::string& name, double step) {
  const bool angle = name == "angle-sweep";
  const double lo = angle ? -180 : -40, hi = angle ? 180 : 25;
  SweepDefinition d = start(name, step, hi - lo);
  d.step_meaning = angle ? "command angle phi_C step, deg" : "misalignment angle step, deg";
  const std::string key = angle ? "command_attitude" : "misalignment";
  d.param_columns = {"axis", angle ? "command_angle_deg" : "misalignment_angle_deg"};
  for (const Axis& ax : kAxes)
    for (double a : range(lo, hi, step))
      d.points.push_back({{{"axis", ax.label}, {d.param_columns[1], shortest_decimal(a)}},
                          {key + ".axis=" + ax.json, key + ".angle_deg=" + shortest_decimal(a)}});
  return d;
}

SweepDefinition rotated_inertia(double step) {
  SweepDefinition d = start("rotated-inertia", step, 360);
  d.step_meaning = "inertia rotation angle step about [1 1 1], deg";
  d.param_columns = {"inertia_rotation_deg"};
  for (double a : range(-180, 180, step))
    d.points.push_back({{{"inertia_rotation_deg", shortest_decimal(a)}}, {"inertia_rotation.angle_deg=" + shortest_decimal(a)}});
  return d;
}

/// The principal moments λ₁ ∈ {8, 10, 20, 30}, λ₂ ∈ [λ₁/2, λ₁], λ₃ ≤ λ₂ with λ₃ > 0 and λ₂ + λ₃ ≥ λ₁.
SweepDefinition principal_moment_grid(const std::string& name, double step) {
  SweepDefinition d = start(name, step, 30.0 * 30.0 / step);
  d.step_meaning = "principal-moment grid spacing, kg m^2 (lambda2 from lambda1/2 up, lambda3 from lambda2 down)";
  d.param_columns = {"lambda1_kgm2", "lambda2_kgm2", "lambda3_kgm2"};
  const double tiny = 1e-9 * step;
  for (double l1 : {8.0, 10.0, 20.0, 30.0})
    for (double l2 : range(l1 / 2, l1, step))
      for (long i = 0;; ++i) {
        const double l3 = l2 - static_cast<double>(i) * step;
        if (l3 <= tiny || l2 + l3 < l1 - tiny) break;  // λ₃ > 0, λ₂ + λ₃ ≥ λ₁
        const std::string J = "[[" + shortest_decimal(l1) + ",0,0],[0," + shortest_decimal(l2) + ",0],[0,0," + shortest_decimal(l3) + "]]";
        d.points.push_back({{{"lambda1_kgm2", shortest_decimal(l1)}, {"lambda2_kgm2", shortest_decimal(l2)}, {"lambda3_kgm2", shortest_decimal(l3)}},
                            {"J_B_kgm2=" + J}});
      }
  return d;
}

}  // namespace

const std::vector<Sweep>& Unit<rcac::sgcmg::Parameters>::sweeps() {
  static const std::vector<Sweep> list = {
      {"angle-sweep", 1.0, [](double step) { return axis_angle_grid("angle-sweep", step); },
       "phi_C = -180..180 deg about [1 1 1], e1, e2, e3", "deg"},
      {"inertia-grid", 1.0, [](double step) { return principal_moment_grid("inertia-grid", step); },
       "lambda1 in {8, 10, 20, 30}, lambda2 in [lambda1/2, lambda1], lambda3 <= lambda2, lambda2 + lambda3 >= lambda1",
       "kg m^2"},
      {"rotated-inertia", 5.0, rotated_inertia, "the inertia rotated -180..180 deg about [1 1 1], 300 s each", "deg"},
      {"passthrough", 1.0,
       [](double step) {
         SweepDefinition d = principal_moment_grid("passthrough", step);
         d.report_below = 0.1;  // the runs that pass near a singularity of B_CMG
         return d;
       },
       "the inertia grid without noise, reporting every run with min sv(B_CMG) < 0.1 and the smallest", "kg m^2"},
      {"misalignment", 1.0, [](double step) { return axis_angle_grid("misalignment", step); },
       "CMG misalignment -40..25 deg about [1 1 1], e1, e2, e3", "deg"},
  };
  return list;
}

}  // namespace rcac::engine
