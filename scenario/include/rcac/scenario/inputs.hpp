// Input types shared by every system's part of a scenario.
//
// Inputs are doubles on purpose: each is exactly representable in binary, so the double, long
// double and multiprecision paths start from the same numbers (Boost.Math's rule for test data).
// Derived quantities (radians, unit axes, R_C) are computed in each path's own precision.
#pragma once

#include "rcac/common/errors.hpp"

#include <Eigen/Dense>

#include <string>

namespace rcac {

/// A rotation given as R(angle, axis) (A.33); the axis is normalized in the working precision.
struct AxisAngle {
  Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 1);
  double angle_deg = 0;
};

/// The commanded angular velocity ω_C (command frame components) is omega_rad_s on
/// [t_start_s, t_end_s); both times must be whole numbers of samples.
struct RateSegment {
  double t_start_s = 0;
  double t_end_s = 0;
  Eigen::Vector3d omega_rad_s = Eigen::Vector3d::Zero();
};

/// A-1 (docs/ERRATA.md): how the covariance update of recursive least squares is evaluated.
/// Used by every system whose controller is an RLS (reference/rls.hpp).
enum class CovarianceUpdate {
  Literal,    ///< P − (P Ψᵀ) Γ⁻¹ (Ψ P), as printed; loses digits in double.
  Symmetric,  ///< P − U Γ⁻¹ Uᵀ with U = P Ψᵀ, then P ← ½ (P + Pᵀ). Default.
  Joseph,     ///< (I − K Ψ) P (I − K Ψ)ᵀ + K W⁻¹ Kᵀ, K = U Γ⁻¹.
};
std::string to_string(CovarianceUpdate);

}  // namespace rcac
