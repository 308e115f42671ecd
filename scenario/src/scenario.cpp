// The common part of a scenario: checks, sample indexing, and the registry of built-in scenarios.
#include "rcac/scenario/scenario.hpp"

#include "rcac/scenario/schema.hpp"
#include "limits.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace rcac {
namespace {

using schema::require;

bool finite(double x) { return std::isfinite(x); }
bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }



bool whole_samples(double t_s, double Ts) {
  const double k = t_s / Ts;
  return std::abs(k - std::round(k)) <= 1e-9 * std::max(1.0, std::abs(k));
}

}  // namespace

int sample_intervals(const Scenario& s) { return sample_index(s, s.duration_s, "duration_s"); }

int sample_index(const Scenario& s, double t_s, const std::string& field) {
  require(finite(t_s), field, "must be finite");
  require(whole_samples(t_s, s.sample_time_s), field, "is not a whole number of samples of sample_time_s");
  const double k = std::round(t_s / s.sample_time_s);
  if (!(k < 1e8)) {
    // Each sample is a row of the trace (~35 values of 25 characters) and a closed-loop step.
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.6g s is %.4g samples of sample_time_s = %g s, more than the limit of 1e8: its trace alone would be about ",
                  t_s, k, s.sample_time_s);
    require(false, field, buf + bytes_text(k * 35 * 25));
  }
  return static_cast<int>(k);
}

void validate(const Scenario& s) {
  // The system's part first: its fields are the ones a user edits most.
  std::visit([&](const auto& part) { validate(s, part); }, s.system);
  schema::check_axis_angle(s.initial_attitude, "initial_attitude");
  require(finite(s.initial_omega_rad_s), "initial_omega_rad_s", "must be finite");
  schema::check_axis_angle(s.command_attitude, "command_attitude");

  require(finite(s.sample_time_s) && s.sample_time_s > 0, "sample_time_s", "must be finite and > 0");
  require(finite(s.duration_s) && s.duration_s > 0, "duration_s", "must be finite and > 0");
  sample_intervals(s);
  double previous_end = -INFINITY;
  for (size_t i = 0; i < s.command_rate.size(); ++i) {
    const RateSegment& seg = s.command_rate[i];
    const std::string f = "command_rate[" + std::to_string(i) + "]";
    require(finite(seg.omega_rad_s), f + ".omega_rad_s", "must be finite");
    require(seg.t_start_s >= 0, f + ".t_start_s", "must be >= 0");
    require(seg.t_end_s > seg.t_start_s, f + ".t_end_s", "must be after t_start_s");
    require(seg.t_start_s >= previous_end, f + ".t_start_s", "segments must be in order and not overlap");
    sample_index(s, seg.t_start_s, f + ".t_start_s");
    sample_index(s, seg.t_end_s, f + ".t_end_s");
    previous_end = seg.t_end_s;
  }
  require(finite(s.a), "a", "must be finite");
  require(s.a.minCoeff() > 0, "a", "a_1, a_2, a_3 must be positive");
  require(s.a(0) != s.a(1) && s.a(0) != s.a(2) && s.a(1) != s.a(2), "a", "a_1, a_2, a_3 must be distinct");
  require(finite(s.omega_divergence_bound_rad_s) && s.omega_divergence_bound_rad_s > 0,
          "omega_divergence_bound_rad_s", "must be finite and > 0");
  require(finite(s.integrator_tolerance) && s.integrator_tolerance >= 0 && s.integrator_tolerance < 1,
          "integrator_tolerance", "must be in [0, 1) (0 = default of the path)");
}

std::vector<std::string> builtin_scenario_names() {
  std::vector<std::string> names;
  for_each_system([&](const auto& tag) {
    for (const std::string& n : builtin_names(tag)) names.push_back(n);
  });
  return names;
}

Scenario builtin_scenario(const std::string& name) {
  std::optional<Scenario> found;
  for_each_system([&](const auto& tag) {
    if (!found) found = builtin(tag, name);
  });
  if (found) return *found;
  std::ostringstream known;
  for (const auto& n : builtin_scenario_names()) known << ' ' << n;
  throw InputError("scenario", "unknown built-in scenario '" + name + "' (known:" + known.str() + ")");
}

std::string to_string(CovarianceUpdate c) {
  switch (c) {
    case CovarianceUpdate::Literal: return "literal";
    case CovarianceUpdate::Symmetric: return "symmetric";
    case CovarianceUpdate::Joseph: return "joseph";
  }
  return "?";
}

}  // namespace rcac
