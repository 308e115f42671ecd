// System B's part of a scenario: schema table, checks, built-in scenarios, epoch.
#include "rcac/scenario/systems/magnetic.hpp"

#include "rcac/common/calendar.hpp"
#include "rcac/scenario/scenario.hpp"
#include "../limits.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace rcac::magnetic {
namespace {

using schema::Field;
using schema::require;
using json = nlohmann::json;
using Path = const std::string&;

bool finite(double x) { return std::isfinite(x); }
std::string shortest(double x) { return json(x).dump(); }  // nlohmann writes the shortest round-trip form

/// Reads `n` decimal digits at text[pos] (InputError otherwise) and advances pos.
int digits(const std::string& text, size_t& pos, int n, const std::string& field, const char* what) {
  int v = 0;
  for (int i = 0; i < n; ++i, ++pos) {
    if (pos >= text.size() || !std::isdigit(static_cast<unsigned char>(text[pos])))
      schema::fail(field, "\"" + text + "\" is not a UTC time YYYY-MM-DDTHH:MM:SS[.fff][Z] (bad " + what + ")");
    v = 10 * v + (text[pos] - '0');
  }
  return v;
}
void expect(const std::string& text, size_t& pos, char c, const std::string& field) {
  if (pos >= text.size() || text[pos] != c)
    schema::fail(field, "\"" + text + "\" is not a UTC time YYYY-MM-DDTHH:MM:SS[.fff][Z] (expected '" +
                            std::string(1, c) + "' at position " + std::to_string(pos + 1) + ")");
  ++pos;
}

}  // namespace

Epoch parse_epoch_utc(const std::string& text, const std::string& field) {
  size_t pos = 0;
  const int Y = digits(text, pos, 4, field, "year");
  expect(text, pos, '-', field);
  const int M = digits(text, pos, 2, field, "month");
  expect(text, pos, '-', field);
  const int D = digits(text, pos, 2, field, "day");
  expect(text, pos, 'T', field);
  const int h = digits(text, pos, 2, field, "hour");
  expect(text, pos, ':', field);
  const int m = digits(text, pos, 2, field, "minute");
  expect(text, pos, ':', field);
  const int s = digits(text, pos, 2, field, "second");
  std::string fraction;
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) fraction += text[pos++];
    require(!fraction.empty(), field, "\"" + text + "\": a decimal point needs digits after it");
  }
  if (pos < text.size() && text[pos] == 'Z') ++pos;
  require(pos == text.size(), field, "\"" + text + "\" has trailing characters (expected YYYY-MM-DDTHH:MM:SS[.fff][Z])");
  require(M >= 1 && M <= 12, field, "\"" + text + "\": month must be 01..12");
  const long long jdn = calendar::jdn_of_date(Y, M, D);
  // A day that does not exist (e.g. 02-30) maps to another date; refuse it.
  require(D >= 1 && calendar::jdn_of_date(Y, M, 1) + D - 1 == jdn &&
              (M == 12 ? calendar::jdn_of_date(Y + 1, 1, 1) : calendar::jdn_of_date(Y, M + 1, 1)) > jdn,
          field, "\"" + text + "\": no such day in that month");
  require(h <= 23 && m <= 59 && s <= 59, field,
          "\"" + text + "\": hour must be 00..23, minute and second 00..59 (leap seconds are not supported)");
  Epoch e;
  e.julian_day_number = jdn;
  e.year = Y;
  e.seconds_of_day = std::to_string(3600 * h + 60 * m + s) + (fraction.empty() ? "" : "." + fraction);
  return e;
}

double decimal_year_after(const Epoch& e, double t_s) {
  const double days = std::stod(e.seconds_of_day) / 86400.0 + t_s / 86400.0;
  const double whole = std::floor(days);
  const long long J = e.julian_day_number + static_cast<long long>(whole);
  const long long Y = calendar::gregorian_year_of_jdn(J);
  return static_cast<double>(Y) +
         (static_cast<double>(J - calendar::jdn_of_january_1(Y)) + (days - whole)) /
             static_cast<double>(calendar::days_in_year(Y));
}

Epoch epoch_of(const Parameters& p) { return parse_epoch_utc(p.epoch_utc, "epoch_utc"); }

const std::vector<Field<Parameters>>& fields(const Parameters&) {
  using P = Parameters;
  auto number_field = [](const char* key, double P::*member) {
    return Field<P>{key, [member](const json& v, Path p, P& s) { s.*member = schema::number(v, p); },
                    [member](const P& s) { return json(s.*member); }};
  };
  auto int_field = [](const char* key, int P::*member) {
    return Field<P>{key, [member](const json& v, Path p, P& s) { s.*member = schema::int_value(v, p); },
                    [member](const P& s) { return json(s.*member); }};
  };
  auto bool_field = [](const char* key, bool P::*member) {
    return Field<P>{key, [member](const json& v, Path p, P& s) { s.*member = schema::bool_value(v, p); },
                    [member](const P& s) { return json(s.*member); }};
  };
  // An enum read by name from its listed values and written by to_string.
  auto enum_field = [](const char* key, auto P::*member, auto... values) {
    return Field<P>{key, [member, values...](const json& v, Path p, P& s) { s.*member = schema::enum_value(v, p, {values...}); },
                    [member](const P& s) { return json(to_string(s.*member)); }};
  };
  static const std::vector<Field<P>> f = {
      {"J_kgm2", [](const json& v, Path p, P& s) { s.J_kgm2 = schema::mat3(v, p); },
       [](const P& s) { return schema::matrix_json(s.J_kgm2); }},
      number_field("inclination_deg", &P::inclination_deg),
      number_field("raan_deg", &P::raan_deg),
      number_field("argument_of_perigee_deg", &P::argument_of_perigee_deg),
      number_field("mean_anomaly_at_epoch_deg", &P::mean_anomaly_at_epoch_deg),
      number_field("orbit_period_s", &P::orbit_period_s),
      {"epoch_utc", [](const json& v, Path p, P& s) { s.epoch_utc = schema::string_value(v, p); },
       [](const P& s) { return json(s.epoch_utc); }},
      number_field("field_noise_std_nT", &P::field_noise_std_nT),
      {"dipole_limit_Am2",
       [](const json& v, Path p, P& s) {
         if (v.is_null()) s.dipole_limit_Am2.reset();
         else s.dipole_limit_Am2 = schema::number(v, p);
       },
       [](const P& s) { return s.dipole_limit_Am2 ? json(*s.dipole_limit_Am2) : json(nullptr); }},
      enum_field("dipole_clip", &P::dipole_clip, DipoleClip::PerCoil, DipoleClip::ScaleVector),
      enum_field("actuation_hold", &P::actuation_hold, ActuationHold::Dipole, ActuationHold::Torque),
      enum_field("controller", &P::controller, Controller::None, Controller::Pd, Controller::RcacAveraged,
                 Controller::RcacDecentralized),
      number_field("pd_k_S_Nm", &P::pd_k_S_Nm),
      number_field("pd_k_omega_Nms", &P::pd_k_omega_Nms),
      int_field("n_c", &P::n_c),
      number_field("P0", &P::P0),
      number_field("R_U", &P::R_U),
      number_field("epsilon", &P::epsilon),
      number_field("alpha", &P::alpha),
      bool_field("alpha_in_decentralized", &P::alpha_in_decentralized),
      int_field("q_g", &P::q_g),
      enum_field("rls_normalization", &P::rls_normalization, RlsNormalization::UnitTerm, RlsNormalization::Printed),
      number_field("averaging_window_s", &P::averaging_window_s),
      number_field("averaging_step_s", &P::averaging_step_s),
      enum_field("retrospective_fit", &P::retrospective_fit, RetrospectiveFit::Newest, RetrospectiveFit::RefitAll),
      int_field("horizon_samples", &P::horizon_samples),
      number_field("settling_bound_deg", &P::settling_bound_deg),
  };
  return f;
}

void validate(const Scenario& s, const Parameters& p) {
  schema::check_inertia(p.J_kgm2, "J_kgm2");
  for (const auto& [value, key] : {std::pair{p.inclination_deg, "inclination_deg"}, {p.raan_deg, "raan_deg"},
                                   {p.argument_of_perigee_deg, "argument_of_perigee_deg"},
                                   {p.mean_anomaly_at_epoch_deg, "mean_anomaly_at_epoch_deg"}})
    require(finite(value), key, "must be finite");
  require(p.inclination_deg >= 0 && p.inclination_deg <= 180, "inclination_deg", "must be in [0, 180]");
  // Below ~88 min the orbit would be inside the Earth (a < 6378 km); refuse it rather than
  // evaluate the field underground.
  // Above ~10 days the orbit leaves the Earth's neighbourhood (a > 1.7e6 km, beyond the Moon), where
  // neither the field model nor the two-body orbit means anything; an absurd period would
  // overflow the orbit's radius.
  require(finite(p.orbit_period_s) && p.orbit_period_s >= 5060 && p.orbit_period_s <= 864000, "orbit_period_s",
          "must be finite, >= 5060 s (a shorter circular orbit lies below the Earth's surface) and <= 864000 s "
          "(10 days: a longer one is beyond the Moon)");
  const Epoch e = parse_epoch_utc(p.epoch_utc, "epoch_utc");
  const double y0 = decimal_year_after(e, 0), y1 = decimal_year_after(e, s.duration_s);
  char range[96];
  std::snprintf(range, sizeof range, " (the run spans decimal years %.6f to %.6f)", y0, y1);
  require(y0 >= 1900 && y1 <= 2030, "epoch_utc",
          std::string("the run must lie within the IGRF-14 model's 1900.0 to 2030.0") + range);
  require(finite(p.field_noise_std_nT) && p.field_noise_std_nT >= 0, "field_noise_std_nT", "must be finite and >= 0");
  // The torque-held reading re-allocates with the true field between samples: a noisy measurement
  // at the samples would make it neither reading.
  require(p.actuation_hold == ActuationHold::Dipole || p.field_noise_std_nT == 0, "field_noise_std_nT",
          "must be 0 with actuation_hold \"torque\" (that reading allocates with the true field)");
  if (p.dipole_limit_Am2)
    require(finite(*p.dipole_limit_Am2) && *p.dipole_limit_Am2 > 0, "dipole_limit_Am2",
            "must be null (no saturation) or finite and > 0");
  require(finite(p.pd_k_S_Nm) && p.pd_k_S_Nm >= 0, "pd_k_S_Nm", "must be finite and >= 0");
  require(finite(p.pd_k_omega_Nms) && p.pd_k_omega_Nms >= 0, "pd_k_omega_Nms", "must be finite and >= 0");
  {
    // Averaged: one RLS over φ of n_c (3 + 6); decentralized: three over φ of n_c (1 + 2) (B.30).
    const bool averaged = p.controller != Controller::RcacDecentralized;
    require(p.n_c >= 1 && p.n_c <= 50, "n_c",
            scenario_limits::n_c_refusal(p.n_c, 50, averaged ? 3 : 1, averaged ? 6 : 2, averaged ? 1 : 3, 1));
  }
  require(finite(p.P0) && p.P0 > 0, "P0", "must be finite and > 0");
  require(finite(p.R_U) && p.R_U > 0, "R_U", "must be finite and > 0 (the retrospective problem needs it)");
  require(finite(p.epsilon) && p.epsilon > 0, "epsilon", "must be finite and > 0");
  require(finite(p.alpha) && p.alpha > 0, "alpha", "must be finite and > 0");
  require(p.q_g >= 1 && p.q_g <= 10, "q_g", "must be an integer in [1, 10]");
  require(finite(p.averaging_step_s) && p.averaging_step_s > 0, "averaging_step_s", "must be finite and > 0");
  require(finite(p.averaging_window_s) && p.averaging_window_s >= p.averaging_step_s && p.averaging_window_s <= 1e7,
          "averaging_window_s", "must be finite, at least averaging_step_s and at most 1e7 s");
  // refit_all solves a (horizon + n_c(l_u + l_z)) x n_c(l_u + l_z) least-squares problem per sample.
  require(p.horizon_samples >= 0 && p.horizon_samples <= 5000, "horizon_samples",
          "must be an integer in [0, 5000] (0: one orbit of samples)");
  require(finite(p.settling_bound_deg) && p.settling_bound_deg > 0 && p.settling_bound_deg < 180, "settling_bound_deg",
          "must be finite and in (0, 180) deg");
}

int horizon_of(const Parameters& p, double sample_time_s) {
  return p.horizon_samples > 0 ? p.horizon_samples : std::max(1, static_cast<int>(std::floor(p.orbit_period_s / sample_time_s)));
}

namespace {
// The paper's scenarios (section VI): manoeuvre × inertia × controller.
const char* const kManoeuvres[] = {"M2R", "M2S"};
const char* const kInertias[] = {"sphere", "cylinder", "arbitrary"};
const char* const kMethods[] = {"averaged", "decentralized"};
Eigen::Matrix3d inertia_named(const std::string& n) {
  if (n == "sphere") return Eigen::Vector3d(10, 10, 10).asDiagonal();
  if (n == "cylinder") return Eigen::Vector3d(10, 10, 5).asDiagonal();
  return Parameters{}.J_kgm2;  // arbitrary
}
}  // namespace

std::vector<std::string> builtin_names(const Parameters&) {
  std::vector<std::string> names = {"orbit-uncontrolled", "orbit-pd"};
  for (const char* m : kManoeuvres)
    for (const char* i : kInertias)
      for (const char* c : kMethods) names.push_back(std::string(m) + "-" + i + "-" + c);
  return names;
}

std::optional<Scenario> builtin(const Parameters&, const std::string& name) {
  Scenario s;
  s.name = name;
  Parameters p;
  // The paper's motion-to-rest initial condition and target (section VI), arbitrary inertia.
  s.initial_attitude = {Eigen::Vector3d(-0.03, -0.9, 0.03), 90};
  s.initial_omega_rad_s = Eigen::Vector3d(0, -0.001, 0);
  s.command_attitude = {Eigen::Vector3d(1, 1, -1), 96};
  s.sample_time_s = 10;
  s.duration_s = 5620;  // 562 intervals of h = 10 s: one orbit of 5615 s, rounded up to a sample
  if (name == "orbit-uncontrolled") {
    s.description = "System B uncontrolled: the M2R initial state tumbling freely for one orbit (d = 0).";
  } else if (name == "orbit-pd") {
    s.description = "System B, PD test controller (not the paper's) through the dipole allocation, M2R, 3 orbits.";
    p.controller = Controller::Pd;
    s.duration_s = 3 * 5620;
  } else {
    bool found = false;
    for (const char* m : kManoeuvres)
      for (const char* i : kInertias)
        for (const char* c : kMethods)
          if (name == std::string(m) + "-" + i + "-" + c) {
            found = true;
            const bool spin = std::string(m) == "M2S";
            p.J_kgm2 = inertia_named(i);
            p.controller = std::string(c) == "averaged" ? Controller::RcacAveraged : Controller::RcacDecentralized;
            s.duration_s = 56150;  // 10 orbits: 5615 samples of 10 s
            if (spin)  // ω_d = 0.001 [0, −1, 0] rad/s from t = 0 (R_d from Poisson's equation, exactly)
              s.command_rate = {RateSegment{0, 1e7, Eigen::Vector3d(0, -0.001, 0)}};
            s.description = std::string("System B (B, VI): ") + (spin ? "motion-to-spin" : "motion-to-rest") + ", " + i +
                            " inertia, " + c + " RCAC, published tuning (Table 2), 10 orbits.";
          }
    if (!found) return std::nullopt;
  }
  s.system = p;
  return s;
}

json noise_json(const Parameters& p) {
  return {{"field_noise_std_nT", p.field_noise_std_nT},
          {"samples", "in the trace: b_meas_i_nT - b_i_nT (3 normals per sample, axes in order)"}};
}

json errata_json(const Scenario& s, const Parameters& p, const std::string& integrator_tolerance) {
  return {
      {"frames", "fixed: inertial = Earth's equator and rotation axis; Earth-fixed = inertial rotated by the "
                 "Earth rotation angle only (no precession, nutation, polar motion); UT1 = UTC "
                 "(docs/ERRATA.md, System B frames)"},
      {"epoch_utc", p.epoch_utc},
      {"field", "IGRF-14, degree 13, coefficients interpolated at the epoch and held for the run "
                "(secular variation over the run neglected)"},
      {"allocation", p.actuation_hold == ActuationHold::Dipole
                         ? "actuation_hold = dipole: d = b_meas^x u / (b_meas^T b_meas) (B.53) at the sample, held; "
                           "applied torque d x b(t) with the true field along the interval"
                         : "actuation_hold = torque: u_k held and re-allocated to the true field at every instant, "
                           "torque B_SC(t) u_k (B.54 read in continuous time)"},
      {"controller", to_string(p.controller) +
                         (p.controller == Controller::Pd ? " (test controller u = -k_S S - k_omega omega_tilde, not the paper's)" : "")},
      {"dipole_saturation", p.dipole_limit_Am2 ? "limit " + shortest(*p.dipole_limit_Am2) + " A m^2 per coil, " +
                                                     to_string(p.dipole_clip)
                                               : std::string("none")},
      {"run", "duration_s = " + shortest(s.duration_s) + ", integrator tolerance " + integrator_tolerance},
      {"B-1", "rls_normalization = " + to_string(p.rls_normalization) + (is_rcac(p.controller) ? "" : " (not used)")},
      {"B-2", "q_g = " + std::to_string(p.q_g) + (is_rcac(p.controller) ? "" : " (not used)")},
      {"B-3", p.retrospective_fit == RetrospectiveFit::Newest
                  ? std::string("retrospective_fit = newest: the newest retrospective control is fitted each step by RLS")
                  : "retrospective_fit = refit_all: the last " + std::to_string(horizon_of(p, s.sample_time_s)) +
                        " retrospective controls, recomputed with the current H, fitted by batch least squares"},
      {"B-4", "R_U = " + shortest(p.R_U) + " I, epsilon = " + shortest(p.epsilon) + ", alpha = " + shortest(p.alpha) +
                  (p.alpha_in_decentralized ? ", alpha also in (B.67) (alpha_in_decentralized)" : ", (B.67) without alpha as printed")},
      {"B-5", "averaging window " + shortest(p.averaging_window_s) + " s, step " + shortest(p.averaging_step_s) + " s (trapezoid)"},
      {"B-7", "fixed: R_a of (B.38) block diagonal 9 x 9"},
      {"retrospective", "fixed: (B.20) read with H before U_hat, (B.21) without the stray Z(k) factor; per-step problem "
                        "solved by QR of [R_Z^1/2 H; R_U^1/2]; H of the current sample"},
  };
}

std::string to_string(Controller c) {
  switch (c) {
    case Controller::None: return "none";
    case Controller::Pd: return "pd";
    case Controller::RcacAveraged: return "rcac_averaged";
    case Controller::RcacDecentralized: return "rcac_decentralized";
  }
  return "?";
}
std::string to_string(RetrospectiveFit f) {
  switch (f) {
    case RetrospectiveFit::Newest: return "newest";
    case RetrospectiveFit::RefitAll: return "refit_all";
  }
  return "?";
}
std::string to_string(RlsNormalization n) {
  switch (n) {
    case RlsNormalization::UnitTerm: return "unit_term";
    case RlsNormalization::Printed: return "printed";
  }
  return "?";
}
std::string to_string(ActuationHold h) {
  switch (h) {
    case ActuationHold::Dipole: return "dipole";
    case ActuationHold::Torque: return "torque";
  }
  return "?";
}
std::string to_string(DipoleClip c) {
  switch (c) {
    case DipoleClip::PerCoil: return "per_coil";
    case DipoleClip::ScaleVector: return "scale_vector";
  }
  return "?";
}

}  // namespace rcac::magnetic
