// The reference path behind engine.hpp, as templates over the working precision T. Included only by
// the one translation unit per precision that instantiates it (reference_<precision>.cpp).
#pragma once

#include "numeric_io.hpp"
#include "rcac/cli/engine.hpp"
#include "rcac/reference/closed_loop.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace rcac::cli {

template <class T> RunOutcome run_reference(const Scenario& sc, const RunRequest& rq) {
  validate(sc);
  reference::RunSettings<T> st;
  if (!rq.tolerance.empty()) {
    st.integrator_tolerance = parse_decimal<T>(rq.tolerance, "tolerance");
    if (!(st.integrator_tolerance > T(0)) || !(st.integrator_tolerance < T(1)))
      throw InputError("tolerance", "must be > 0 and < 1, got " + rq.tolerance);
  }
  // A tolerance below the working precision's resolution cannot be met: the integrator would grind
  // through its step budget and the run would be reported as diverged. Say so instead.
  const T eps = std::numeric_limits<T>::epsilon();
  char eps_text[32];
  std::snprintf(eps_text, sizeof eps_text, "%.3g", static_cast<double>(eps));
  if (st.integrator_tolerance > T(0) && st.integrator_tolerance < eps)
    throw InputError("tolerance", rq.tolerance + " is below the resolution of " + precision_name<T>() +
                                      " (epsilon " + eps_text + "); use a larger one or a higher precision");
  if (!(st.integrator_tolerance > T(0)) && sc.integrator_tolerance > 0 && T(sc.integrator_tolerance) < eps)
    throw InputError("integrator_tolerance", "is below the resolution of " + precision_name<T>() + " (epsilon " +
                                                 eps_text + "); use a larger one or a higher precision");
  st.max_intervals = rq.max_intervals;
  st.theta_snapshot_steps = rq.theta_steps;
  st.progress = rq.progress;
  const reference::RunResult<T> r = reference::simulate<T>(sc, st);

  RunOutcome o;
  o.path = "reference";
  o.precision = precision_name<T>();
  o.digits = std::numeric_limits<T>::max_digits10;
  o.digits10 = std::numeric_limits<T>::digits10;
  o.trace.columns = trace_columns(sc);
  o.trace.rows.reserve(r.samples.size());
  const bool cmg = sc.plant == PlantKind::Cmg;
  for (const reference::Sample<T>& s : r.samples) {
    std::vector<std::string> row;
    row.reserve(o.trace.columns.size());
    row.push_back(std::to_string(s.k));
    row.push_back(to_decimal(s.t_s));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) row.push_back(to_decimal(s.R_B(i, j)));  // R_B_ij = row i, column j
    for (int i = 0; i < 3; ++i) row.push_back(to_decimal(s.omega_rad_s(i)));
    if (cmg)
      for (Eigen::Index i = 0; i < s.theta_rad.size(); ++i) row.push_back(to_decimal(s.theta_rad(i)));
    for (int i = 0; i < 3; ++i) row.push_back(to_decimal(s.omega_meas_rad_s(i)));
    for (Eigen::Index i = 0; i < s.z.size(); ++i) row.push_back(to_decimal(s.z(i)));
    for (Eigen::Index i = 0; i < s.u.size(); ++i) row.push_back(to_decimal(s.u(i)));
    row.push_back(to_decimal(s.phi_eig_deg));
    row.push_back(to_decimal(s.min_singular_value));
    o.trace.rows.push_back(std::move(row));
    o.t_s.push_back(static_cast<double>(s.t_s));
    o.phi_eig_deg.push_back(static_cast<double>(s.phi_eig_deg));
    o.min_sv.push_back(static_cast<double>(s.min_singular_value));
  }
  o.diverged = r.diverged;
  o.divergence_reason = r.divergence_reason;
  o.tolerance = static_cast<double>(r.integrator_tolerance);
  o.tolerance_text = to_decimal(r.integrator_tolerance);
  o.integrator = {
      {"method", reference::ExtrapolationIntegrator<T>::method()},
      {"tolerance", o.tolerance_text},
      {"tolerance_meaning", "relative and absolute per component: |err_i| <= tol (1 + |x_i|), restarted every sample"},
      {"max_rows", r.integrator_max_rows},
      {"stats",
       {{"rhs_evaluations", r.integrator.rhs_evaluations},
        {"accepted_steps", r.integrator.accepted_steps},
        {"rejected_steps", r.integrator.rejected_steps},
        {"max_rows_used", r.integrator.max_rows_used}}}};
  const reference::RcacConfig<T> cfg = reference::make_rcac_config<T>(sc);
  o.theta_dim = cfg.theta_dim();
  o.rcac_update = "dense/" + to_string(sc.options.covariance_update) + "/" + to_string(sc.options.control_term);
  for (const auto& [k, th] : r.theta_snapshots) {
    std::vector<std::string> v;
    for (Eigen::Index i = 0; i < th.size(); ++i) v.push_back(to_decimal(th(i)));
    o.theta_snapshots[k] = std::move(v);
  }
  return o;
}

template <class T> nlohmann::json eval_reference(const nlohmann::json& rq, const Scenario& sc) {
  using nlohmann::json;
  const std::string component = rq.at("component").get<std::string>();
  const bool cmg = sc.plant == PlantKind::Cmg;
  json out;
  if (component == "plant") {
    check_request_keys(rq, {"state", "u"}, component);
    const json& state = require_key(rq, "state", component);
    if (!state.is_object()) throw InputError("state", "expected a JSON object with R, omega" + std::string(cmg ? ", theta" : ""));
    for (auto it = state.begin(); it != state.end(); ++it)
      if (it.key() != "R" && it.key() != "omega" && !(cmg && it.key() == "theta"))
        throw InputError("state." + it.key(), cmg ? "unknown key (expected R, omega, theta)"
                                                  : "unknown key (expected R, omega; the thruster plant has no gimbals)");
    const reference::Plant<T> plant = reference::make_plant<T>(sc);
    const int n = plant.control_dim();
    const Mat3<T> R = parse_matrix<T>(require_key(state, "R", "plant state", "state."), "state.R", 3, 3);
    const Vec3<T> omega = parse_vector<T>(require_key(state, "omega", "plant state", "state."), "state.omega", 3);
    const VecX<T> theta = cmg ? parse_vector<T>(require_key(state, "theta", "plant state", "state."), "state.theta", n) : VecX<T>();
    const VecX<T> u = parse_vector<T>(require_key(rq, "u", component), "u", n);
    // The closed loop's own right-hand side, so eval and run agree bit for bit.
    const VecX<T> xdot = plant.rhs(reference::pack_state<T>(R, omega, theta), u);
    out["R_dot"] = matrix_json(reference::state_R(xdot));
    out["omega_dot"] = vector_json(reference::state_omega(xdot));
    if (cmg) {
      out["theta_dot"] = vector_json(reference::state_theta(xdot));
      const reference::CmgMatrices<T> m = reference::cmg_matrices(plant.cmg, theta, omega);
      out["J"] = matrix_json(m.J);
      out["B1"] = matrix_json(m.B1);
      out["B2"] = matrix_json(m.B2);
      out["B_cmg"] = matrix_json(m.B_cmg);
    } else {
      out["J"] = matrix_json(plant.thrusters.J_B);
    }
  } else if (component == "performance") {
    check_request_keys(rq, {"R_B", "omega", "R_C", "omega_C"}, component);
    const Mat3<T> R_B = parse_matrix<T>(require_key(rq, "R_B", component), "R_B", 3, 3);
    const Vec3<T> omega = parse_vector<T>(require_key(rq, "omega", component), "omega", 3);
    const Mat3<T> R_C = parse_matrix<T>(require_key(rq, "R_C", component), "R_C", 3, 3);
    const Vec3<T> omega_C = parse_vector<T>(require_key(rq, "omega_C", component), "omega_C", 3);
    const reference::Performance<T> p = reference::performance(R_B, omega, R_C, omega_C, exact_cast<T>(sc.a));
    out["z"] = vector_json(p.z);
    out["R_tilde"] = matrix_json(p.R_tilde);
    out["omega_tilde"] = vector_json(p.omega_tilde);
    out["S"] = vector_json(p.S);
    out["s"] = number_json(p.s);
    out["eigenangle_deg"] = number_json(rad_to_deg(reference::eigenangle_rad(p.R_tilde)));
  } else if (component == "rcac_step") {
    check_request_keys(rq, {"k", "theta", "P", "phi_prev", "u_prev", "z", "phi"}, component);
    const reference::RcacConfig<T> c = reference::make_rcac_config<T>(sc);
    const int k = parse_step_index(require_key(rq, "k", component), "k");
    const int nt = c.theta_dim(), np = c.phi_dim();
    const VecX<T> theta = parse_vector<T>(require_key(rq, "theta", component), "theta", nt);
    const MatX<T> P = parse_matrix<T>(require_key(rq, "P", component), "P", nt, nt);
    const VecX<T> phi_prev = parse_vector<T>(require_key(rq, "phi_prev", component), "phi_prev", np);
    const VecX<T> u_prev = parse_vector<T>(require_key(rq, "u_prev", component), "u_prev", c.l_u);
    const VecX<T> z = parse_vector<T>(require_key(rq, "z", component), "z", c.l_z);
    const VecX<T> phi = parse_vector<T>(require_key(rq, "phi", component), "phi", np);
    const reference::RcacStepResult<T> r = reference::rcac_step(c, k, theta, P, phi_prev, u_prev, z, phi);
    out["theta_next"] = vector_json(r.theta_next);
    out["P_next"] = matrix_json(r.P_next);
    out["u"] = vector_json(r.u);
  } else {
    throw InputError("component", "unknown component \"" + component + "\" (known: plant, performance, rcac_step)");
  }
  return out;
}

}  // namespace rcac::cli
