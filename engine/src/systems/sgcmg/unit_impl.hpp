// System A's unit, the templates: its runs in the reference path at any precision T and its `rcac
// eval` components (plant, performance, rcac_step; docs/CLI.md), shared with the fast path
// (fast.cpp). Included by the one translation unit per precision (engine/src/precisions/*.cpp).
#pragma once

#include "../../run_support.hpp"
#include "unit.hpp"
#include "rcac/common/json.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcac::engine::sgcmg {

/// What row k of a System A Theta.csv holds.
inline constexpr const char* kThetaLayout = "Theta_{k+1}, the RCAC parameters after the update at step k (A-5 order)";

namespace ref = rcac::reference::sgcmg;
using rcac::sgcmg::Variant;

/// The smallest σ_min(B_CMG) over the finite samples and its first time, for the run summary's
/// min_singular_value and min_singular_value_time_s: null, null without one (the thruster plant's
/// σ_min is NaN at every sample).
class MinSingularValue {
 public:
  template <class T> void add(const ref::Sample<T>& s) {
    const double sv = static_cast<double>(s.min_singular_value);
    if (std::isfinite(sv) && !(sv >= value_)) {
      value_ = sv;
      t_s_ = static_cast<double>(s.t_s);
    }
  }
  nlohmann::json report() const {
    const bool none = std::isnan(value_);
    return {{"min_singular_value", none ? nlohmann::json(nullptr) : json_number(value_)},
            {"min_singular_value_time_s", none ? nlohmann::json(nullptr) : json_number(t_s_)}};
  }

 private:
  double value_ = std::numeric_limits<double>::quiet_NaN(), t_s_ = value_;
};

/// The trace layout, the metric series and the summary's σ_min of a run of System A, from either
/// path's samples.
template <class T>
void add_samples(RunOutcome& o, const Scenario& sc, const std::vector<ref::Sample<T>>& samples, const RunRequest& rq) {
  o.trace.columns = ref::trace_column_names(sc.sgcmg());
  add_trace_rows(o, samples, [](const ref::Sample<T>& s, auto&& emit) { ref::trace_channels(s, emit); }, rq.trace);
  MinSingularValue min_sv;
  for (const ref::Sample<T>& s : samples) min_sv.add(s);
  o.system_report = min_sv.report();
}
/// The same for one sample as it is taken (o.trace.columns set first).
template <class T> void add_sample(RunOutcome& o, const ref::Sample<T>& s, const RunRequest& rq) {
  add_trace_row(o, s, [](const ref::Sample<T>& x, auto&& emit) { ref::trace_channels(x, emit); }, rq.trace);
}

template <class T> RunOutcome run_reference(const Scenario& sc, const RunRequest& rq) {
  auto st = loop_settings<ref::RunSettings<T>>(rq);
  st.integrator_tolerance = requested_tolerance<T>(rq, sc, "use a larger one or a higher precision");
  const ref::RunResult<T> r = ref::simulate<T>(sc, st);

  RunOutcome o;
  set_precision<T>(o, "reference");
  add_samples(o, sc, r.samples, rq);
  set_reference_integrator(o, r.integrator);
  const auto& options = sc.sgcmg().options;
  o.rcac_update = "dense/" + to_string(options.covariance_update) + "/" + to_string(options.control_term);
  add_run_end(o, r, ref::make_rcac_config<T>(sc).Theta_dim(), kThetaLayout);
  return o;
}

/// The plant component's state keys for this variant.
inline void check_plant_state(const nlohmann::json& state, bool cmg) {
  const char* expected = cmg ? "R, omega, gimbal_angle" : "R, omega";
  if (!state.is_object()) throw InputError("state", std::string("expected a JSON object with ") + expected);
  const std::vector<std::string> keys = cmg ? std::vector<std::string>{"R", "omega", "gimbal_angle"}
                                             : std::vector<std::string>{"R", "omega"};
  if (const auto unknown = first_unknown_key(state, keys))
    throw InputError("state." + *unknown, "unknown key (expected " + comma_list(keys) +
                                              (cmg ? ")" : "; the thruster plant has no gimbals)"));
}

/// The plant component's response (docs/CLI.md), written from either path's parts of ẋ: Ṙ_B and ω̇,
/// and with CMGs θ̇ and the matrices of (A.9–A.15) (members J, B1, B2, B_cmg in both paths).
template <class Rdot, class OmegaDot, class J>
void put_plant_response(nlohmann::json& out, const Rdot& R_dot, const OmegaDot& omega_dot, const J& J_B) {
  out["R_dot"] = matrix_json(R_dot);
  out["omega_dot"] = vector_json(omega_dot);
  out["J"] = matrix_json(J_B);
}
template <class Rdot, class OmegaDot, class ThetaDot, class Matrices>
void put_cmg_plant_response(nlohmann::json& out, const Rdot& R_dot, const OmegaDot& omega_dot,
                            const ThetaDot& gimbal_angle_dot, const Matrices& m) {
  put_plant_response(out, R_dot, omega_dot, m.J);
  out["gimbal_angle_dot"] = vector_json(gimbal_angle_dot);
  out["B1"] = matrix_json(m.B1);
  out["B2"] = matrix_json(m.B2);
  out["B_cmg"] = matrix_json(m.B_cmg);
}

/// What the plant component is given: the state (R_B, ω, θ) and the held control u.
template <class T> struct PlantRequest {
  Mat3<T> R;
  Vec3<T> omega;
  VecX<T> gimbal_angle;  ///< θ, rad (empty for thrusters)
  VecX<T> u;
};

/// `rcac eval` for System A. plant(request, out) evaluates the plant component in the caller's
/// path (the fast path's rearranged plant, or the reference one); performance and rcac_step are
/// the reference templates at T in both paths (the fast path reuses them at double).
template <class T, class PlantEval> nlohmann::json eval(const nlohmann::json& rq, const Scenario& sc, PlantEval&& plant) {
  using nlohmann::json;
  const std::string component = rq.at("component").get<std::string>();
  const rcac::sgcmg::Parameters& p = sc.sgcmg();
  const bool cmg = p.variant == Variant::Cmg;
  json out;
  if (component == "plant") {
    check_request_keys(rq, {"state", "u"}, component);
    const json& state = require_key(rq, "state", component);
    check_plant_state(state, cmg);
    const int n = control_dim(p);
    PlantRequest<T> pr;
    pr.R = parse_matrix<T>(require_key(state, "R", "plant state", "state."), "state.R", 3, 3);
    pr.omega = parse_vector<T>(require_key(state, "omega", "plant state", "state."), "state.omega", 3);
    if (cmg)
      pr.gimbal_angle = parse_vector<T>(require_key(state, "gimbal_angle", "plant state", "state."), "state.gimbal_angle", n);
    pr.u = parse_vector<T>(require_key(rq, "u", component), "u", n);
    plant(pr, out);
  } else if (component == "performance") {
    check_request_keys(rq, {"R_B", "omega", "R_C", "omega_C"}, component);
    const Mat3<T> R_B = parse_matrix<T>(require_key(rq, "R_B", component), "R_B", 3, 3);
    const Vec3<T> omega = parse_vector<T>(require_key(rq, "omega", component), "omega", 3);
    const Mat3<T> R_C = parse_matrix<T>(require_key(rq, "R_C", component), "R_C", 3, 3);
    const Vec3<T> omega_C = parse_vector<T>(require_key(rq, "omega_C", component), "omega_C", 3);
    const reference::Performance<T> perf = reference::performance(R_B, omega, R_C, omega_C, exact_cast<T>(sc.a));
    out["z"] = vector_json(ref::z_of(perf));
    out["R_tilde"] = matrix_json(perf.R_tilde);
    out["omega_tilde"] = vector_json(perf.omega_tilde);
    out["S"] = vector_json(perf.S);
    out["s"] = number_json(perf.s);
    out["eigenangle_deg"] = number_json(rad_to_deg(reference::eigenangle_rad(perf.R_tilde)));
  } else if (component == "rcac_step") {
    check_request_keys(rq, {"k", "Theta", "P", "phi_prev", "u_prev", "z", "phi"}, component);
    const ref::RcacConfig<T> c = ref::make_rcac_config<T>(sc);
    const int k = parse_step_index(require_key(rq, "k", component), "k");
    const int nt = c.Theta_dim(), np = c.phi_dim();
    const VecX<T> Theta = parse_vector<T>(require_key(rq, "Theta", component), "Theta", nt);
    const MatX<T> P = parse_matrix<T>(require_key(rq, "P", component), "P", nt, nt);
    const VecX<T> phi_prev = parse_vector<T>(require_key(rq, "phi_prev", component), "phi_prev", np);
    const VecX<T> u_prev = parse_vector<T>(require_key(rq, "u_prev", component), "u_prev", c.l_u);
    const VecX<T> z = parse_vector<T>(require_key(rq, "z", component), "z", c.l_z);
    const VecX<T> phi = parse_vector<T>(require_key(rq, "phi", component), "phi", np);
    // The general dense update (any P; the fast path's structured one needs P of its own form).
    const ref::RcacStepResult<T> r = ref::rcac_step(c, k, Theta, P, phi_prev, u_prev, z, phi);
    out["Theta_next"] = vector_json(r.Theta_next);
    out["P_next"] = matrix_json(r.P_next);
    out["u"] = vector_json(r.u);
  } else {  // the dispatch (../dispatch.hpp) sends only the unit's own components
    throw std::logic_error("System A has no eval component \"" + component + "\"");
  }
  return out;
}

/// The plant component in the reference path: the closed loop's own right-hand side, so that eval
/// and run agree bit for bit.
template <class T> nlohmann::json eval_reference(const nlohmann::json& rq, const Scenario& sc) {
  return eval<T>(rq, sc, [&](const PlantRequest<T>& pr, nlohmann::json& out) {
    const ref::Plant<T> plant = ref::make_plant<T>(sc.sgcmg());
    const VecX<T> xdot = plant.rhs(ref::pack_state<T>(pr.R, pr.omega, pr.gimbal_angle), pr.u);
    if (plant.variant == Variant::Cmg)
      put_cmg_plant_response(out, ref::state_R(xdot), ref::state_omega(xdot), ref::state_gimbal_angle(xdot),
                             ref::cmg_matrices(plant.cmg, pr.gimbal_angle, pr.omega));
    else
      put_plant_response(out, ref::state_R(xdot), ref::state_omega(xdot), plant.thrusters.J_B);
  });
}

RunOutcome run_fast(const Scenario& sc, const RunRequest& rq);
nlohmann::json eval_fast(const nlohmann::json& rq, const Scenario& sc);

}  // namespace rcac::engine::sgcmg

namespace rcac::engine {
template <class T>
RunOutcome Unit<rcac::sgcmg::Parameters>::run_reference(const Scenario& sc, const RunRequest& rq) {
  return sgcmg::run_reference<T>(sc, rq);
}
template <class T>
nlohmann::json Unit<rcac::sgcmg::Parameters>::eval_reference(const std::string&, const nlohmann::json& rq, const Scenario& sc) {
  return sgcmg::eval_reference<T>(rq, sc);
}
}  // namespace rcac::engine
