"""An independent NumPy implementation of System A's plant and of one RCAC step.

Written from the equations of docs/MODEL.md (§2 plant, §4 RCAC), not from the rcac sources, and
imports nothing of rcac. Where a choice exists it differs from the project's on purpose, so that
the cross-check compares two codings: gimbal rotations by the elementary matrices, J⁻¹ by
numpy.linalg.solve (LU) instead of an LDLᵀ solve, Φ_f as the Kronecker product φᵀ ⊗ H, Γ⁻¹ applied
by solve.

CROSSCHECK_WRONG_VARIANT=1 in the environment flips the sign of the filtered control u_f = H u_{k-1}
in the Θ update (A.30); test_crosscheck.py must catch it (check_wrong_variant.py checks that it does).
"""

import math
import os

import numpy as np

WRONG_VARIANT = os.environ.get("CROSSCHECK_WRONG_VARIANT", "0") not in ("", "0")

# The nominal System A parameters (docs/MODEL.md §2 and §4, "Nominal parameters", "Nominal tuning").
NOMINAL = {
    "J_B_kgm2": np.diag([10.0, 25.0 / 3.0, 5.0]),
    "face_angle_rad": 54.0 * math.pi / 180.0,
    "alpha_kgm2": 0.02, "beta_kgm2": 0.012, "mass_kg": 0.001, "spin_rad_s": 600.0,
    "positions_m": np.array([[0, 0.1, 0], [-0.1, 0, 0], [0, -0.1, 0], [0.1, 0, 0]]),
    "eta_z": 1.0, "eta_u": 1.0, "k_w": 5,
    # (A.35)
    "H": -np.array([[0, -1, 0, 1], [1, 0, -1, 0], [-1, -1, -1, -1],
                    [0, -1, 0, 1], [1, 0, -1, 0], [-1, -1, -1, -1], [0, 0, 0, 0]], dtype=float),
}


def cross_matrix(v):
    """v^× with v^× y = v × y."""
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def rot(axis, a):
    """Rotation by angle a about e_axis (axis 0, 1, 2): the R(a, e_i) of (A.33)."""
    c, s = math.cos(a), math.sin(a)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m = np.eye(3)
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


def mounting(beta):
    """C_1 ... C_4 of (A.32)."""
    h = math.pi / 2
    return [rot(0, beta - h).T,
            rot(1, beta - h).T @ rot(2, -h).T,
            rot(0, h - beta).T @ rot(2, -math.pi).T,
            rot(1, h - beta).T @ rot(2, h).T]


def plant(R, omega, gimbal_angle, u, p=NOMINAL):
    """The right-hand side of (A.1), (A.11) with u̇ = 0, θ̇ = u; and J (A.9-A.10), B1, B2, B_CMG (A.13-A.15).
    Returns a dict with the keys of the ``plant`` response of ``rcac eval``."""
    R, omega, gimbal_angle, u = (np.asarray(x, dtype=float) for x in (R, omega, gimbal_angle, u))
    e1, e2, e3 = np.eye(3)
    Ji = np.diag([p["alpha_kgm2"], p["beta_kgm2"], p["beta_kgm2"]])
    h_wheel = p["alpha_kgm2"] * p["spin_rad_s"]  # α_i ν_i, N·m·s
    J = np.array(p["J_B_kgm2"], dtype=float)
    B1, B2 = np.zeros((3, 4)), np.zeros((3, 4))
    h = np.zeros(3)  # Σ α_i ν_i O_i e1
    for i, C in enumerate(mounting(p["face_angle_rad"])):
        O = C @ rot(1, gimbal_angle[i])
        rx = cross_matrix(p["positions_m"][i])
        J = J + O @ Ji @ O.T - p["mass_kg"] * rx @ rx
        B1[:, i] = -p["beta_kgm2"] * O @ e2
        B2[:, i] = O @ (cross_matrix(e2) @ Ji - Ji @ cross_matrix(e2)) @ O.T @ omega - h_wheel * O @ e3
        h += h_wheel * O @ e1
    B_cmg = cross_matrix(omega) @ B1 - B2
    torque = -np.cross(omega, J @ omega + h) + B_cmg @ u
    return {"R_dot": R @ cross_matrix(omega), "omega_dot": np.linalg.solve(J, torque), "gimbal_angle_dot": u,
            "J": J, "B1": B1, "B2": B2, "B_cmg": B_cmg}


def rcac_step(k, Theta, P, phi_prev, u_prev, z, phi, p=NOMINAL):
    """One RCAC step at sample k (docs/MODEL.md §4, default options: A-1 symmetric, A-2 filtered,
    A-3 printed, A-4 adapt from k = 1). Returns Theta_next (Θ_{k+1}), P_next (P_{k+1}), u (u_k)."""
    Theta, P, phi_prev, u_prev, z, phi = (np.asarray(x, dtype=float) for x in (Theta, P, phi_prev, u_prev, z, phi))
    H = p["H"]
    l_u = H.shape[1]
    # (A.25) with Φ_k Θ_k = G φ_k, G the l_u x dim φ matrix whose column-major vec is Θ.
    u = np.zeros(l_u) if k < p["k_w"] else Theta.reshape((l_u, phi.size), order="F") @ phi
    if k < 1:
        return {"Theta_next": Theta, "P_next": P, "u": u}
    Phi_f = np.kron(phi_prev[None, :], H)  # H Φ_{k-1} = H (φ_{k-1}ᵀ ⊗ I) = φ_{k-1}ᵀ ⊗ H, 7 x l_Θ
    u_f = H @ u_prev * (-1 if WRONG_VARIANT else 1)
    eta = p["eta_z"] + p["eta_u"]
    Gamma = np.eye(H.shape[0]) / eta + Phi_f @ P @ Phi_f.T  # (A.30)
    U = P @ Phi_f.T
    Theta_next = Theta - U @ np.linalg.solve(Gamma, Phi_f @ Theta + p["eta_z"] / eta * (z - u_f))
    P_next = P - U @ np.linalg.solve(Gamma, U.T)  # (A.31), then symmetrized (A-1 symmetric)
    return {"Theta_next": Theta_next, "P_next": (P_next + P_next.T) / 2, "u": u}
