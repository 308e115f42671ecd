// System A's unit in the fast path (double, rcac_fast): its runs and its eval components.
#include "unit_impl.hpp"

#include "rcac/fast/systems/sgcmg/plant.hpp"
#include "rcac/fast/systems/sgcmg/system.hpp"

namespace rcac::engine::sgcmg {

RunOutcome run_fast(const Scenario& sc, const RunRequest& rq) {
  auto st = loop_settings<fast::sgcmg::FastSettings>(rq);
  // One number, as the scenario's integrator_tolerance: rtol = atol.
  st.rtol = st.atol = requested_tolerance<double>(rq, sc, "use --path reference");
  RunOutcome o;
  set_precision<double>(o, "fast");
  o.trace.columns = ref::trace_column_names(sc.sgcmg());
  st.keep_samples = false;  // streamed into o (the trace rows only if asked)
  st.keep_P_final = false;
  MinSingularValue min_sv;
  st.on_sample = [&](const fast::sgcmg::Record& s) {
    add_sample(o, s, rq);
    min_sv.add(s);
  };
  const fast::sgcmg::FastRunResult r = fast::sgcmg::simulate(sc, st);
  o.system_report = min_sv.report();

  set_fast_integrator(o, r.integrator);
  o.rcac_update = r.rcac_update;
  add_run_end(o, r, ref::make_rcac_config<double>(sc).Theta_dim(), kThetaLayout);
  return o;
}

nlohmann::json eval_fast(const nlohmann::json& rq, const Scenario& sc) {
  return eval<double>(rq, sc, [&](const PlantRequest<double>& pr, nlohmann::json& out) {
    // The fast loop's own right-hand side.
    namespace f = fast::sgcmg;
    const rcac::sgcmg::Parameters& p = sc.sgcmg();
    if (p.variant == Variant::Cmg) {
      const f::CmgPlant plant = f::make_cmg_plant(p);
      const f::Vec4 gimbal_angle = pr.gimbal_angle, u = pr.u;
      f::CmgState x, xdot;
      Eigen::Map<f::Mat3>(x.data()) = pr.R;
      x.segment<3>(9) = pr.omega;
      x.tail<4>() = gimbal_angle;
      f::cmg_rhs(plant, x, u, xdot);
      f::CmgMatrices m;
      f::cmg_matrices(plant, gimbal_angle, pr.omega, m);
      put_cmg_plant_response(out, f::state_R(xdot), f::state_omega(xdot), f::state_gimbal_angle(xdot), m);
    } else {
      const f::ThrusterPlant plant = f::make_thruster_plant(p);
      const f::Vec3 u = pr.u;
      f::ThrusterState x, xdot;
      Eigen::Map<f::Mat3>(x.data()) = pr.R;
      x.segment<3>(9) = pr.omega;
      f::thruster_rhs(plant, x, u, xdot);
      put_plant_response(out, f::state_R(xdot), f::state_omega(xdot), plant.J_B);
    }
  });
}

}  // namespace rcac::engine::sgcmg

namespace rcac::engine {
RunOutcome Unit<rcac::sgcmg::Parameters>::run_fast(const Scenario& sc, const RunRequest& rq) { return sgcmg::run_fast(sc, rq); }
nlohmann::json Unit<rcac::sgcmg::Parameters>::eval_fast(const std::string&, const nlohmann::json& rq, const Scenario& sc) {
  return sgcmg::eval_fast(rq, sc);
}
}  // namespace rcac::engine
