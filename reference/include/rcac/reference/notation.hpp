// Notation of the reference path: how the symbols of the papers are spelled in the code.
// (docs/MODEL.md states the equations; docs/EQUATIONS.md maps each to its functions and tests.)
//
//   paper        code                     meaning, unit
//   R_B          R_B                      bus attitude: bus-frame components → inertial (A.1)
//   ω            omega_rad_s, omega       bus angular velocity, bus frame, rad/s
//   θ            gimbal_angle(_rad)       gimbal angles of the SGCMGs, rad (System A)
//   u            u                        control: gimbal rates rad/s (System A CMG), torque N·m
//                                         (thrusters), desired torque N·m (System B)
//   R_C, ω_C     R_C, omega_C             command frame and rate (A.16)
//   R̃, ω̃         R_tilde, omega_tilde     attitude and rate errors (A.18, A.20)
//   S, s, z      S, s, z                  (A.21), (A.22), performance variable (A.23) / (B.39)
//   a_i, A       a                        weights of S and s, A = diag(a)
//   Θ            Theta                    RCAC parameter vector, vec[P_1 … P_nc Q_1 … Q_nc] (A.27, A-5)
//   l_Θ          Theta_dim()              its length, l_u n_c (l_u + l_z)
//   η_Θ          eta_Theta                R_Θ = η_Θ I, P₀ = R_Θ⁻¹
//   φ_k, Φ_k     phi, regressor_matrix    regressor (A.26) and φᵀ ⊗ I_{l_u}
//   Φ_f, u_f     Phi_f, u_f               filtered regressor and control (A.34)
//   P_k          P                        RLS covariance (A.31)
//   H            H                        target model G_f(q) = H/q (A.34–A.35)
//   J, J_B, J_i  J, J_B, J_i              spacecraft, bus, wheel inertias, kg·m² (A.6, A.9–A.10)
//   α_i, β_i, ν_i alpha, beta, nu         wheel inertias kg·m², spin rate rad/s (A.6)
//   O_i, C_i     O, C                     gimbal orientation and mounting (A.32)
//   B₁, B₂, B_CMG B1, B2, B_cmg           input matrices (A.13–A.15)
//   φ_eig        phi_eig_deg              eigenangle of R̃ (A.36), deg (not φ_k!)
//
// Θ and θ are different things; so are φ_k (regressor) and φ_eig (eigenangle), which the code
// always spells phi and phi_eig. Units are in names (_rad, _rad_s, _deg, _s, _kgm2, _Nm) wherever
// a quantity crosses a file boundary.
#pragma once
