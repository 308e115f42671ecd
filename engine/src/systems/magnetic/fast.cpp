// System B's unit in the fast path (double, rcac_fast): its runs and its eval component magnetic_plant.
#include "unit_impl.hpp"

#include "rcac/fast/systems/magnetic/system.hpp"

namespace rcac::engine::magnetic {

RunOutcome run_fast(const Scenario& sc, const RunRequest& rq) {
  auto st = loop_settings<fast::magnetic::FastSettings>(rq);
  st.rtol = st.atol = requested_tolerance<double>(rq, sc, "use --path reference");  // one number: rtol = atol
  const fast::magnetic::FastRunResult r = fast::magnetic::simulate(sc, st);

  RunOutcome o;
  set_precision<double>(o, "fast");
  add_run(o, sc, r, rq);
  set_fast_integrator(o, r.integrator);
  o.integrator["environment"] = fast::magnetic::Environment::method();
  o.rcac_update = controller_text(sc.magnetic());
  return o;
}

nlohmann::json eval_fast(const nlohmann::json& rq, const Scenario& sc) {
  validate(sc);
  return eval<double>(rq, sc, [&] { return fast::magnetic::Environment(sc.magnetic()); });
}

}  // namespace rcac::engine::magnetic

namespace rcac::engine {
RunOutcome Unit<rcac::magnetic::Parameters>::run_fast(const Scenario& sc, const RunRequest& rq) { return magnetic::run_fast(sc, rq); }
nlohmann::json Unit<rcac::magnetic::Parameters>::eval_fast(const std::string& component, const nlohmann::json& rq,
                                                           const Scenario& sc) {
  if (magnetic_field::is_component(component)) return magnetic_field::eval_fast(rq);
  return magnetic::eval_fast(rq, sc);
}
}  // namespace rcac::engine
