// System B's `rcac eval` components (docs/CLI.md), its sweeps (none), its lines of the run summary
// and its trace columns.
#include "unit.hpp"

#include "rcac/engine/output.hpp"

#include "rcac/reference/systems/magnetic/system.hpp"

#include <cmath>
#include <cstdio>

namespace rcac::engine {

const std::vector<Component>& Unit<rcac::magnetic::Parameters>::components() {
  static const std::vector<Component> list = {
      {"igrf", false,
       "  {\"component\":\"igrf\", \"decimal_year\":y (1900..2030), \"geocentric\":{\"colatitude_deg\", \"longitude_deg\", "
       "\"radius_km\"}}  or  \"geodetic\":{\"latitude_deg\", \"longitude_deg\", \"height_km\"} (WGS84), exactly one\n"
       "     -> X_nT (north), Y_nT (east), Z_nT (down) in the frame of the input, F_nT, earth_fixed_nT [3], frame (IGRF-14)\n"},
      {"orbit", false,
       "  {\"component\":\"orbit\", \"t_s\":t, \"epoch_jd\":JD of t = 0 (optional, UT1 = UTC; default 2455197.5 = 2010-01-01T00:00)}\n"
       "     -> position_inertial_m, velocity_inertial_m_s, position_earth_fixed_m, velocity_earth_fixed_m_s "
       "(relative to the Earth: R3(ERA) (v - w_E z x r)), era_rad, earth_rotation_rate_rad_s   (Table 1 circular orbit)\n"},
      {"dipole_allocation", false,
       "  {\"component\":\"dipole_allocation\", \"u\":[3] (desired torque, N m), \"b\":[3] (body-frame field, T)}\n"
       "     -> d_Am2 = b x u / |b|^2 (B.53), B_SC = -b^x b^x / |b|^2 (B.55), torque_Nm = d x b = B_SC u (B.51-B.54)\n"},
      {"magnetic_retrospective_control", false,
       "  {\"component\":\"magnetic_retrospective_control\", \"H\":[l_z x l_u], \"z\":[l_z], \"u_prev\":[l_u], \"R_Z\":[l_z] (diagonal), \"R_U\":[l_u] (diagonal)}\n"
       "     -> u_hat = argmin (z - H u_prev + H u)^T R_Z (..) + u^T R_U u (B.21-B.26, one step, by QR), z_hat, cost\n"},
      {"magnetic_rls_step", false,
       "  {\"component\":\"magnetic_rls_step\", \"Theta\":[l_u x n], \"P\":[n x n], \"phi\":[n], \"u_hat\":[l_u], \"normalization\":\"unit_term\"|\"printed\"}\n"
       "     -> Theta_next, P_next (B.32-B.33 with B-1: g = 1 + phi^T P phi, or phi^T P phi as printed)\n"},
      {"magnetic_plant", true,
       "  {\"component\":\"magnetic_plant\", \"t_s\":t, \"state\":{\"R\":3x3, \"omega\":[3]}, \"dipole_Am2\":[3]}\n"
       "     -> R_dot, omega_dot (B.1-B.2), b_nT (body field), torque_Nm = d x b, B_inertial_nT, position_inertial_m, era_rad, J\n"},
  };
  return list;
}

const std::vector<Sweep>& Unit<rcac::magnetic::Parameters>::sweeps() {
  static const std::vector<Sweep> none;
  return none;
}

std::string Unit<rcac::magnetic::Parameters>::summary_lines(const Scenario&, const nlohmann::json&) { return ""; }

/// The per-orbit table and the settling in orbits (unit_impl.hpp orbit_report).
std::string Unit<rcac::magnetic::Parameters>::summary_report(const nlohmann::json& j) {
  std::string t;
  if (j.contains("per_orbit") && j["per_orbit"].is_array()) {
    t += "  per orbit           end t (s)   phi_eig at end (deg)   max phi_eig (deg)   max |omega~| (rad/s)   max |d_i| (A m^2)\n";
    // A number, or the "nan" / "inf" of a value that is not finite (JSON output policy).
    const auto num = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); };
    for (const auto& r : j["per_orbit"]) {
      char row[200];
      std::snprintf(row, sizeof row, "    orbit %-3d       %10.1f   %20.6g   %17.6g   %20.6g   %17.6g\n", r["orbit"].get<int>(),
                    num(r["t_end_s"]), num(r["phi_eig_deg_at_end"]), num(r["max_phi_eig_deg"]),
                    num(r["max_omega_tilde_rad_s"]), num(r["max_dipole_Am2"]));
      t += row;
    }
  }
  if (j.contains("settling") && j["settling"].is_object()) {
    const nlohmann::json& st = j["settling"];
    const std::string bound = format_g(st["bound_deg"].get<double>(), 6) + " deg";
    t += summary_line("settling (orbits)", st["time_s"].is_null()
                                  ? "never within " + bound + " (settling_bound_deg)"
                                  : format_g(st["orbits"].get<double>(), 4) + " orbits = " +
                                        format_g(st["time_s"].get<double>(), 10) + " s (phi_eig <= " + bound +
                                        " from then on; settling_bound_deg)");
  }
  return t;
}

std::vector<std::string> Unit<rcac::magnetic::Parameters>::trace_columns(const rcac::magnetic::Parameters& p) {
  return reference::magnetic::trace_column_names(p);
}

}  // namespace rcac::engine
