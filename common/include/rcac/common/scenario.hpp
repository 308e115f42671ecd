// A scenario: every input of a closed-loop run of System A, in double.
//
// Inputs are doubles on purpose: each is exactly representable in binary, so the double, long
// double and multiprecision paths start from the same numbers (Boost.Math's rule for test data).
// Derived quantities (radians, unit axes, R_C) are computed in each path's own precision.
#pragma once

#include "rcac/common/errors.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcac {

enum class PlantKind { Cmg, Thrusters };

// ---- The errata options of SPEC section 9 (docs/ERRATA.md), each with its default. ----
/// how (A.31) is evaluated.
enum class CovarianceUpdate {
  Literal,    ///< P − (P Φᵀ) Γ⁻¹ (Φ P), as printed; unstable in double.
  Symmetric,  ///< P − U Γ⁻¹ Uᵀ with U = P Φᵀ, then P ← ½ (P + Pᵀ). Default.
  Joseph,     ///< (I − K Φ) P (I − K Φ)ᵀ + K W⁻¹ Kᵀ, K = U Γ⁻¹.
};
/// the control term of the cost (A.29).
enum class ControlTerm {
  Filtered,    ///< (Φ_f Θ)ᵀ R_u (Φ_f Θ): (A.30–A.31) are then its exact minimizer. Default.
  Unfiltered,  ///< (Φ Θ)ᵀ R_u (Φ Θ) as printed, minimized exactly with a stacked regressor.
};
/// which Θ computes u_k.
enum class ThetaForControl {
  Printed,  ///< u_k = Φ_k Θ_k (A.25). Default.
  Updated,  ///< u_k = Φ_k Θ_{k+1} (Θ updated with z_k first).
};
/// sign of the thruster target model.
enum class ThrusterHSign {
  Corrected,  ///< H = [I₃; I₃; 0], the plant's sign. Default.
  Printed,    ///< H = [−I₃; −I₃; 0] as printed.
};

struct ErrataOptions {
  CovarianceUpdate covariance_update = CovarianceUpdate::Symmetric;
  ControlTerm control_term = ControlTerm::Filtered;
  ThetaForControl theta_for_control = ThetaForControl::Printed;
  bool adapt_during_wait = true;                                     // update Θ for k < k_w
  ThrusterHSign thruster_h_sign = ThrusterHSign::Corrected;
  // A-5 (column-major vec), A-6 ((η_z + η_u)⁻¹ I_{l_z}), A-8 (equations govern), A-11 (literal
  // misalignment) have a single reading and are recorded in every manifest, not switchable.
};

/// One SGCMG (A.6): J_i = diag(α_i, β_i, β_i) in its gimbal frame.
struct Wheel {
  double alpha_kgm2 = 0.02;
  double beta_kgm2 = 0.012;
  double mass_kg = 0.001;
  double spin_rad_s = 600;  // ν_i
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

/// The commanded angular velocity ω_C (command frame components) is omega_rad_s on
/// [t_start_s, t_end_s); both times must be whole numbers of samples.
struct RateSegment {
  double t_start_s = 0;
  double t_end_s = 0;
  Eigen::Vector3d omega_rad_s = Eigen::Vector3d::Zero();
};

/// A rotation given as R(angle, axis) (A.33); the axis is normalized in the working precision.
struct AxisAngle {
  Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 1);
  double angle_deg = 0;
};

struct Scenario {
  std::string name = "nominal";
  std::string description;
  PlantKind plant = PlantKind::Cmg;

  // ---- Plant (SPEC 2) ----
  Eigen::Matrix3d J_B_kgm2 = Eigen::Vector3d(10, 25.0 / 3.0, 5).asDiagonal();
  AxisAngle inertia_rotation;  ///< J_B ← R(θ,e)ᵀ J_B R(θ,e) (rotated-inertia); angle 0 = none
  std::vector<Wheel> wheels;   ///< pyramid order 1..4 (A.32)
  double face_angle_deg = 54;  ///< β of the pyramid
  AxisAngle misalignment;      ///< (A.39) O_i' = R(θ', e')ᵀ O_i; angle 0 = none
  Eigen::Vector3d disturbance_torque_Nm = Eigen::Vector3d::Zero();

  // ---- Initial state (SPEC 7) ----
  AxisAngle initial_attitude;  ///< R_B(0)
  Eigen::Vector3d initial_omega_rad_s = Eigen::Vector3d::Zero();
  std::vector<double> initial_gimbal_deg;  ///< θ(0), one per wheel

  // ---- Command (A.16) ----
  AxisAngle command_attitude;  ///< R_C(0)
  std::vector<RateSegment> command_rate;

  // ---- Measurement noise on ω (SPEC 3, A-10) ----
  double omega_noise_std_rad_s = 0;  ///< per-axis standard deviation; 0 = no noise
  std::uint64_t noise_seed = 1;

  // ---- RCAC (SPEC 4) ----
  double sample_time_s = 0.1;
  int n_c = 2;
  double eta_z = 1, eta_u = 1, eta_theta = 0.01;
  int k_w = 5;
  Eigen::Vector3d a = Eigen::Vector3d(1, 2, 3);  ///< a_1, a_2, a_3 of (A.21–A.22)
  std::optional<Eigen::MatrixXd> H_override;     ///< else (A.35) or the A-7 thruster H

  // ---- Run ----
  double duration_s = 50;
  double omega_divergence_bound_rad_s = 10;  ///< |ω| above this stops the run as diverged
  /// Integrator tolerance (relative and absolute, per component); 0 = the path's default.
  double integrator_tolerance = 0;

  ErrataOptions options;
};

/// Number of sample intervals N = duration / T_s (validated to be whole). Samples are k = 0..N.
int sample_intervals(const Scenario& s);
/// Index of the sample nearest t (validated to be a whole number of samples by validate()).
int sample_index(const Scenario& s, double t_s, const std::string& field);
/// Number of controls l_u.
int control_dim(const Scenario& s);
/// l_z = 7 (A.23).
constexpr int kPerformanceDim = 7;

/// The target model H of (A.35), or the thruster H of A-7, or the override (l_z × l_u).
Eigen::MatrixXd target_model_H(const Scenario& s);

/// Throws InputError naming the first invalid field.
void validate(const Scenario& s);

/// Built-in scenarios of SPEC section 7 (sweeps as one representative point).
std::vector<std::string> builtin_scenario_names();
Scenario builtin_scenario(const std::string& name);  // throws InputError("scenario", ...)

/// Names used in manifests and scenario files.
std::string to_string(PlantKind);
std::string to_string(CovarianceUpdate);
std::string to_string(ControlTerm);
std::string to_string(ThetaForControl);
std::string to_string(ThrusterHSign);

}  // namespace rcac
