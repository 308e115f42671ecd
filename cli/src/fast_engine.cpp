// The fast path (double, rcac_fast) behind engine.hpp: closed loop and component evaluation.
#include "numeric_io.hpp"
#include "rcac/cli/engine.hpp"
#include "rcac/fast/closed_loop.hpp"
#include "rcac/fast/performance.hpp"
#include "rcac/fast/plant.hpp"
#include "rcac/fast/rcac.hpp"

namespace rcac::cli {

RunOutcome run_fast(const Scenario& sc, const RunRequest& rq) {
  validate(sc);
  fast::FastSettings st;
  if (!rq.tolerance.empty()) {
    const double tol = parse_decimal<double>(rq.tolerance, "tolerance");
    if (!(tol > 0) || !(tol < 1)) throw InputError("tolerance", "must be > 0 and < 1, got " + rq.tolerance);
    st.rtol = st.atol = tol;  // one number, as the scenario's integrator_tolerance
  }
  // Below double's resolution Dormand-Prince cannot meet the tolerance (see run_reference).
  const double eps = std::numeric_limits<double>::epsilon();
  if (st.rtol > 0 && st.rtol < eps)
    throw InputError("tolerance", rq.tolerance + " is below the resolution of double (epsilon 2.2e-16); use --path reference");
  if (!(st.rtol > 0) && sc.integrator_tolerance > 0 && sc.integrator_tolerance < eps)
    throw InputError("integrator_tolerance", "is below the resolution of double (epsilon 2.2e-16); use --path reference");
  st.max_intervals = rq.max_intervals;
  st.theta_snapshot_steps = rq.theta_steps;
  st.progress = rq.progress;
  const fast::FastRunResult r = fast::simulate(sc, st);

  RunOutcome o;
  o.path = "fast";
  o.precision = "double";
  o.digits = std::numeric_limits<double>::max_digits10;
  o.digits10 = std::numeric_limits<double>::digits10;
  o.trace.columns = trace_columns(sc);
  const bool cmg = sc.plant == PlantKind::Cmg;
  for (const fast::Record& s : r.samples) {
    std::vector<std::string> row;
    row.reserve(o.trace.columns.size());
    row.push_back(std::to_string(s.k));
    row.push_back(to_decimal(s.t_s));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) row.push_back(to_decimal(s.R_B(i, j)));
    for (int i = 0; i < 3; ++i) row.push_back(to_decimal(s.omega_rad_s(i)));
    if (cmg)
      for (Eigen::Index i = 0; i < s.theta_rad.size(); ++i) row.push_back(to_decimal(s.theta_rad(i)));
    for (int i = 0; i < 3; ++i) row.push_back(to_decimal(s.omega_meas_rad_s(i)));
    for (int i = 0; i < s.z.size(); ++i) row.push_back(to_decimal(s.z(i)));
    for (Eigen::Index i = 0; i < s.u.size(); ++i) row.push_back(to_decimal(s.u(i)));
    row.push_back(to_decimal(s.phi_eig_deg));
    row.push_back(to_decimal(s.min_singular_value));
    o.trace.rows.push_back(std::move(row));
    o.t_s.push_back(s.t_s);
    o.phi_eig_deg.push_back(s.phi_eig_deg);
    o.min_sv.push_back(s.min_singular_value);
  }
  o.diverged = r.diverged;
  o.divergence_reason = r.divergence_reason;
  o.tolerance = r.rtol;
  o.tolerance_text = to_decimal(r.rtol);
  o.integrator = {{"method", r.integrator_method},
                  {"rtol", to_decimal(r.rtol)},
                  {"atol", to_decimal(r.atol)},
                  {"tolerance", to_decimal(r.rtol)},
                  {"tolerance_meaning", "|err_i| <= atol + rtol max(|x_i|, |x_i,new|) per component, restarted every sample"},
                  {"max_steps_per_interval", r.max_steps_per_interval},
                  {"stats",
                   {{"rhs_evaluations", r.integrator.rhs_evaluations},
                    {"accepted_steps", r.integrator.accepted_steps},
                    {"rejected_steps", r.integrator.rejected_steps}}}};
  o.rcac_update = r.rcac_update;
  o.theta_dim = fast::make_rcac_config(sc).theta_dim();
  for (const auto& [k, th] : r.theta_snapshots) {
    std::vector<std::string> v;
    for (Eigen::Index i = 0; i < th.size(); ++i) v.push_back(to_decimal(th(i)));
    o.theta_snapshots[k] = std::move(v);
  }
  return o;
}

nlohmann::json eval_fast(const nlohmann::json& rq, const Scenario& sc) {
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
    const fast::Mat3 R = parse_matrix<double>(require_key(state, "R", "plant state", "state."), "state.R", 3, 3);
    const fast::Vec3 omega = parse_vector<double>(require_key(state, "omega", "plant state", "state."), "state.omega", 3);
    if (cmg) {
      const fast::CmgPlant p = fast::make_cmg_plant(sc);
      const fast::Vec4 theta = parse_vector<double>(require_key(state, "theta", "plant state", "state."), "state.theta", 4);
      const fast::Vec4 u = parse_vector<double>(require_key(rq, "u", component), "u", 4);
      fast::CmgState x, xdot;
      Eigen::Map<fast::Mat3>(x.data()) = R;
      x.segment<3>(9) = omega;
      x.tail<4>() = theta;
      fast::cmg_rhs(p, x, u, xdot);  // the loop's own right-hand side
      fast::CmgMatrices m;
      fast::cmg_matrices(p, theta, omega, m);
      out["R_dot"] = matrix_json(fast::state_R(xdot));
      out["omega_dot"] = vector_json(fast::state_omega(xdot));
      out["theta_dot"] = vector_json(fast::state_theta(xdot));
      out["J"] = matrix_json(m.J);
      out["B1"] = matrix_json(m.B1);
      out["B2"] = matrix_json(m.B2);
      out["B_cmg"] = matrix_json(m.B_cmg);
    } else {
      const fast::ThrusterPlant p = fast::make_thruster_plant(sc);
      const fast::Vec3 u = parse_vector<double>(require_key(rq, "u", component), "u", 3);
      fast::ThrusterState x, xdot;
      Eigen::Map<fast::Mat3>(x.data()) = R;
      x.segment<3>(9) = omega;
      fast::thruster_rhs(p, x, u, xdot);
      out["R_dot"] = matrix_json(fast::state_R(xdot));
      out["omega_dot"] = vector_json(fast::state_omega(xdot));
      out["J"] = matrix_json(p.J_B);
    }
  } else if (component == "performance") {
    check_request_keys(rq, {"R_B", "omega", "R_C", "omega_C"}, component);
    const fast::Mat3 R_B = parse_matrix<double>(require_key(rq, "R_B", component), "R_B", 3, 3);
    const fast::Vec3 omega = parse_vector<double>(require_key(rq, "omega", component), "omega", 3);
    const fast::Mat3 R_C = parse_matrix<double>(require_key(rq, "R_C", component), "R_C", 3, 3);
    const fast::Vec3 omega_C = parse_vector<double>(require_key(rq, "omega_C", component), "omega_C", 3);
    const fast::Vec7 z = fast::performance_z(R_B, omega, R_C, omega_C, sc.a);
    const fast::Mat3 R_tilde = R_C.transpose() * R_B;  // (A.18)
    out["z"] = vector_json(z);
    out["R_tilde"] = matrix_json(R_tilde);
    out["omega_tilde"] = vector_json(z.head<3>());
    out["S"] = vector_json(z.segment<3>(3));
    out["s"] = number_json(z(6));
    out["eigenangle_deg"] = number_json(fast::eigenangle_deg(R_tilde));
  } else if (component == "rcac_step") {
    check_request_keys(rq, {"k", "theta", "P", "phi_prev", "u_prev", "z", "phi"}, component);
    const fast::RcacConfig c = fast::make_rcac_config(sc);
    const int k = parse_step_index(require_key(rq, "k", component), "k");
    const int nt = c.theta_dim(), np = c.phi_dim();
    const Eigen::VectorXd theta = parse_vector<double>(require_key(rq, "theta", component), "theta", nt);
    const Eigen::MatrixXd P = parse_matrix<double>(require_key(rq, "P", component), "P", nt, nt);
    const Eigen::VectorXd phi_prev = parse_vector<double>(require_key(rq, "phi_prev", component), "phi_prev", np);
    const Eigen::VectorXd u_prev = parse_vector<double>(require_key(rq, "u_prev", component), "u_prev", c.l_u);
    const Eigen::VectorXd z = parse_vector<double>(require_key(rq, "z", component), "z", c.l_z);
    const Eigen::VectorXd phi = parse_vector<double>(require_key(rq, "phi", component), "phi", np);
    // The fast path's general dense update (any P; the structured one needs P of its own form).
    const fast::RcacStepResult r = fast::rcac_step(c, k, theta, P, phi_prev, u_prev, z, phi);
    out["theta_next"] = vector_json(r.theta_next);
    out["P_next"] = matrix_json(r.P_next);
    out["u"] = vector_json(r.u);
  } else {
    throw InputError("component", "unknown component \"" + component + "\" (known: plant, performance, rcac_step)");
  }
  return out;
}

}  // namespace rcac::cli
