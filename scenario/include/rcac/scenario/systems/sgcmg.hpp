// System A's part of a scenario: the bus with a pyramid of four SGCMGs, or its thruster variant
// (docs/MODEL.md §2–§4; Zhao, Cruz, Bernstein 2019), with the RCAC tuning and the errata options
// A-1… of docs/ERRATA.md.
#pragma once

#include "rcac/scenario/inputs.hpp"
#include "rcac/scenario/schema.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace rcac {
struct Scenario;
}

namespace rcac::sgcmg {

/// The two variants of System A.
enum class Variant {
  Cmg,        ///< bus + four SGCMGs, u = gimbal rates (A.11)
  Thrusters,  ///< bus only, u = torque (A, VI.D.6)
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
/// with the gimbal-rate servo on, whether (A.12)'s B₁ẇ term is in the dynamics.
enum class GimbalServoB1Term {
  Kept,     ///< J ω̇ + … = B_CMG w + B₁ ẇ + τ: h_I of (A.B25) conserved. Default.
  Dropped,  ///< the servo's lag only (B_CMG w, no B₁ ẇ): separates the two effects of the servo.
};
/// sign of the thruster target model.
enum class ThrusterHSign {
  Corrected,  ///< H = [I₃; I₃; 0], the plant's sign. Default.
  Printed,    ///< H = [−I₃; −I₃; 0] as printed.
};

struct ErrataOptions {
  CovarianceUpdate covariance_update = CovarianceUpdate::Symmetric;
  ControlTerm control_term = ControlTerm::Filtered;
  ThetaForControl Theta_for_control = ThetaForControl::Printed;
  bool adapt_during_wait = true;                                     // update Θ for k < k_w
  ThrusterHSign thruster_h_sign = ThrusterHSign::Corrected;
  /// the dropped B₁u̇ term of (A.12). 0 (default): dropped, as in the paper (u held, u̇ = 0).
  /// τ_g > 0 (s): the gimbal-rate loop is a first-order servo ẇ = (u_k − w)/τ_g, θ̇ = w, and the
  /// dynamics keep B₁ẇ (docs/MODEL.md §2).
  double gimbal_servo_time_constant_s = 0;
  GimbalServoB1Term gimbal_servo_B1_term = GimbalServoB1Term::Kept;  // A-14, with the servo on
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

/// l_z = 7 (A.23).
constexpr int kPerformanceDim = 7;

struct Parameters {
  Variant variant = Variant::Cmg;  ///< JSON key "plant"

  // ---- Plant (docs/MODEL.md §2) ----
  Eigen::Matrix3d J_B_kgm2 = Eigen::Vector3d(10, 25.0 / 3.0, 5).asDiagonal();
  AxisAngle inertia_rotation;  ///< J_B ← R(ψ,e)ᵀ J_B R(ψ,e) (rotated-inertia); angle 0 = none
  std::vector<Wheel> wheels;   ///< pyramid order 1..4 (A.32)
  double face_angle_deg = 54;  ///< β of the pyramid
  AxisAngle misalignment;      ///< (A.39) O_i' = R(δ, e')ᵀ O_i; angle 0 = none
  Eigen::Vector3d disturbance_torque_Nm = Eigen::Vector3d::Zero();
  std::vector<double> initial_gimbal_deg;  ///< gimbal angles θ(0), one per wheel
  /// Added to θ(0) after the conversion to rad, in the working precision, so that an offset far
  /// below the resolution of a degree value (e.g. δ = 1e-30 rad in mp50) is exact; empty = none.
  /// The gimbal-lock-delta family: [δ, 0, 0, 0] (ERRATA A-13).
  std::vector<double> initial_gimbal_offset_rad;

  // ---- Measurement noise on ω (docs/MODEL.md §3, A-10) ----
  double omega_noise_std_rad_s = 0;  ///< per-axis standard deviation; 0 = no noise

  // ---- RCAC (docs/MODEL.md §4) ----
  int n_c = 2;
  double eta_z = 1, eta_u = 1, eta_Theta = 0.01;  ///< R_z = η_z I, R_u = η_u I, R_Θ = η_Θ I
  int k_w = 5;
  std::optional<Eigen::MatrixXd> H_override;  ///< else (A.35) or the A-7 thruster H

  ErrataOptions options;
};

/// Number of controls l_u: 4 gimbal rates, or 3 thruster torques.
int control_dim(const Parameters& p);
/// The target model H of (A.35), or the thruster H of A-7, or the override (l_z × l_u).
Eigen::MatrixXd target_model_H(const Parameters& p);

/// Throws InputError naming the first invalid field of this part (the common part is checked by
/// rcac::validate).
void validate(const Scenario& s, const Parameters& p);

/// Built-in scenarios of docs/MODEL.md §7 (sweeps as one representative point).
/// (The Parameters argument selects the system, so the registry can call every system alike.)
std::vector<std::string> builtin_names(const Parameters&);
/// The built-in scenario `name`, or nullopt if it is not one of this system's.
std::optional<Scenario> builtin(const Parameters&, const std::string& name);

/// The scenario-file schema of this part: the reader, the writer and docs/SCENARIO_FORMAT.md's key
/// list all come from this one table (scenario/src/systems/sgcmg.cpp).
const std::vector<schema::Field<Parameters>>& fields(const Parameters&);

/// The errata block of a result's manifest: every A-item and how this run reads it.
nlohmann::json errata_json(const Scenario& s, const Parameters& p, const std::string& integrator_tolerance);
/// The system's part of a manifest's noise block (the algorithm and the seed are common).
nlohmann::json noise_json(const Parameters& p);

std::string to_string(Variant);
std::string to_string(ControlTerm);
std::string to_string(ThetaForControl);
std::string to_string(ThrusterHSign);
std::string to_string(GimbalServoB1Term);

}  // namespace rcac::sgcmg

namespace rcac::sgcmg {
/// The name of System A in scenario files and manifests.
constexpr const char* system_name_of(const Parameters&) { return "sgcmg"; }
}  // namespace rcac::sgcmg
