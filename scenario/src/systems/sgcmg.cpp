// System A's part of a scenario: schema table, checks, built-in scenarios, target model.
#include "rcac/scenario/systems/sgcmg.hpp"

#include "rcac/scenario/scenario.hpp"
#include "../limits.hpp"

#include <cmath>
#include <cstdio>

namespace rcac::sgcmg {
namespace {

using schema::require;

using schema::Field;
using json = nlohmann::json;
using Path = const std::string&;

std::vector<Wheel> nominal_wheels() {
  // Nominal parameters (A, VI.C): r_1..r_4 on the bus axes, 0.1 m out.
  const Eigen::Vector3d r[4] = {{0, 0.1, 0}, {-0.1, 0, 0}, {0, -0.1, 0}, {0.1, 0, 0}};
  std::vector<Wheel> w(4);
  for (int i = 0; i < 4; ++i) w[i].position_m = r[i];
  return w;
}

bool finite(double x) { return std::isfinite(x); }
bool finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

const std::vector<Field<Wheel>>& wheel_fields() {
  static const std::vector<Field<Wheel>> f = {
      {"alpha_kgm2", [](const json& v, Path p, Wheel& w) { w.alpha_kgm2 = schema::number(v, p); },
       [](const Wheel& w) { return json(w.alpha_kgm2); }},
      {"beta_kgm2", [](const json& v, Path p, Wheel& w) { w.beta_kgm2 = schema::number(v, p); },
       [](const Wheel& w) { return json(w.beta_kgm2); }},
      {"mass_kg", [](const json& v, Path p, Wheel& w) { w.mass_kg = schema::number(v, p); },
       [](const Wheel& w) { return json(w.mass_kg); }},
      {"spin_rad_s", [](const json& v, Path p, Wheel& w) { w.spin_rad_s = schema::number(v, p); },
       [](const Wheel& w) { return json(w.spin_rad_s); }},
      {"position_m", [](const json& v, Path p, Wheel& w) { w.position_m = schema::vec3(v, p); },
       [](const Wheel& w) { return schema::vec_json(w.position_m); }},
  };
  return f;
}

const std::vector<Field<ErrataOptions>>& option_fields() {
  static const std::vector<Field<ErrataOptions>> f = {
      {"covariance_update",
       [](const json& v, Path p, ErrataOptions& o) {
         o.covariance_update =
             schema::enum_value(v, p, {CovarianceUpdate::Literal, CovarianceUpdate::Symmetric, CovarianceUpdate::Joseph});
       },
       [](const ErrataOptions& o) { return json(to_string(o.covariance_update)); }},
      {"control_term",
       [](const json& v, Path p, ErrataOptions& o) {
         o.control_term = schema::enum_value(v, p, {ControlTerm::Filtered, ControlTerm::Unfiltered});
       },
       [](const ErrataOptions& o) { return json(to_string(o.control_term)); }},
      {"Theta_for_control",
       [](const json& v, Path p, ErrataOptions& o) {
         o.Theta_for_control = schema::enum_value(v, p, {ThetaForControl::Printed, ThetaForControl::Updated});
       },
       [](const ErrataOptions& o) { return json(to_string(o.Theta_for_control)); }},
      {"adapt_during_wait", [](const json& v, Path p, ErrataOptions& o) { o.adapt_during_wait = schema::bool_value(v, p); },
       [](const ErrataOptions& o) { return json(o.adapt_during_wait); }},
      {"thruster_h_sign",
       [](const json& v, Path p, ErrataOptions& o) {
         o.thruster_h_sign = schema::enum_value(v, p, {ThrusterHSign::Corrected, ThrusterHSign::Printed});
       },
       [](const ErrataOptions& o) { return json(to_string(o.thruster_h_sign)); }},
      {"gimbal_servo_time_constant_s",
       [](const json& v, Path p, ErrataOptions& o) { o.gimbal_servo_time_constant_s = schema::number(v, p); },
       [](const ErrataOptions& o) { return json(o.gimbal_servo_time_constant_s); }},
      {"gimbal_servo_B1_term",
       [](const json& v, Path p, ErrataOptions& o) {
         o.gimbal_servo_B1_term = schema::enum_value(v, p, {GimbalServoB1Term::Kept, GimbalServoB1Term::Dropped});
       },
       [](const ErrataOptions& o) { return json(to_string(o.gimbal_servo_B1_term)); }},
  };
  return f;
}

}  // namespace

const std::vector<Field<Parameters>>& fields(const Parameters&) {
  using P = Parameters;
  static const std::vector<Field<P>> f = {
      {"plant", [](const json& v, Path p, P& s) { s.variant = schema::enum_value(v, p, {Variant::Cmg, Variant::Thrusters}); },
       [](const P& s) { return json(to_string(s.variant)); }},
      {"J_B_kgm2", [](const json& v, Path p, P& s) { s.J_B_kgm2 = schema::mat3(v, p); },
       [](const P& s) { return schema::matrix_json(s.J_B_kgm2); }},
      {"inertia_rotation", [](const json& v, Path p, P& s) { schema::read_axis_angle(v, p, s.inertia_rotation); },
       [](const P& s) { return schema::axis_angle_json(s.inertia_rotation); }},
      {"wheels",
       [](const json& v, Path p, P& s) {
         s.wheels = schema::read_list(v, p, s.wheels, [](const json& e, Path q, Wheel& w) {
           schema::read_object(e, q, wheel_fields(), w);
         });
       },
       [](const P& s) {
         json a = json::array();
         for (const Wheel& w : s.wheels) a.push_back(schema::write_object(wheel_fields(), w));
         return a;
       }},
      {"face_angle_deg", [](const json& v, Path p, P& s) { s.face_angle_deg = schema::number(v, p); },
       [](const P& s) { return json(s.face_angle_deg); }},
      {"misalignment", [](const json& v, Path p, P& s) { schema::read_axis_angle(v, p, s.misalignment); },
       [](const P& s) { return schema::axis_angle_json(s.misalignment); }},
      {"disturbance_torque_Nm", [](const json& v, Path p, P& s) { s.disturbance_torque_Nm = schema::vec3(v, p); },
       [](const P& s) { return schema::vec_json(s.disturbance_torque_Nm); }},
      {"initial_gimbal_deg", [](const json& v, Path p, P& s) { s.initial_gimbal_deg = schema::number_list(v, p); },
       [](const P& s) { return json(s.initial_gimbal_deg); }},
      {"initial_gimbal_offset_rad",
       [](const json& v, Path p, P& s) { s.initial_gimbal_offset_rad = schema::number_list(v, p); },
       [](const P& s) { return json(s.initial_gimbal_offset_rad); }},
      {"omega_noise_std_rad_s", [](const json& v, Path p, P& s) { s.omega_noise_std_rad_s = schema::number(v, p); },
       [](const P& s) { return json(s.omega_noise_std_rad_s); }},
      {"n_c", [](const json& v, Path p, P& s) { s.n_c = schema::int_value(v, p); }, [](const P& s) { return json(s.n_c); }},
      {"eta_z", [](const json& v, Path p, P& s) { s.eta_z = schema::number(v, p); }, [](const P& s) { return json(s.eta_z); }},
      {"eta_u", [](const json& v, Path p, P& s) { s.eta_u = schema::number(v, p); }, [](const P& s) { return json(s.eta_u); }},
      {"eta_Theta", [](const json& v, Path p, P& s) { s.eta_Theta = schema::number(v, p); },
       [](const P& s) { return json(s.eta_Theta); }},
      {"k_w", [](const json& v, Path p, P& s) { s.k_w = schema::int_value(v, p); }, [](const P& s) { return json(s.k_w); }},
      {"H",
       [](const json& v, Path p, P& s) {
         if (v.is_null()) s.H_override.reset();
         else
           s.H_override = schema::matrix(
               v, p, "expected null or a matrix: an array of rows, each an array of numbers, all the same length");
       },
       [](const P& s) { return s.H_override ? schema::matrix_json(*s.H_override) : json(nullptr); }},
      {"options", [](const json& v, Path p, P& s) { schema::read_object(v, p, option_fields(), s.options); },
       [](const P& s) { return schema::write_object(option_fields(), s.options); }},
  };
  return f;
}

int control_dim(const Parameters& p) { return p.variant == Variant::Cmg ? static_cast<int>(p.wheels.size()) : 3; }

Eigen::MatrixXd target_model_H(const Parameters& p) {
  if (p.H_override) return *p.H_override;
  if (p.variant == Variant::Cmg) {
    // (A.35): H = −[M; M; 0] with M the gimbal-rate-to-torque sign pattern of the pyramid.
    Eigen::Matrix<double, 3, 4> M;
    M << 0, -1, 0, 1,
         1, 0, -1, 0,
        -1, -1, -1, -1;
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(7, 4);
    H.topRows(3) = -M;
    H.middleRows(3, 3) = -M;
    return H;
  }
  // the thruster H; printed [−I₃ −I₃ 0]ᵀ, corrected to the plant's sign.
  const double sign = p.options.thruster_h_sign == ThrusterHSign::Corrected ? 1.0 : -1.0;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(7, 3);
  H.topRows(3) = sign * Eigen::Matrix3d::Identity();
  H.middleRows(3, 3) = sign * Eigen::Matrix3d::Identity();
  return H;
}

void validate(const Scenario&, const Parameters& p) {
  schema::check_inertia(p.J_B_kgm2, "J_B_kgm2");
  schema::check_axis_angle(p.inertia_rotation, "inertia_rotation");
  // Checked for the thruster variant too, which does not use it: a zero axis is bad input wherever it is.
  schema::check_axis_angle(p.misalignment, "misalignment");

  if (p.variant == Variant::Cmg) {
    require(p.wheels.size() == 4, "wheels", "the pyramid (A.32) needs exactly 4 wheels");
    for (size_t i = 0; i < p.wheels.size(); ++i) {
      const Wheel& w = p.wheels[i];
      const std::string f = "wheels[" + std::to_string(i) + "]";
      require(finite(w.alpha_kgm2) && w.alpha_kgm2 > 0, f + ".alpha_kgm2", "must be finite and > 0");
      require(finite(w.beta_kgm2) && w.beta_kgm2 > 0, f + ".beta_kgm2", "must be finite and > 0");
      require(w.alpha_kgm2 <= 2 * w.beta_kgm2, f + ".alpha_kgm2",
              "diag(alpha, beta, beta) is not a physical inertia (needs alpha <= 2 beta)");
      require(finite(w.mass_kg) && w.mass_kg >= 0, f + ".mass_kg", "must be finite and >= 0");
      require(finite(w.spin_rad_s) && w.spin_rad_s > 0, f + ".spin_rad_s", "must be finite and > 0");
      require(finite(Eigen::MatrixXd(w.position_m)), f + ".position_m", "must be finite");
    }
    require(p.initial_gimbal_deg.size() == p.wheels.size(), "initial_gimbal_deg", "needs one angle per wheel");
    for (double g : p.initial_gimbal_deg) require(finite(g), "initial_gimbal_deg", "must be finite");
    require(p.initial_gimbal_offset_rad.empty() || p.initial_gimbal_offset_rad.size() == p.wheels.size(),
            "initial_gimbal_offset_rad", "needs one offset per wheel, or none ([])");
    for (double g : p.initial_gimbal_offset_rad)
      require(finite(g), "initial_gimbal_offset_rad", "must be finite");
    require(finite(p.face_angle_deg), "face_angle_deg", "must be finite");
  }
  require(finite(Eigen::MatrixXd(p.disturbance_torque_Nm)), "disturbance_torque_Nm", "must be finite");
  require(finite(p.omega_noise_std_rad_s) && p.omega_noise_std_rad_s >= 0, "omega_noise_std_rad_s",
          "must be finite and >= 0");
  {
    const int l_u = p.variant == Variant::Cmg ? 4 : 3;  // Θ = vec of l_u × dim φ: P is l_Θ × l_Θ, l_Θ = l_u dim φ
    require(p.n_c >= 1 && p.n_c <= 50, "n_c", scenario_limits::n_c_refusal(p.n_c, 50, l_u, 7, 1, l_u));
  }
  require(finite(p.eta_z) && p.eta_z >= 0, "eta_z", "must be finite and >= 0");
  require(finite(p.eta_u) && p.eta_u >= 0, "eta_u", "must be finite and >= 0");
  require(p.eta_z + p.eta_u > 0, "eta_u", "eta_z + eta_u must be > 0");
  require(finite(p.eta_Theta) && p.eta_Theta > 0, "eta_Theta", "must be finite and > 0 (P_0 = 1/eta_Theta I)");
  require(p.k_w >= 0, "k_w", "must be >= 0");
  if (p.H_override) {
    require(p.H_override->rows() == kPerformanceDim && p.H_override->cols() == control_dim(p), "H",
            "must be 7 x l_u (l_u = " + std::to_string(control_dim(p)) + ")");
    require(finite(*p.H_override), "H", "must be finite");
  }
  // The thruster variant has no CMGs; wheels given with it would be silently ignored by the plant.
  if (p.variant == Variant::Thrusters) {
    require(p.wheels.empty(), "wheels", "must be empty for plant \"thrusters\" (it has no CMGs)");
    require(p.initial_gimbal_deg.empty(), "initial_gimbal_deg", "must be empty for plant \"thrusters\" (it has no CMGs)");
    require(p.initial_gimbal_offset_rad.empty(), "initial_gimbal_offset_rad",
            "must be empty for plant \"thrusters\" (it has no CMGs)");
  }
  {
    const double tau = p.options.gimbal_servo_time_constant_s;
    require(finite(tau) && tau >= 0, "options.gimbal_servo_time_constant_s", "must be finite and >= 0 (0 = off)");
    require(tau == 0 || p.variant == Variant::Cmg, "options.gimbal_servo_time_constant_s",
            "must be 0 for plant \"thrusters\" (it has no gimbals)");
  }
}

std::vector<std::string> builtin_names(const Parameters&) {
  return {"nominal",     "angle-sweep", "slew",      "inertia-grid", "rotated-inertia",
          "passthrough", "gimbal-lock", "gimbal-lock-delta", "thrusters", "misalignment"};
}

std::optional<Scenario> builtin(const Parameters&, const std::string& name) {
  Scenario s;
  s.name = name;
  Parameters p;
  p.wheels = nominal_wheels();
  p.initial_gimbal_deg = {0, 0, 0, 0};
  s.initial_attitude = {Eigen::Vector3d(1, 0, 0), 0};
  s.command_attitude = {Eigen::Vector3d(1, 1, 1), -150};
  const double noise_std = 0.1;  // N(0, 0.01 I₃) rad²/s² (docs/MODEL.md §7)
  if (name == "nominal") {
    s.description = "Rest-to-rest, R_C = R(-150 deg, [1 1 1]), no noise, 50 s (A, VI.C; A-10).";
  } else if (name == "angle-sweep") {
    s.description = "One point of the angle sweep: R_C = R(120 deg, [1 1 1]), noisy omega, 50 s.";
    s.command_attitude = {Eigen::Vector3d(1, 1, 1), 120};
    p.omega_noise_std_rad_s = noise_std;
  } else if (name == "slew") {
    s.description = "Tracking: R_C(0) = I, omega_C = 0.18 e2 rad/s on [0.5 s, 15 s), 50 s (A, VI.D.2).";
    s.command_attitude = {Eigen::Vector3d(1, 0, 0), 0};
    s.command_rate = {RateSegment{0.5, 15.0, Eigen::Vector3d(0, 0.18, 0)}};
  } else if (name == "inertia-grid") {
    s.description = "One point of the inertia grid: J_B = diag(20, 15, 10), noisy omega, 50 s.";
    p.J_B_kgm2 = Eigen::Vector3d(20, 15, 10).asDiagonal();
    p.omega_noise_std_rad_s = noise_std;
  } else if (name == "rotated-inertia") {
    s.description = "One point of the rotated-inertia sweep: J_B rotated by 45 deg about [1 1 1], noisy, 300 s.";
    p.inertia_rotation = {Eigen::Vector3d(1, 1, 1), 45};
    p.omega_noise_std_rad_s = noise_std;
    s.duration_s = 300;
  } else if (name == "passthrough") {
    s.description = "Singularity passthrough: J_B = diag(30, 22, 15), no noise, 50 s (A, VI.D.4).";
    p.J_B_kgm2 = Eigen::Vector3d(30, 22, 15).asDiagonal();
  } else if (name == "gimbal-lock") {
    s.description = "Gimbal angles at t = 0: [-90, 90, -90, 90] deg, R_C = R(-150 deg, e3), 400 s (A, VI.D.5).";
    p.initial_gimbal_deg = {-90, 90, -90, 90};
    s.command_attitude = {Eigen::Vector3d(0, 0, 1), -150};
    s.duration_s = 400;
  } else if (name == "gimbal-lock-delta") {
    s.description =
        "gimbal-lock with theta_1(0) moved by delta = 1e-6 rad (initial_gimbal_offset_rad = [delta, 0, 0, 0]): the escape "
        "from the singular start is set by delta, not by rounding (ERRATA A-13).";
    p.initial_gimbal_deg = {-90, 90, -90, 90};
    p.initial_gimbal_offset_rad = {1e-6, 0, 0, 0};
    s.command_attitude = {Eigen::Vector3d(0, 0, 1), -150};
    s.duration_s = 400;
  } else if (name == "thrusters") {
    s.description = "Thruster variant of gimbal-lock: tau = u, R_C = R(-150 deg, e3), 400 s (A, VI.D.6; A-7).";
    p.variant = Variant::Thrusters;
    p.wheels.clear();
    p.initial_gimbal_deg.clear();
    s.command_attitude = {Eigen::Vector3d(0, 0, 1), -150};
    s.duration_s = 400;
  } else if (name == "misalignment") {
    s.description = "One point of the misalignment sweep: delta = 10 deg about [1 1 1], noisy, 50 s (A.39).";
    p.misalignment = {Eigen::Vector3d(1, 1, 1), 10};
    p.omega_noise_std_rad_s = noise_std;
  } else {
    return std::nullopt;
  }
  s.system = p;
  return s;
}

json noise_json(const Parameters& p) {
  return {{"omega_noise_std_rad_s", p.omega_noise_std_rad_s},
          {"samples", "in the trace: omega_meas_i_rad_s - omega_i_rad_s"}};
}

json errata_json(const Scenario& s, const Parameters& p, const std::string& integrator_tolerance) {
  const ErrataOptions& e = p.options;
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.17g", s.duration_s);
  char tau[32];
  std::snprintf(tau, sizeof tau, "%.17g", e.gimbal_servo_time_constant_s);
  const std::string servo =
      "options.gimbal_servo_time_constant_s = " + std::string(tau) +
      (e.gimbal_servo_time_constant_s > 0
           ? " (s): gimbal-rate servo dw/dt = (u_k - w)/tau_g, dtheta/dt = w, B_CMG w in (A.12); "
             "options.gimbal_servo_B1_term = " + to_string(e.gimbal_servo_B1_term) +
                 (e.gimbal_servo_B1_term == GimbalServoB1Term::Kept ? " (B1 dw/dt in (A.12))"
                                                                    : " (B1 dw/dt dropped: the servo's lag only)")
           : " (off: the B1 du/dt term of (A.12) is dropped, as in the paper; options.gimbal_servo_B1_term = " +
                 to_string(e.gimbal_servo_B1_term) + " not used)");
  return {
      {"A-1", "options.covariance_update = " + to_string(e.covariance_update)},
      {"A-2", "options.control_term = " + to_string(e.control_term)},
      {"A-3", "options.Theta_for_control = " + to_string(e.Theta_for_control)},
      {"A-4", std::string("options.adapt_during_wait = ") + (e.adapt_during_wait ? "true" : "false")},
      {"A-5", "fixed: Theta = vec[P_1 ... P_nc Q_1 ... Q_nc], column-major, so Phi_k Theta_k = [P_1 ... Q_nc] phi_k"},
      {"A-6", "fixed: (R_z + R_u)^-1 read as (eta_z + eta_u)^-1 I_{l_z}"},
      {"A-7", "options.thruster_h_sign = " + to_string(e.thruster_h_sign) +
                  (p.variant == Variant::Cmg ? " (not used: cmg plant)" : "")},
      {"A-8", "fixed: the equations (A.32), (A.13-A.15) govern the torque directions, not the text of Fig. 5"},
      {"A-10", "duration_s = " + std::string(duration) + ", integrator tolerance " + integrator_tolerance +
                   ", noise: see noise"},
      {"A-11", "fixed: literal (A.39): O_i replaced by O_i' = R(delta, e')^T O_i in the plant; J_B and r_i "
               "unchanged; the sensors measure the plant's state"},
      {"A-14", servo},
  };
}

std::string to_string(Variant v) {
  switch (v) {
    case Variant::Cmg: return "cmg";
    case Variant::Thrusters: return "thrusters";
  }
  return "?";
}
std::string to_string(ControlTerm c) {
  switch (c) {
    case ControlTerm::Filtered: return "filtered";
    case ControlTerm::Unfiltered: return "unfiltered";
  }
  return "?";
}
std::string to_string(ThetaForControl t) {
  switch (t) {
    case ThetaForControl::Printed: return "printed";
    case ThetaForControl::Updated: return "updated";
  }
  return "?";
}
std::string to_string(GimbalServoB1Term b) {
  switch (b) {
    case GimbalServoB1Term::Kept: return "kept";
    case GimbalServoB1Term::Dropped: return "dropped";
  }
  return "?";
}
std::string to_string(ThrusterHSign h) {
  switch (h) {
    case ThrusterHSign::Corrected: return "corrected";
    case ThrusterHSign::Printed: return "printed";
  }
  return "?";
}

}  // namespace rcac::sgcmg
