// System A's `rcac eval` components (docs/CLI.md), its line of the run summary and its trace columns.
#include "unit.hpp"

#include "rcac/engine/output.hpp"

#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac::engine {

const std::vector<Component>& Unit<rcac::sgcmg::Parameters>::components() {
  static const std::vector<Component> list = {
      {"plant", true,
       "  {\"component\":\"plant\", \"state\":{\"R\":[[..],[..],[..]], \"omega\":[3], \"gimbal_angle\":[4]}, \"u\":[4]}\n"
       "     -> R_dot, omega_dot, gimbal_angle_dot, J, B1, B2, B_cmg (thrusters: no gimbal_angle, gimbal_angle_dot, B1, B2, B_cmg)\n"},
      {"performance", true,
       "  {\"component\":\"performance\", \"R_B\":3x3, \"omega\":[3], \"R_C\":3x3, \"omega_C\":[3]}\n"
       "     -> z, R_tilde, omega_tilde, S, s, eigenangle_deg\n"},
      {"rcac_step", true,
       "  {\"component\":\"rcac_step\", \"k\":k, \"Theta\":[l_Theta], \"P\":l_Theta x l_Theta, \"phi_prev\":[..], "
       "\"u_prev\":[l_u], \"z\":[7], \"phi\":[..]}\n"
       "     -> Theta_next, P_next, u   (Theta: column-major vec of A-5; options A-1..A-4 from the scenario)\n"},
  };
  return list;
}

/// The smallest σ_min(B_CMG) of the run (summary keys min_singular_value, min_singular_value_time_s).
std::string Unit<rcac::sgcmg::Parameters>::summary_lines(const Scenario& sc, const nlohmann::json& j) {
  if (j["min_singular_value"].is_null())
    return summary_line("min sv of B_CMG", std::string("n/a (") +
                                               (sc.sgcmg().variant == sgcmg::Variant::Thrusters ? "thruster plant" : "no sample") + ")");
  return summary_line("min sv of B_CMG", format_g(j["min_singular_value"].get<double>(), 6) + " N m s/rad at t = " +
                                             format_g(j["min_singular_value_time_s"].get<double>(), 10) + " s");
}

std::string Unit<rcac::sgcmg::Parameters>::summary_report(const nlohmann::json&) { return ""; }

std::vector<std::string> Unit<rcac::sgcmg::Parameters>::trace_columns(const rcac::sgcmg::Parameters& p) {
  return reference::sgcmg::trace_column_names(p);
}

}  // namespace rcac::engine
