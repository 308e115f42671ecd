// Fixed-size types of System A in the fast path (double precision, no heap storage).
#pragma once

#include <Eigen/Dense>

namespace rcac::fast::sgcmg {

constexpr int kWheels = 4;  ///< the pyramid (A.32); validate() requires exactly 4
constexpr int kLz = 7;      ///< l_z (A.23)
constexpr int kMaxLu = 4;   ///< l_u: 4 gimbal rates or 3 thruster torques

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat34 = Eigen::Matrix<double, 3, kWheels>;
using Vec7 = Eigen::Matrix<double, kLz, 1>;
/// State of the CMG plant: [vec R_B (9, column-major); ω (3); θ (4)].
using CmgState = Eigen::Matrix<double, 16, 1>;
/// State of the thruster plant: [vec R_B (9); ω (3)].
using ThrusterState = Eigen::Matrix<double, 12, 1>;
/// A control u_k (l_u ≤ 4) or gimbal angles θ, stored inline (fixed maximum size, no heap).
using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLu, 1>;  // = reference::sgcmg::SmallVec<double>

}  // namespace rcac::fast::sgcmg
