#!/usr/bin/env python3
"""Independent Python/NumPy/SciPy implementation of the System A RCAC closed loop.

Written from the equations of docs/MODEL.md sections 2-7, with the defaults of docs/ERRATA.md, not
translated from the C++ code of this repository.  It serves two purposes:

1. a speed baseline for the C++ fast path (bench/sgcmg_python_speed_ratio.sh, docs/SPEED.md);
2. an independent cross-check of the settling time and final error.

Choices (docs/ERRATA.md defaults):
  A-1 covariance: U = P Phi_f^T, P <- P - U Gamma^-1 U^T, then P <- (P + P^T)/2
  A-2 control term: filtered, so (R_z + R_u)^-1 R_z = eta_z / (eta_z + eta_u) I_7   (A-6)
  A-3 u_k = Phi_k Theta_k with Theta_k before the update with z_k (as printed)
  A-4 Theta updated from k = 1 on; u_k = 0 for k < k_w
  A-5 Theta = column-major vec [P_1 .. P_nc Q_1 .. Q_nc], Phi_k = phi_k^T kron I_lu
  A-7 thrusters: H = [I3; I3; 0]
  A-10 measurement: omega_meas = omega + fl(sigma g), three standard normals g per sample (axes
       1, 2, 3) drawn at every sample k = 0..N when sigma > 0, from the documented generator
       (docs/MODEL.md §3 "Measurement"): xoshiro256** seeded by four outputs of splitmix64(seed),
       u = ((x >> 11) + 1) 2^-53, Box-Muller in x87 long double (numpy.longdouble), r cos then
       r sin, each rounded to double; seed 1 by default.  z_k is formed from omega_meas; the
       metrics and the divergence bound use the true state.
  A-11 misalignment: O_i <- R(delta, e')^T O_i in the plant only (C_i <- R(delta, e')^T C_i).
  Rotated inertia (docs/MODEL.md §2): J_B <- R(psi, e)^T J_B R(psi, e), e = [1 1 1] (normalized).
  A-14 gimbal-rate servo (--gimbal-servo-tau TAU > 0): the actual gimbal rates w are four more ODE
       states, dw/dt = (u_k - w)/TAU, w(0) = 0, carried across the samples; dtheta/dt = w and
       J wdot + w x (J w + sum alpha nu O e1) = B_CMG w + B_1 dw/dt (the B_1 udot term of (A.12) kept).
       Integrated as ODE states (not in closed form), with RK45 for TAU >= 5 ms and the implicit
       Radau method below (stiff).
Plant integrated per sample interval with scipy.integrate.solve_ivp(method='RK45',
rtol=1e-10, atol=1e-12), restarted at every sample (docs/MODEL.md §5).  R_B is integrated as its nine
entries (no re-orthonormalization), as an ode45 simulation would.

Usage: python3 rcac_closed_loop.py [--scenario nominal|thrusters|gimbal-lock|slew|passthrough|
                                               angle-sweep|misalignment|inertia-grid|rotated-inertia]
                                   [--duration S] [--inertia L1,L2,L3] [--command DEG,X,Y,Z]
                                   [--misalignment DEG,X,Y,Z] [--inertia-rotation DEG]
                                   [--noise-std S | --no-noise]
                                   [--noise-seed N] [--gimbal-servo-tau S] [--json]
"""
import argparse
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

RTOL = 1e-10
ATOL = 1e-12


# ---------------------------------------------------------------- conventions (docs/MODEL.md §1)
def hat(x):
    """Cross-product matrix x^x."""
    return np.array([[0.0, -x[2], x[1]],
                     [x[2], 0.0, -x[0]],
                     [-x[1], x[0], 0.0]])


def rodrigues(phi, xi):
    """R(phi, xi) = cos(phi) I + (1 - cos(phi)) xi xi^T + sin(phi) xi^x  (A.33)."""
    xi = np.asarray(xi, dtype=float)
    xi = xi / np.linalg.norm(xi)
    c, s = math.cos(phi), math.sin(phi)
    return c * np.eye(3) + (1.0 - c) * np.outer(xi, xi) + s * hat(xi)


E1, E2, E3 = np.eye(3)


# ---------------------------------------------------------------- measurement noise
MASK64 = (1 << 64) - 1
LONG_DOUBLE = np.longdouble            # x87 80-bit extended on x86-64 Linux; np.log/sin/cos call logl/sinl/cosl
PI_L = np.longdouble('3.141592653589793238462643383279502884')   # the long double literal of pi


def _rotl64(x, k):
    return ((x << k) | (x >> (64 - k))) & MASK64


class NoiseStream:
    """Standard normals of the documented stream: xoshiro256** (Blackman & Vigna 2018), state from
    four successive outputs of splitmix64(seed); uniforms ((x >> 11) + 1) 2^-53 in (0, 1];
    Box-Muller in long double, r cos(2 pi u2) returned first, r sin(2 pi u2) next, each rounded
    to double."""

    def __init__(self, seed):
        z = int(seed) & MASK64
        self.s = []
        for _ in range(4):                                         # splitmix64
            z = (z + 0x9e3779b97f4a7c15) & MASK64
            r = z
            r = ((r ^ (r >> 30)) * 0xbf58476d1ce4e5b9) & MASK64
            r = ((r ^ (r >> 27)) * 0x94d049bb133111eb) & MASK64
            self.s.append(r ^ (r >> 31))
        self.spare = None

    def next_u64(self):                                            # xoshiro256**
        s = self.s
        result = (_rotl64((s[1] * 5) & MASK64, 7) * 9) & MASK64
        t = (s[1] << 17) & MASK64
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = _rotl64(s[3], 45)
        return result

    def next_uniform(self):
        return float((self.next_u64() >> 11) + 1) * 2.0 ** -53    # exact: an integer <= 2^53 times 2^-53

    def next_gaussian(self):
        if self.spare is not None:
            g, self.spare = self.spare, None
            return g
        u1 = LONG_DOUBLE(self.next_uniform())
        u2 = LONG_DOUBLE(self.next_uniform())
        radius = np.sqrt(LONG_DOUBLE(-2.0) * np.log(u1))
        angle = LONG_DOUBLE(2.0) * PI_L * u2                      # (2 pi) u2, in this order
        self.spare = float(radius * np.sin(angle))
        return float(radius * np.cos(angle))


# ---------------------------------------------------------------- System A plant (docs/MODEL.md §2)
class CmgPlant:
    """Bus + four pyramid SGCMGs, nominal parameters of (A, VI.C)."""

    n = 4

    def __init__(self, J_B=None, misalignment=None, inertia_rotation=None):
        self.J_B = np.diag([10.0, 25.0 / 3.0, 5.0]) if J_B is None else np.array(J_B, dtype=float)
        if inertia_rotation is not None and inertia_rotation[0] != 0.0:
            # rotated-inertia sweep: J_B <- R(psi, e)^T J_B R(psi, e)
            Ri = rodrigues(math.radians(inertia_rotation[0]), inertia_rotation[1])
            self.J_B = Ri.T @ self.J_B @ Ri
        self.alpha = 0.02
        self.beta_w = 0.012           # beta_i of J_i = diag(alpha_i, beta_i, beta_i)
        self.J_w = np.diag([self.alpha, self.beta_w, self.beta_w])
        self.m = 0.001
        self.nu = 600.0
        self.r = [np.array([0.0, 0.1, 0.0]), np.array([-0.1, 0.0, 0.0]),
                  np.array([0.0, -0.1, 0.0]), np.array([0.1, 0.0, 0.0])]
        b = math.radians(54.0)
        hp = math.pi / 2
        # (A.32) constant mounting matrices
        self.C = np.array([
            rodrigues(b - hp, E1).T,
            rodrigues(b - hp, E2).T @ rodrigues(-hp, E3).T,
            rodrigues(hp - b, E1).T @ rodrigues(-math.pi, E3).T,
            rodrigues(hp - b, E2).T @ rodrigues(hp, E3).T,
        ])
        if misalignment is not None and misalignment[0] != 0.0:
            # (A.39), A-11: every O_i replaced by R(delta, e')^T O_i, i.e. C_i <- R(delta, e')^T C_i
            Rm = rodrigues(math.radians(misalignment[0]), misalignment[1])
            self.C = np.matmul(Rm.T, self.C)
        # constant part of J: J_B - sum m_i r_i^x r_i^x
        self.J_const = self.J_B - sum(self.m * hat(ri) @ hat(ri) for ri in self.r)
        # e2^x J_i - J_i e2^x (same for all wheels)
        self.D = hat(E2) @ self.J_w - self.J_w @ hat(E2)

    def gimbal_frames(self, theta):
        """O_i(theta_i) = C_i R(theta_i, e2), shape (4, 3, 3)."""
        c, s = np.cos(theta), np.sin(theta)
        Ry = np.zeros((self.n, 3, 3))
        Ry[:, 0, 0] = c
        Ry[:, 0, 2] = s
        Ry[:, 1, 1] = 1.0
        Ry[:, 2, 0] = -s
        Ry[:, 2, 2] = c
        return np.matmul(self.C, Ry)

    def matrices(self, omega, theta):
        """J (A.9-A.10), B_1, B_2, B_CMG (A.13-A.15), wheel momentum sum alpha nu O e1."""
        O = self.gimbal_frames(theta)
        J = self.J_const + np.einsum('iab,bc,idc->ad', O, self.J_w, O)
        B1 = -self.beta_w * O[:, :, 1].T                            # columns -beta_i O_i e2
        ODOt = np.einsum('iab,bc,idc->iad', O, self.D, O)           # O_i D O_i^T
        B2 = (ODOt @ omega).T - self.alpha * self.nu * O[:, :, 2].T
        Bcmg = hat(omega) @ B1 - B2
        hw = self.alpha * self.nu * O[:, :, 0].sum(axis=0)
        return J, B1, B2, Bcmg, hw

    def rhs(self, t, x, u, tau_dist):
        R = x[0:9].reshape(3, 3)
        w = x[9:12]
        th = x[12:16]
        J, _, _, Bcmg, hw = self.matrices(w, th)
        # J wdot + w x (J w + sum alpha nu O e1) = B_CMG u  (B_1 udot dropped: u held)
        wdot = np.linalg.solve(J, Bcmg @ u + tau_dist - np.cross(w, J @ w + hw))
        Rdot = R @ hat(w)
        out = np.empty(16)
        out[0:9] = Rdot.ravel()
        out[9:12] = wdot
        out[12:16] = u
        return out

    def rhs_servo(self, t, x, u, tau_dist, tau_g):
        """A-14: x = [R (9), omega (3), theta (4), w (4)], w the actual gimbal rates."""
        R = x[0:9].reshape(3, 3)
        om = x[9:12]
        th = x[12:16]
        w = x[16:20]
        J, B1, _, Bcmg, hw = self.matrices(om, th)
        w_dot = (u - w) / tau_g                                   # first-order servo
        om_dot = np.linalg.solve(J, Bcmg @ w + B1 @ w_dot + tau_dist - np.cross(om, J @ om + hw))
        out = np.empty(20)
        out[0:9] = (R @ hat(om)).ravel()
        out[9:12] = om_dot
        out[12:16] = w
        out[16:20] = w_dot
        return out

    def momentum(self, x, rate):
        """(A.B25) h_I = R_B (J omega + sum alpha nu O e1 - B_1 rate), N m s."""
        R = x[0:9].reshape(3, 3)
        J, B1, _, _, hw = self.matrices(x[9:12], x[12:16])
        return R @ (J @ x[9:12] + hw - B1 @ rate)

    def initial_state(self, theta0):
        x = np.zeros(16)
        x[0:9] = np.eye(3).ravel()
        x[12:16] = theta0
        return x

    def min_singular_value(self, x):
        _, _, _, Bcmg, _ = self.matrices(x[9:12], x[12:16])
        return np.linalg.svd(Bcmg, compute_uv=False).min()


class ThrusterPlant:
    """J_B wdot + w x J_B w = tau, tau = u (A, VI.D.6)."""

    n = 3

    def __init__(self):
        self.J_B = np.diag([10.0, 25.0 / 3.0, 5.0])
        self.J_B_inv = np.linalg.inv(self.J_B)

    def rhs(self, t, x, u, tau_dist):
        R = x[0:9].reshape(3, 3)
        w = x[9:12]
        out = np.empty(12)
        out[0:9] = (R @ hat(w)).ravel()
        out[9:12] = self.J_B_inv @ (u + tau_dist - np.cross(w, self.J_B @ w))
        return out

    def initial_state(self, theta0):
        x = np.zeros(12)
        x[0:9] = np.eye(3).ravel()
        return x

    def min_singular_value(self, x):
        return float('nan')


# ---------------------------------------------------------------- performance (docs/MODEL.md §3)
A_WEIGHTS = np.array([1.0, 2.0, 3.0])


def performance(R_B, omega, R_C, omega_C, a=A_WEIGHTS):
    """z = [omega_tilde; S; s] (A.18-A.23) and R_tilde."""
    Rt = R_C.T @ R_B                                               # (A.18)
    wt = omega - Rt.T @ omega_C                                    # (A.20)
    a1, a2, a3 = a
    S = np.array([a3 * Rt[2, 1] - a2 * Rt[1, 2],                   # (A.21)
                  a1 * Rt[0, 2] - a3 * Rt[2, 0],
                  a2 * Rt[1, 0] - a1 * Rt[0, 1]])
    s = a.sum() - (a * np.diag(Rt)).sum()                          # (A.22) tr(A - A Rt)
    return np.concatenate([wt, S, [s]]), Rt


def eigenangle_deg(Rt):
    """(A.36), evaluated as atan2(|vee(Rt - Rt^T)|, (tr Rt - 1)/2) (= acos form on SO(3))."""
    v = np.array([Rt[2, 1] - Rt[1, 2], Rt[0, 2] - Rt[2, 0], Rt[1, 0] - Rt[0, 1]])
    return math.degrees(math.atan2(0.5 * np.linalg.norm(v), 0.5 * (np.trace(Rt) - 1.0)))


# ---------------------------------------------------------------- RCAC (docs/MODEL.md §4)
H_CMG = -np.array([[0, -1, 0, 1],
                   [1, 0, -1, 0],
                   [-1, -1, -1, -1],
                   [0, -1, 0, 1],
                   [1, 0, -1, 0],
                   [-1, -1, -1, -1],
                   [0, 0, 0, 0]], dtype=float)                      # (A.35)
H_THR = np.vstack([np.eye(3), np.eye(3), np.zeros((1, 3))])        # A-7 corrected


class Rcac:
    def __init__(self, H, n_c=2, eta_z=1.0, eta_u=1.0, eta_theta=0.01, k_w=5):
        self.H = H
        self.lz, self.lu = H.shape
        self.n_c = n_c
        self.k_w = k_w
        self.eta_z, self.eta_u = eta_z, eta_u
        self.l_phi = n_c * (self.lu + self.lz)
        self.l_theta = self.lu * self.l_phi
        self.theta = np.zeros(self.l_theta)                        # Theta_0 = 0
        self.P = np.eye(self.l_theta) / eta_theta                  # P_0 = R_Theta^-1
        self.u_hist = [np.zeros(self.lu) for _ in range(n_c + 1)]  # u_{k-1}, ..., u_{k-nc-1}
        self.z_hist = [np.zeros(self.lz) for _ in range(n_c + 1)]  # z_{k-1}, ..., z_{k-nc-1}
        self.W_inv = np.eye(self.lz) / (eta_z + eta_u)             # (R_z + R_u)^-1
        self.c = eta_z / (eta_z + eta_u)                           # (R_z+R_u)^-1 R_z
        self.k = 0

    def _phi(self, lag):
        """phi_{k-lag} = [u_{k-lag-1}; ...; u_{k-lag-nc}; z_{k-lag-1}; ...; z_{k-lag-nc}] (A.26)."""
        us = self.u_hist[lag:lag + self.n_c]
        zs = self.z_hist[lag:lag + self.n_c]
        return np.concatenate(us + zs)

    def step(self, z):
        """One RCAC step at sample k with z_k; returns u_k."""
        k = self.k
        phi_k = self._phi(0)
        # u_k = Phi_k Theta_k, Theta_k before the update (A-3 printed).  With column-major vec
        # Phi_k Theta = (phi_k^T kron I_lu) Theta = Theta_matrix @ phi_k.
        if k >= self.k_w:
            Theta_mat = self.theta.reshape(self.l_phi, self.lu).T  # column-major unvec
            u = Theta_mat @ phi_k
        else:
            u = np.zeros(self.lu)
        # Update Theta_{k+1} from z_k (A.30-A.31), from k = 1 on.
        if k >= 1:
            phi_km1 = self._phi(1)                                 # phi_{k-1}
            Phi_f = np.kron(phi_km1[None, :], self.H)              # H (phi_{k-1}^T kron I) = phi^T kron H
            u_f = self.H @ self.u_hist[0]                          # H u_{k-1}
            U = self.P @ Phi_f.T                                   # P Phi_f^T
            Gamma = self.W_inv + Phi_f @ U
            Gamma = 0.5 * (Gamma + Gamma.T)
            resid = Phi_f @ self.theta + self.c * (z - u_f)
            # Gamma^-1 [resid, U^T] in one solve (Gamma SPD)
            sol = np.linalg.solve(Gamma, np.column_stack([resid, U.T]))
            self.theta = self.theta - U @ sol[:, 0]
            P = self.P - U @ sol[:, 1:]
            self.P = 0.5 * (P + P.T)                               # A-1 symmetric
        # shift histories
        self.u_hist = [u] + self.u_hist[:-1]
        self.z_hist = [z.copy()] + self.z_hist[:-1]
        self.k += 1
        return u


# ---------------------------------------------------------------- scenarios (docs/MODEL.md §7)
def scenario(name, duration):
    noisy = False
    if name == 'nominal':
        sc = dict(plant='cmg', theta0_deg=[0, 0, 0, 0], Rc=(-150.0, [1, 1, 1]), slew=False, T=50.0)
    elif name == 'slew':
        sc = dict(plant='cmg', theta0_deg=[0, 0, 0, 0], Rc=(0.0, [1, 0, 0]), slew=True, T=50.0)
    elif name == 'gimbal-lock':
        sc = dict(plant='cmg', theta0_deg=[-90, 90, -90, 90], Rc=(-150.0, [0, 0, 1]), slew=False,
                  T=400.0)
    elif name == 'thrusters':
        sc = dict(plant='thr', theta0_deg=[], Rc=(-150.0, [0, 0, 1]), slew=False, T=400.0)
    elif name == 'passthrough':  # (A, VI.D.4): no noise, J_B = diag(30, 22, 15) unless --inertia
        sc = dict(plant='cmg', theta0_deg=[0, 0, 0, 0], Rc=(-150.0, [1, 1, 1]), slew=False, T=50.0,
                  J_B=np.diag([30.0, 22.0, 15.0]))
    elif name == 'angle-sweep':  # one point of the angle sweep: R_C = R(120 deg, [1 1 1]), noisy
        sc = dict(plant='cmg', theta0_deg=[0, 0, 0, 0], Rc=(120.0, [1, 1, 1]), slew=False, T=50.0)
        noisy = True
    elif name == 'misalignment':  # (A, VI.D.7): delta = 10 deg about [1 1 1], noisy
        sc = dict(plant='cmg', theta0_deg=[0, 0, 0, 0], Rc=(-150.0, [1, 1, 1]), slew=False, T=50.0,
                  misalignment=(10.0, [1, 1, 1]))
        noisy = True
    elif name == 'inertia-grid':  # one point of the inertia grid: J_B = diag(20, 15, 10), noisy
        sc = dict(plant='cmg', theta0_deg=[0, 0, 0, 0], Rc=(-150.0, [1, 1, 1]), slew=False, T=50.0,
                  J_B=np.diag([20.0, 15.0, 10.0]))
        noisy = True
    elif name == 'rotated-inertia':  # one point of the rotated-inertia sweep: psi = 45 deg about [1 1 1], noisy, 300 s
        sc = dict(plant='cmg', theta0_deg=[0, 0, 0, 0], Rc=(-150.0, [1, 1, 1]), slew=False, T=300.0,
                  inertia_rotation=(45.0, [1, 1, 1]))
        noisy = True
    else:
        raise SystemExit('unknown scenario ' + name)
    if duration is not None:
        sc['T'] = duration
    sc['name'] = name
    sc['noise_std'] = 0.1 if noisy else 0.0                        # "noisy": sigma = 0.1 rad/s per axis
    sc['noise_seed'] = 1
    return sc


SLEW_RATE = 0.18
SLEW_T0, SLEW_T1 = 0.5, 15.0


def command(sc, t):
    """R_C(t), omega_C(t).  For the slew, omega_C = 0.18 e2 on [0.5, 15): Poisson's equation
    (A.16) with a fixed axis gives R_C(t) = R_C(0) R(0.18 (clip(t) - 0.5), e2) exactly."""
    Rc0 = rodrigues(math.radians(sc['Rc'][0]), sc['Rc'][1])
    if not sc['slew']:
        return Rc0, np.zeros(3)
    tc = min(max(t, SLEW_T0), SLEW_T1)
    Rc = Rc0 @ rodrigues(SLEW_RATE * (tc - SLEW_T0), E2)
    wc = SLEW_RATE * E2 if SLEW_T0 <= t < SLEW_T1 else np.zeros(3)
    return Rc, wc


# ---------------------------------------------------------------- closed loop (docs/MODEL.md §5)
def run(sc, Ts=0.1):
    plant = CmgPlant(sc.get('J_B'), sc.get('misalignment'), sc.get('inertia_rotation')) if sc['plant'] == 'cmg' else ThrusterPlant()
    ctrl = Rcac(H_CMG if sc['plant'] == 'cmg' else H_THR)
    N = int(round(sc['T'] / Ts))
    x = plant.initial_state(np.radians(sc['theta0_deg']))
    tau_g = float(sc.get('gimbal_servo_tau', 0.0))
    servo = tau_g > 0
    if servo:
        if sc['plant'] != 'cmg':
            raise SystemExit('--gimbal-servo-tau needs a CMG scenario')
        x = np.concatenate([x, np.zeros(4)])                        # w(0) = 0
        method = 'RK45' if tau_g >= 5e-3 else 'Radau'
        h0 = plant.momentum(x, x[16:20])
        max_w, max_drift = 0.0, 0.0
    tau_dist = np.zeros(3)
    sigma = float(sc.get('noise_std', 0.0))
    noise = NoiseStream(sc.get('noise_seed', 1))
    times, phis, sig = [], [], []
    nfev = 0
    diverged_at = None
    t_start = time.perf_counter()
    c_start = time.process_time()
    for k in range(N + 1):
        t = round(k * Ts, 12)                                      # sample time t_k = k T_s
        R_B = x[0:9].reshape(3, 3)
        omega = x[9:12]
        Rc, wc = command(sc, t)
        if sigma > 0:                                              # three normals per sample, k = 0..N
            omega_meas = omega + np.array([sigma * noise.next_gaussian() for _ in range(3)])
        else:
            omega_meas = omega
        z, Rt = performance(R_B, omega_meas, Rc, wc)               # z from omega_meas; Rt is the true attitude's
        times.append(t)
        phis.append(eigenangle_deg(Rt))
        if sc['plant'] == 'cmg':
            sig.append(plant.min_singular_value(x))
        if servo:                                                  # w(t_k) and h_I(t_k), k = 0..N
            max_w = max(max_w, float(np.abs(x[16:20]).max()))
            max_drift = max(max_drift, float(np.linalg.norm(plant.momentum(x, x[16:20]) - h0)))
        if k == N:
            break
        if not np.all(np.isfinite(x)) or np.linalg.norm(omega) > 10.0:
            diverged_at = t
            break
        u = ctrl.step(z)
        if servo:
            sol = solve_ivp(plant.rhs_servo, (t, t + Ts), x, method=method, rtol=RTOL, atol=ATOL,
                            args=(u, tau_dist, tau_g))
        else:
            sol = solve_ivp(plant.rhs, (t, t + Ts), x, method='RK45', rtol=RTOL, atol=ATOL,
                            args=(u, tau_dist))
        if not sol.success:
            diverged_at = t
            break
        nfev += sol.nfev
        x = sol.y[:, -1]
    wall = time.perf_counter() - t_start
    cpu = time.process_time() - c_start

    times = np.array(times)
    phis = np.array(phis)
    # settling time (docs/MODEL.md §6): smallest sample time T with phi(t_k) <= 3 deg for all t_k >= T
    if diverged_at is not None or phis[-1] > 3.0:
        settling = math.inf
    else:
        above = np.nonzero(phis > 3.0)[0]
        settling = 0.0 if above.size == 0 else times[above[-1] + 1]
    t_end = times[-1]
    final_err = float(phis[times >= t_end - 1.0 - 1e-9].mean())
    res = dict(scenario=sc['name'], duration_s=sc['T'], samples=len(times),
               settling_time_s=settling, final_error_deg=final_err,
               wall_time_s=wall, cpu_time_s=cpu, rhs_evaluations=int(nfev),
               integrator=f"scipy solve_ivp RK45 rtol={RTOL:g} atol={ATOL:g}, restarted each sample",
               diverged_at_s=diverged_at, omega_noise_std_rad_s=sigma, noise_seed=int(sc.get('noise_seed', 1)),
               misalignment=list(sc.get('misalignment', (0.0, [1, 1, 1]))),
               inertia_rotation=list(sc.get('inertia_rotation', (0.0, [1, 1, 1]))),
               numpy=np.__version__, scipy=__import__('scipy').__version__,
               python=sys.version.split()[0])
    if servo:
        res['gimbal_servo_tau_s'] = tau_g
        res['integrator'] = f"scipy solve_ivp {method} rtol={RTOL:g} atol={ATOL:g}, restarted each sample, w as ODE states"
        res['max_abs_gimbal_rate_rad_s'] = max_w
        res['max_momentum_drift_Nms'] = max_drift
    if sig:
        i = int(np.argmin(sig))
        res['min_sigma_B_cmg'] = float(sig[i])
        res['min_sigma_B_cmg_time_s'] = float(times[i])
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--scenario', default='nominal',
                    choices=['nominal', 'thrusters', 'gimbal-lock', 'slew', 'passthrough', 'angle-sweep',
                             'misalignment', 'inertia-grid', 'rotated-inertia'])
    ap.add_argument('--duration', type=float, default=None, help='run length in s')
    ap.add_argument('--inertia', default=None, help='L1,L2,L3: J_B = diag (kg m^2), for checking sweep points')
    ap.add_argument('--command', default=None, help='DEG,X,Y,Z: R_C = R(DEG, [X Y Z]), for checking sweep points')
    ap.add_argument('--misalignment', default=None,
                    help='DEG,X,Y,Z: CMG misalignment R(DEG, [X Y Z]) of (A.39), for checking sweep points')
    ap.add_argument('--inertia-rotation', type=float, default=None, metavar='DEG',
                    help='J_B <- R(DEG, [1 1 1])^T J_B R(DEG, [1 1 1]) (rotated-inertia sweep), for checking sweep points')
    ap.add_argument('--noise-std', type=float, default=None,
                    help='sigma of the gyro noise, rad/s (default: the scenario\'s, 0.1 for the noisy ones)')
    ap.add_argument('--no-noise', action='store_true', help='sigma = 0 (same as --noise-std 0)')
    ap.add_argument('--noise-seed', type=int, default=None, help='seed of the noise stream (default 1)')
    ap.add_argument('--gimbal-servo-tau', type=float, default=0.0, metavar='S',
                    help='A-14: gimbal-rate servo time constant tau_g in s (default 0: off, B_1 udot dropped)')
    ap.add_argument('--json', action='store_true', help='print one JSON line')
    a = ap.parse_args()
    sc = scenario(a.scenario, a.duration)
    if a.inertia:
        sc['J_B'] = np.diag([float(v) for v in a.inertia.split(',')])
    if a.command:
        v = [float(x) for x in a.command.split(',')]
        sc['Rc'] = (v[0], v[1:4])
    if a.misalignment:
        v = [float(x) for x in a.misalignment.split(',')]
        sc['misalignment'] = (v[0], v[1:4])
    if a.inertia_rotation is not None:
        sc['inertia_rotation'] = (a.inertia_rotation, [1, 1, 1])
    if a.noise_std is not None:
        sc['noise_std'] = a.noise_std
    if a.no_noise:
        sc['noise_std'] = 0.0
    if a.noise_seed is not None:
        sc['noise_seed'] = a.noise_seed
    if not (math.isfinite(a.gimbal_servo_tau) and a.gimbal_servo_tau >= 0):
        raise SystemExit('--gimbal-servo-tau must be finite and >= 0')
    sc['gimbal_servo_tau'] = a.gimbal_servo_tau
    res = run(sc)
    if a.json:
        out = dict(res)
        if math.isinf(out['settling_time_s']):
            out['settling_time_s'] = None  # JSON has no infinity: null = did not settle
        print(json.dumps(out))
    else:
        st = res['settling_time_s']
        print(f"scenario        {res['scenario']} ({res['duration_s']:g} s, {res['samples']} samples)")
        if res['omega_noise_std_rad_s'] > 0:
            print(f"noise           sigma {res['omega_noise_std_rad_s']:g} rad/s, seed {res['noise_seed']}")
        print(f"settling time   {'did not settle' if math.isinf(st) else f'{st:.1f} s'}")
        print(f"final error     {res['final_error_deg']:.4f} deg (mean over last 1 s)")
        if 'min_sigma_B_cmg' in res:
            print(f"min sigma(B_CMG) {res['min_sigma_B_cmg']:.4g} at {res['min_sigma_B_cmg_time_s']:.1f} s")
        if res['diverged_at_s'] is not None:
            print(f"diverged at     {res['diverged_at_s']:.1f} s")
        print(f"wall time       {res['wall_time_s']:.3f} s (closed loop only; cpu {res['cpu_time_s']:.3f} s;"
              f" {res['rhs_evaluations']} RHS evaluations)")
        print(f"integrator      {res['integrator']}")


if __name__ == '__main__':
    main()
