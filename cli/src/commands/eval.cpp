// `rcac eval`: one component for a JSON request on standard input, one JSON response line.
#include "commands.hpp"

#include "rcac/engine/commands.hpp"

#include <iostream>
#include <memory>

namespace rcac::cli {

std::vector<Command> add_eval(CLI::App& app, const CommandContext& c) {
  const auto args = std::make_shared<engine::EvalArgs>();
  engine::EvalArgs& ea = *args;
  CLI::App* eval = app.add_subcommand("eval", "evaluate one component (plant, performance, rcac_step, igrf, orbit, dipole_allocation, magnetic_plant, magnetic_retrospective_control, magnetic_rls_step): JSON in, JSON out");
  if (c.define) {
    const std::string eval_details =
        "Read one JSON request on stdin, write one JSON response (one line) on stdout; with --lines, one request\n"
        "per line, one response line each, in order (many requests through one process).\n"
        "  {\"component\":\"plant\", \"state\":{\"R\":[[..],[..],[..]], \"omega\":[3], \"gimbal_angle\":[4]}, \"u\":[4]}\n"
        "     -> R_dot, omega_dot, gimbal_angle_dot, J, B1, B2, B_cmg (thrusters: no gimbal_angle, gimbal_angle_dot, B1, B2, B_cmg)\n"
        "  {\"component\":\"performance\", \"R_B\":3x3, \"omega\":[3], \"R_C\":3x3, \"omega_C\":[3]}\n"
        "     -> z, R_tilde, omega_tilde, S, s, eigenangle_deg\n"
        "  {\"component\":\"rcac_step\", \"k\":k, \"Theta\":[l_Theta], \"P\":l_Theta x l_Theta, \"phi_prev\":[..], "
        "\"u_prev\":[l_u], \"z\":[7], \"phi\":[..]}\n"
        "     -> Theta_next, P_next, u   (Theta: column-major vec of A-5; options A-1..A-4 from the scenario)\n"
        "System B's field and orbit (no scenario needed):\n"
        "  {\"component\":\"igrf\", \"decimal_year\":y (1900..2030), \"geocentric\":{\"colatitude_deg\", \"longitude_deg\", "
        "\"radius_km\"}}  or  \"geodetic\":{\"latitude_deg\", \"longitude_deg\", \"height_km\"} (WGS84), exactly one\n"
        "     -> X_nT (north), Y_nT (east), Z_nT (down) in the frame of the input, F_nT, earth_fixed_nT [3], frame (IGRF-14)\n"
        "  {\"component\":\"orbit\", \"t_s\":t, \"epoch_jd\":JD of t = 0 (optional, UT1 = UTC; default 2455197.5 = 2010-01-01T00:00)}\n"
        "     -> position_inertial_m, velocity_inertial_m_s, position_earth_fixed_m, velocity_earth_fixed_m_s "
        "(relative to the Earth: R3(ERA) (v - w_E z x r)), era_rad, earth_rotation_rate_rad_s   (Table 1 circular orbit)\n"
        "  {\"component\":\"dipole_allocation\", \"u\":[3] (desired torque, N m), \"b\":[3] (body-frame field, T)}\n"
        "     -> d_Am2 = b x u / |b|^2 (B.53), B_SC = -b^x b^x / |b|^2 (B.55), torque_Nm = d x b = B_SC u (B.51-B.54)\n"
        "  {\"component\":\"magnetic_retrospective_control\", \"H\":[l_z x l_u], \"z\":[l_z], \"u_prev\":[l_u], \"R_Z\":[l_z] (diagonal), \"R_U\":[l_u] (diagonal)}\n"
        "     -> u_hat = argmin (z - H u_prev + H u)^T R_Z (..) + u^T R_U u (B.21-B.26, one step, by QR), z_hat, cost\n"
        "  {\"component\":\"magnetic_rls_step\", \"Theta\":[l_u x n], \"P\":[n x n], \"phi\":[n], \"u_hat\":[l_u], \"normalization\":\"unit_term\"|\"printed\"}\n"
        "     -> Theta_next, P_next (B.32-B.33 with B-1: g = 1 + phi^T P phi, or phi^T P phi as printed)\n"
        "System B's plant (needs a System B scenario, e.g. \"scenario\":\"orbit-uncontrolled\"):\n"
        "  {\"component\":\"magnetic_plant\", \"t_s\":t, \"state\":{\"R\":3x3, \"omega\":[3]}, \"dipole_Am2\":[3]}\n"
        "     -> R_dot, omega_dot (B.1-B.2), b_nT (body field), torque_Nm = d x b, B_inertial_nT, position_inertial_m, era_rad, J\n"
        "Optional in every request: \"scenario\" (built-in name, file, or scenario object; default nominal), \"id\" "
        "(echoed). Matrices are lists of rows. Numbers: JSON numbers or decimal strings (strings keep every digit in "
        "long-double/mp50). Output: double -> JSON numbers (shortest round trip); long-double and mp50 -> decimal "
        "strings with max_digits10 digits; non-finite -> \"nan\", \"inf\", \"-inf\".\n"
        "Example:\n"
        "  echo '{\"component\":\"performance\",\"R_B\":[[1,0,0],[0,1,0],[0,0,1]],\"omega\":[0,0,0],"
        "\"R_C\":[[1,0,0],[0,0,-1],[0,1,0]],\"omega_C\":[0,0,0]}' | rcac eval --precision mp50";
    eval->add_option("--path", ea.path, "reference (default) or fast (double)")->type_name("fast|reference");
    eval->add_option("--precision", ea.precision,
                     "reference: long-double (default), mp50, double; fast: double")
        ->type_name("P");
    eval->add_option("--request", ea.request_file, "read the request from FILE instead of stdin")->type_name("FILE");
    eval->add_flag("--lines", ea.lines,
                   "one request per line in, one response per line out, in order, each as soon as it is ready; a "
                   "bad line gets {\"line\": N, \"error\": {\"field\", \"reason\"}} in its place and the rest go on "
                   "(exit 2 if any line failed)");
    eval->add_option("--jobs,-j", ea.jobs, "with --lines: lines evaluated at once, one thread each (default 1); the "
                     "responses keep the order of the lines")->type_name("N");
    eval->footer(eval_details + "\n\n" + c.status_help);
  }
  return {{eval, [args] { return engine::eval_command(*args, std::cin, std::cout); }}};
}

}  // namespace rcac::cli
