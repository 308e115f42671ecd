// System B's unit, the templates: its runs in the reference path at any precision T, and its `rcac
// eval` components (docs/CLI.md): magnetic_plant here, the ones that need no scenario in
// field_components.hpp. Included by the one translation unit per precision (engine/src/precisions/*.cpp).
#pragma once

#include "../../run_support.hpp"
#include "field_components.hpp"
#include "unit.hpp"
#include "rcac/common/json.hpp"
#include "rcac/common/metrics.hpp"
#include "rcac/reference/systems/magnetic/system.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace rcac::engine::magnetic {

namespace ref = rcac::reference::magnetic;

/// Per orbit of the scenario's period (the last one possibly partial): φ_eig at its last sample and
/// its largest value over it, the largest |ω̃| and the largest coil dipole |d_i| over it; then the
/// settling time to settling_bound_deg (rcac::settling_time_s over o's series, as the summary's at
/// 3°), in seconds and orbits (null if it never settles or the run diverged).
template <class T>
nlohmann::json orbit_report(const Scenario& sc, const std::vector<ref::Sample<T>>& samples, const RunOutcome& o) {
  nlohmann::json rows = nlohmann::json::array();
  const double period = sc.magnetic().orbit_period_s;
  size_t i = 0;
  for (int n = 1; i < samples.size(); ++n) {
    double max_w = 0, max_d = 0, max_phi = 0, t_end = 0, phi_end = 0;
    bool any = false;
    for (; i < samples.size() && static_cast<double>(samples[i].t_s) <= n * period; ++i, any = true) {
      max_w = std::max(max_w, static_cast<double>(samples[i].omega_tilde_norm_rad_s));
      max_phi = std::max(max_phi, static_cast<double>(samples[i].phi_eig_deg));
      for (int c = 0; c < 3; ++c) max_d = std::max(max_d, std::abs(static_cast<double>(samples[i].dipole_Am2(c))));
      t_end = static_cast<double>(samples[i].t_s);
      phi_end = static_cast<double>(samples[i].phi_eig_deg);
    }
    if (any)
      rows.push_back({{"orbit", n},
                      {"t_end_s", rcac::json_number(t_end)},
                      {"phi_eig_deg_at_end", rcac::json_number(phi_end)},
                      {"max_phi_eig_deg", rcac::json_number(max_phi)},
                      {"max_omega_tilde_rad_s", rcac::json_number(max_w)},
                      {"max_dipole_Am2", rcac::json_number(max_d)}});
  }
  const double bound = sc.magnetic().settling_bound_deg;
  const std::optional<double> ts = o.diverged ? std::nullopt : rcac::settling_time_s(o.t_s, o.phi_eig_deg, bound);
  nlohmann::json settling = {{"bound_deg", bound}, {"time_s", nullptr}, {"orbits", nullptr}};
  if (ts) settling["time_s"] = *ts, settling["orbits"] = *ts / period;
  return {{"per_orbit", rows}, {"settling", settling}};
}

/// The trace layout and metric series of a run of System B, from either path's result, its Θ
/// snapshots and its per-orbit report.
template <class T>
void add_run(RunOutcome& o, const Scenario& sc, const LoopRun<ref::Sample<T>, VecX<T>>& result, const RunRequest& rq) {
  o.trace.columns = ref::trace_column_names(sc.magnetic());
  add_trace_rows(o, result.samples, [](const ref::Sample<T>& s, auto&& emit) { ref::trace_channels(s, emit); }, rq.trace);
  add_run_end(o, result, ref::rcac_block_layout(sc.magnetic().controller).Theta_dim(sc.magnetic().n_c),
              "vec Theta after the update at sample k, the parameters that computed u_k (B.28), column-major; "
              "decentralized: Theta_1, Theta_2, Theta_3 concatenated");
  o.system_report = orbit_report(sc, result.samples, o);  // (after o.diverged: no settling time if diverged)
}

/// What the controller line of the summary says.
inline std::string controller_text(const rcac::magnetic::Parameters& p) {
  if (!rcac::magnetic::is_rcac(p.controller)) return "no RCAC (System B, controller " + rcac::magnetic::to_string(p.controller) + ")";
  const std::string fit = p.retrospective_fit == rcac::magnetic::RetrospectiveFit::Newest
                              ? "rls-" + rcac::magnetic::to_string(p.rls_normalization)
                              : std::string("refit_all-batch-qr");
  return rcac::magnetic::to_string(p.controller) + "/retrospective-qr/" + fit + "/q_g=" + std::to_string(p.q_g);
}

template <class T> RunOutcome run_reference(const Scenario& sc, const RunRequest& rq) {
  const T tol = requested_tolerance<T>(rq, sc, "use a larger one or a higher precision");
  const ref::RunResult<T> r = ref::simulate<T>(sc, tol, loop_settings<LoopSettings>(rq));

  RunOutcome o;
  set_precision<T>(o, "reference");
  add_run(o, sc, r, rq);
  set_reference_integrator(o, r.integrator);
  o.integrator["environment"] = ref::Environment<T>::method();
  o.rcac_update = controller_text(sc.magnetic());
  return o;
}

/// The magnetic_plant request: time, state and held dipole.
template <class T> struct PlantRequest {
  T t_s;
  Mat3<T> R;
  Vec3<T> omega;
  Vec3<T> dipole_Am2;
};

template <class T> PlantRequest<T> parse_plant_request(const nlohmann::json& rq) {
  const std::string c = "magnetic_plant";
  check_request_keys(rq, {"t_s", "state", "dipole_Am2"}, c);
  PlantRequest<T> pr;
  pr.t_s = parse_number<T>(require_key(rq, "t_s", c), "t_s");
  const nlohmann::json& state = require_key(rq, "state", c);
  magnetic_field::check_object_keys(state, "state", {"R", "omega"});
  pr.R = parse_matrix<T>(require_key(state, "R", "magnetic_plant state", "state."), "state.R", 3, 3);
  pr.omega = parse_vector<T>(require_key(state, "omega", "magnetic_plant state", "state."), "state.omega", 3);
  pr.dipole_Am2 = parse_vector<T>(require_key(rq, "dipole_Am2", c), "dipole_Am2", 3);
  return pr;
}

/// The response: ẋ of the loop's own right-hand side (so eval and run agree bit for bit), the
/// body-frame field and the applied torque, and where the spacecraft is.
template <class T, class Env> nlohmann::json plant_response(const ref::Plant<T, Env>& plant, const PlantRequest<T>& pr) {
  VecX<T> x = ref::pack_state<VecX<T>>(pr.R, pr.omega), xdot;
  plant.rhs(pr.t_s, x, pr.dipole_Am2, xdot);
  const Vec3<T> b_nT = plant.body_field_nT(pr.t_s, pr.R);
  const auto o = plant.environment().at(pr.t_s);
  nlohmann::json out;
  out["R_dot"] = matrix_json(Mat3<T>(ref::state_R(xdot)));
  out["omega_dot"] = vector_json(Vec3<T>(ref::state_omega(xdot)));
  out["b_nT"] = vector_json(b_nT);
  out["torque_Nm"] = vector_json(ref::magnetic_torque<T>(pr.dipole_Am2, Vec3<T>(b_nT * ref::tesla_per_nT<T>())));
  out["B_inertial_nT"] = vector_json(o.B_I_nT);
  out["position_inertial_m"] = vector_json(o.r_I_m);
  out["era_rad"] = number_json(o.era_rad);
  out["J"] = matrix_json(plant.J());
  return out;
}

/// `rcac eval` for a scenario of System B; make_environment() gives the path's environment.
template <class T, class MakeEnv> nlohmann::json eval(const nlohmann::json& rq, const Scenario& sc, MakeEnv&& make_environment) {
  const std::string component = rq.at("component").get<std::string>();
  if (component == "magnetic_plant") {
    const PlantRequest<T> pr = parse_plant_request<T>(rq);
    const ref::Plant<T, decltype(make_environment())> plant(exact_cast<T>(sc.magnetic().J_kgm2), make_environment());
    return plant_response<T>(plant, pr);
  }
  throw std::logic_error("System B has no eval component \"" + component + "\" that needs a scenario");  // see ../dispatch.hpp
}

template <class T> nlohmann::json eval_reference(const nlohmann::json& rq, const Scenario& sc) {
  validate(sc);
  return eval<T>(rq, sc, [&] { return ref::Environment<T>(sc.magnetic()); });
}

RunOutcome run_fast(const Scenario& sc, const RunRequest& rq);
nlohmann::json eval_fast(const nlohmann::json& rq, const Scenario& sc);

}  // namespace rcac::engine::magnetic

namespace rcac::engine {
template <class T>
RunOutcome Unit<rcac::magnetic::Parameters>::run_reference(const Scenario& sc, const RunRequest& rq) {
  return magnetic::run_reference<T>(sc, rq);
}
template <class T>
nlohmann::json Unit<rcac::magnetic::Parameters>::eval_reference(const std::string& component, const nlohmann::json& rq,
                                                                const Scenario& sc) {
  if (magnetic_field::is_component(component)) return magnetic_field::eval_reference<T>(rq);
  return magnetic::eval_reference<T>(rq, sc);
}
}  // namespace rcac::engine
