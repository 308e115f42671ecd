#include "rcac/common/scenario.hpp"

#include <cmath>
#include <sstream>

namespace rcac {
namespace {

std::vector<Wheel> nominal_wheels() {
  // SPEC 2, nominal parameters (A, VI.C): r_1..r_4 on the bus axes, 0.1 m out.
  const Eigen::Vector3d r[4] = {{0, 0.1, 0}, {-0.1, 0, 0}, {0, -0.1, 0}, {0.1, 0, 0}};
  std::vector<Wheel> w(4);
  for (int i = 0; i < 4; ++i) w[i].position_m = r[i];
  return w;
}

bool finite(double x) { return std::isfinite(x); }
bool finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

void require(bool ok, const std::string& field, const std::string& reason) {
  if (!ok) throw InputError(field, reason);
}

void validate_axis(const AxisAngle& r, const std::string& field) {
  require(finite(r.angle_deg), field + ".angle_deg", "must be finite");
  require(finite(r.axis), field + ".axis", "must be finite");
  require(r.axis.norm() > 0, field + ".axis", "must be non-zero");
}

bool whole_samples(double t_s, double Ts) {
  const double k = t_s / Ts;
  return std::abs(k - std::round(k)) <= 1e-9 * std::max(1.0, std::abs(k));
}

}  // namespace

int sample_intervals(const Scenario& s) { return sample_index(s, s.duration_s, "duration_s"); }

int sample_index(const Scenario& s, double t_s, const std::string& field) {
  require(finite(t_s), field, "must be finite");
  require(whole_samples(t_s, s.sample_time_s), field, "is not a whole number of samples of sample_time_s");
  const double k = std::round(t_s / s.sample_time_s);
  require(k < 1e8, field, "needs more than 1e8 samples");
  return static_cast<int>(k);
}

int control_dim(const Scenario& s) {
  return s.plant == PlantKind::Cmg ? static_cast<int>(s.wheels.size()) : 3;
}

Eigen::MatrixXd target_model_H(const Scenario& s) {
  if (s.H_override) return *s.H_override;
  if (s.plant == PlantKind::Cmg) {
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
  const double sign = s.options.thruster_h_sign == ThrusterHSign::Corrected ? 1.0 : -1.0;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(7, 3);
  H.topRows(3) = sign * Eigen::Matrix3d::Identity();
  H.middleRows(3, 3) = sign * Eigen::Matrix3d::Identity();
  return H;
}

void validate(const Scenario& s) {
  // Inertia: finite, symmetric, positive definite, principal moments satisfy the triangle inequality.
  require(finite(Eigen::MatrixXd(s.J_B_kgm2)), "J_B_kgm2", "must be finite");
  const double scale = s.J_B_kgm2.cwiseAbs().maxCoeff();
  require(scale > 0, "J_B_kgm2", "is zero");
  require((s.J_B_kgm2 - s.J_B_kgm2.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale, "J_B_kgm2",
          "is not symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(s.J_B_kgm2);
  const Eigen::Vector3d lam = es.eigenvalues();  // ascending
  require(lam(0) > 0, "J_B_kgm2", "is not positive definite");
  require(lam(0) + lam(1) >= lam(2) * (1 - 1e-12), "J_B_kgm2",
          "is not a physical inertia (principal moments violate the triangle inequality)");
  validate_axis(s.inertia_rotation, "inertia_rotation");

  if (s.plant == PlantKind::Cmg) {
    require(s.wheels.size() == 4, "wheels", "the pyramid (A.32) needs exactly 4 wheels");
    for (size_t i = 0; i < s.wheels.size(); ++i) {
      const Wheel& w = s.wheels[i];
      const std::string f = "wheels[" + std::to_string(i) + "]";
      require(finite(w.alpha_kgm2) && w.alpha_kgm2 > 0, f + ".alpha_kgm2", "must be finite and > 0");
      require(finite(w.beta_kgm2) && w.beta_kgm2 > 0, f + ".beta_kgm2", "must be finite and > 0");
      require(w.alpha_kgm2 <= 2 * w.beta_kgm2, f + ".alpha_kgm2",
              "diag(alpha, beta, beta) is not a physical inertia (needs alpha <= 2 beta)");
      require(finite(w.mass_kg) && w.mass_kg >= 0, f + ".mass_kg", "must be finite and >= 0");
      require(finite(w.spin_rad_s) && w.spin_rad_s > 0, f + ".spin_rad_s", "must be finite and > 0");
      require(finite(Eigen::MatrixXd(w.position_m)), f + ".position_m", "must be finite");
    }
    require(s.initial_gimbal_deg.size() == s.wheels.size(), "initial_gimbal_deg",
            "needs one angle per wheel");
    for (double g : s.initial_gimbal_deg) require(finite(g), "initial_gimbal_deg", "must be finite");
    require(finite(s.face_angle_deg), "face_angle_deg", "must be finite");
    validate_axis(s.misalignment, "misalignment");
  }
  require(finite(Eigen::MatrixXd(s.disturbance_torque_Nm)), "disturbance_torque_Nm", "must be finite");
  validate_axis(s.initial_attitude, "initial_attitude");
  require(finite(Eigen::MatrixXd(s.initial_omega_rad_s)), "initial_omega_rad_s", "must be finite");
  validate_axis(s.command_attitude, "command_attitude");

  require(finite(s.sample_time_s) && s.sample_time_s > 0, "sample_time_s", "must be finite and > 0");
  require(finite(s.duration_s) && s.duration_s > 0, "duration_s", "must be finite and > 0");
  sample_intervals(s);
  double previous_end = -INFINITY;
  for (size_t i = 0; i < s.command_rate.size(); ++i) {
    const RateSegment& seg = s.command_rate[i];
    const std::string f = "command_rate[" + std::to_string(i) + "]";
    require(finite(Eigen::MatrixXd(seg.omega_rad_s)), f + ".omega_rad_s", "must be finite");
    require(seg.t_start_s >= 0, f + ".t_start_s", "must be >= 0");
    require(seg.t_end_s > seg.t_start_s, f + ".t_end_s", "must be after t_start_s");
    require(seg.t_start_s >= previous_end, f + ".t_start_s", "segments must be in order and not overlap");
    sample_index(s, seg.t_start_s, f + ".t_start_s");
    sample_index(s, seg.t_end_s, f + ".t_end_s");
    previous_end = seg.t_end_s;
  }

  require(finite(s.omega_noise_std_rad_s) && s.omega_noise_std_rad_s >= 0, "omega_noise_std_rad_s",
          "must be finite and >= 0");
  require(s.n_c >= 1 && s.n_c <= 50, "n_c", "must be an integer in [1, 50]");
  require(finite(s.eta_z) && s.eta_z >= 0, "eta_z", "must be finite and >= 0");
  require(finite(s.eta_u) && s.eta_u >= 0, "eta_u", "must be finite and >= 0");
  require(s.eta_z + s.eta_u > 0, "eta_u", "eta_z + eta_u must be > 0");
  require(finite(s.eta_theta) && s.eta_theta > 0, "eta_theta", "must be finite and > 0 (P_0 = 1/eta_theta I)");
  require(s.k_w >= 0, "k_w", "must be >= 0");
  require(finite(Eigen::MatrixXd(s.a)), "a", "must be finite");
  require(s.a.minCoeff() > 0, "a", "a_1, a_2, a_3 must be positive");
  require(s.a(0) != s.a(1) && s.a(0) != s.a(2) && s.a(1) != s.a(2), "a", "a_1, a_2, a_3 must be distinct");
  if (s.H_override) {
    require(s.H_override->rows() == kPerformanceDim && s.H_override->cols() == control_dim(s), "H",
            "must be 7 x l_u (l_u = " + std::to_string(control_dim(s)) + ")");
    require(finite(*s.H_override), "H", "must be finite");
  }
  require(finite(s.omega_divergence_bound_rad_s) && s.omega_divergence_bound_rad_s > 0,
          "omega_divergence_bound_rad_s", "must be finite and > 0");
  require(finite(s.integrator_tolerance) && s.integrator_tolerance >= 0 && s.integrator_tolerance < 1,
          "integrator_tolerance", "must be in [0, 1) (0 = default of the path)");
}

std::vector<std::string> builtin_scenario_names() {
  return {"nominal",     "angle-sweep", "slew",       "inertia-grid", "rotated-inertia",
          "passthrough", "gimbal-lock", "thrusters",  "misalignment"};
}

Scenario builtin_scenario(const std::string& name) {
  Scenario s;
  s.name = name;
  s.wheels = nominal_wheels();
  s.initial_gimbal_deg = {0, 0, 0, 0};
  s.initial_attitude = {Eigen::Vector3d(1, 0, 0), 0};
  s.command_attitude = {Eigen::Vector3d(1, 1, 1), -150};
  const double noise_std = 0.1;  // N(0, 0.01 I₃) rad²/s² (SPEC 7)
  if (name == "nominal") {
    s.description = "Rest-to-rest, R_C = R(-150 deg, [1 1 1]), no noise, 50 s (A, VI.C; A-10).";
  } else if (name == "angle-sweep") {
    s.description = "One point of the angle sweep: R_C = R(120 deg, [1 1 1]), noisy omega, 50 s.";
    s.command_attitude = {Eigen::Vector3d(1, 1, 1), 120};
    s.omega_noise_std_rad_s = noise_std;
  } else if (name == "slew") {
    s.description = "Tracking: R_C(0) = I, omega_C = 0.18 e2 rad/s on [0.5 s, 15 s), 50 s (A, VI.D.2).";
    s.command_attitude = {Eigen::Vector3d(1, 0, 0), 0};
    s.command_rate = {RateSegment{0.5, 15.0, Eigen::Vector3d(0, 0.18, 0)}};
  } else if (name == "inertia-grid") {
    s.description = "One point of the inertia grid: J_B = diag(20, 15, 10), noisy omega, 50 s.";
    s.J_B_kgm2 = Eigen::Vector3d(20, 15, 10).asDiagonal();
    s.omega_noise_std_rad_s = noise_std;
  } else if (name == "rotated-inertia") {
    s.description = "One point of the rotated-inertia sweep: J_B rotated by 45 deg about [1 1 1], noisy, 300 s.";
    s.inertia_rotation = {Eigen::Vector3d(1, 1, 1), 45};
    s.omega_noise_std_rad_s = noise_std;
    s.duration_s = 300;
  } else if (name == "passthrough") {
    s.description = "Singularity passthrough: J_B = diag(30, 22, 15), no noise, 50 s (A, VI.D.4).";
    s.J_B_kgm2 = Eigen::Vector3d(30, 22, 15).asDiagonal();
  } else if (name == "gimbal-lock") {
    s.description = "theta(0) = [-90, 90, -90, 90] deg, R_C = R(-150 deg, e3), 400 s (A, VI.D.5).";
    s.initial_gimbal_deg = {-90, 90, -90, 90};
    s.command_attitude = {Eigen::Vector3d(0, 0, 1), -150};
    s.duration_s = 400;
  } else if (name == "thrusters") {
    s.description = "Thruster variant of gimbal-lock: tau = u, R_C = R(-150 deg, e3), 400 s (A, VI.D.6; A-7).";
    s.plant = PlantKind::Thrusters;
    s.wheels.clear();
    s.initial_gimbal_deg.clear();
    s.command_attitude = {Eigen::Vector3d(0, 0, 1), -150};
    s.duration_s = 400;
  } else if (name == "misalignment") {
    s.description = "One point of the misalignment sweep: theta' = 10 deg about [1 1 1], noisy, 50 s (A.39).";
    s.misalignment = {Eigen::Vector3d(1, 1, 1), 10};
    s.omega_noise_std_rad_s = noise_std;
  } else {
    std::ostringstream known;
    for (const auto& n : builtin_scenario_names()) known << ' ' << n;
    throw InputError("scenario", "unknown built-in scenario '" + name + "' (known:" + known.str() + ")");
  }
  return s;
}

std::string to_string(PlantKind k) { return k == PlantKind::Cmg ? "cmg" : "thrusters"; }
std::string to_string(CovarianceUpdate c) {
  switch (c) {
    case CovarianceUpdate::Literal: return "literal";
    case CovarianceUpdate::Symmetric: return "symmetric";
    case CovarianceUpdate::Joseph: return "joseph";
  }
  return "?";
}
std::string to_string(ControlTerm c) { return c == ControlTerm::Filtered ? "filtered" : "unfiltered"; }
std::string to_string(ThetaForControl t) { return t == ThetaForControl::Printed ? "printed" : "updated"; }
std::string to_string(ThrusterHSign h) { return h == ThrusterHSign::Corrected ? "corrected" : "printed"; }

}  // namespace rcac
