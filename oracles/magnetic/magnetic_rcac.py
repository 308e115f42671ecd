#!/usr/bin/python3
"""Independent Python/NumPy implementation of System B's closed loop (Cruz & Bernstein,
AIAA 2013-4563): a magnetically actuated spacecraft on the circular orbit of Table 1 in the
IGRF-14 field, controlled by the PD test controller or by RCAC (averaged, decentralized).

Written from the paper, the project's specification (restated in docs/MODEL.md §8) and its documents
(docs/MODEL.md section 8, docs/ERRATA.md, docs/SCENARIO_FORMAT.md, docs/TRACE_FORMAT.md) only;
no C++ source of the project was read. See README.md in this directory.

Usage:
  rcac scenario show M2R-arbitrary-averaged > /tmp/ind/scenario.json
  /usr/bin/python3 magnetic_rcac.py --scenario /tmp/ind/scenario.json --set R_U=1e-4 \
      --set duration_s=11230 --out /tmp/ind/trace.csv [--dt 0.125] [--json]

The scenario is a JSON file written by `rcac scenario show NAME` (data; compare_magnetic.py writes
it); this script does not run rcac (oracles/README.md). `--set KEY=VALUE` overrides are applied
here, to that JSON.

Integrator: classical fourth-order Runge-Kutta with a fixed substep dt (default 0.125 s; it must
divide the sample time h), restarted at every sample, the dipole held over the sample interval
and the field b(t) = R(t)^T B_I(t) evaluated at every stage time.
"""
import argparse
import datetime as _dt
import json
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
IGRF_FILE = os.path.normpath(os.path.join(HERE, "..", "..", "data", "magnetic", "igrf", "igrf14coeffs.txt"))

MU_EARTH = 3.986004418e14      # m^3/s^2 (MODEL.md 8.2)
A_REF_KM = 6371.2              # IGRF reference radius
NMAX = 13


# ----------------------------------------------------------------------------- small algebra
def hat(x):
    return np.array([[0.0, -x[2], x[1]], [x[2], 0.0, -x[0]], [-x[1], x[0], 0.0]])


def vee(m):
    return 0.5 * np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])


def rodrigues(phi_rad, axis):
    xi = np.asarray(axis, dtype=float)
    xi = xi / np.linalg.norm(xi)
    c, s = math.cos(phi_rad), math.sin(phi_rad)
    return c * np.eye(3) + (1.0 - c) * np.outer(xi, xi) + s * hat(xi)


def rot_of(obj):
    """A scenario rotation {"axis": [..], "angle_deg": phi} -> R(phi, axis) of (A.33)/(B.70)."""
    return rodrigues(math.radians(float(obj["angle_deg"])), obj["axis"])


# ----------------------------------------------------------------------------- IGRF-14
def load_igrf(path=IGRF_FILE):
    epochs, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            parts = line.split()
            if parts[0] == "c/s":
                continue
            if parts[0] == "g/h":
                epochs = [float(x) for x in parts[3:-1]]    # last column is "2025-30" (SV)
                continue
            rows.append((parts[0], int(parts[1]), int(parts[2]), [float(x) for x in parts[3:]]))
    return np.array(epochs), rows


def igrf_coefficients(decimal_year, path=IGRF_FILE):
    """g[n][m], h[n][m] (nT) at decimal_year: linear between the 5-year epochs, secular variation
    after the last epoch (MODEL.md 8.3)."""
    epochs, rows = load_igrf(path)
    g = np.zeros((NMAX + 1, NMAX + 1))
    h = np.zeros((NMAX + 1, NMAX + 1))
    if decimal_year >= epochs[-1]:
        i = len(epochs) - 1
    else:
        i = int(np.searchsorted(epochs, decimal_year, side="right")) - 1
    for gh, n, m, vals in rows:
        if decimal_year >= epochs[-1]:
            v = vals[i] + (decimal_year - epochs[-1]) * vals[-1]
        else:
            w = (decimal_year - epochs[i]) / (epochs[i + 1] - epochs[i])
            v = vals[i] + w * (vals[i + 1] - vals[i]) if w != 0.0 else vals[i]
        (g if gh == "g" else h)[n, m] = v
    return g, h


def schmidt_legendre(theta):
    """Schmidt semi-normalized P_n^m(cos theta) and dP_n^m/dtheta, no Condon-Shortley phase,
    own recursion; theta an array (rad). Returns arrays [n][m][...]."""
    c, s = np.cos(theta), np.sin(theta)
    P = np.zeros((NMAX + 1, NMAX + 1) + np.shape(theta))
    dP = np.zeros_like(P)
    P[0, 0] = 1.0
    for n in range(1, NMAX + 1):
        # diagonal: P_1^1 = sin; P_n^n = sqrt((2n-1)/(2n)) sin P_{n-1}^{n-1} for n >= 2
        k = 1.0 if n == 1 else math.sqrt((2.0 * n - 1.0) / (2.0 * n))
        P[n, n] = k * s * P[n - 1, n - 1]
        dP[n, n] = k * (c * P[n - 1, n - 1] + s * dP[n - 1, n - 1])
        for m in range(0, n):
            a = (2.0 * n - 1.0) / math.sqrt(n * n - m * m)
            b = math.sqrt(((n - 1.0) ** 2 - m * m) / (n * n - m * m)) if n - 1 > m else 0.0
            P[n, m] = a * c * P[n - 1, m] - (b * P[n - 2, m] if b else 0.0)
            dP[n, m] = a * (c * dP[n - 1, m] - s * P[n - 1, m]) - (b * dP[n - 2, m] if b else 0.0)
    return P, dP


def igrf_spherical(g, h, r_km, theta, lam):
    """(B_r, B_theta, B_lambda) in nT, geocentric spherical; arrays."""
    P, dP = schmidt_legendre(theta)
    Br = np.zeros(np.shape(theta))
    Bt = np.zeros(np.shape(theta))
    Bl = np.zeros(np.shape(theta))
    cosm = [np.cos(m * lam) for m in range(NMAX + 1)]
    sinm = [np.sin(m * lam) for m in range(NMAX + 1)]
    for n in range(1, NMAX + 1):
        f = (A_REF_KM / r_km) ** (n + 2)
        sr = np.zeros(np.shape(theta))
        st = np.zeros(np.shape(theta))
        sl = np.zeros(np.shape(theta))
        for m in range(0, n + 1):
            gc = g[n, m] * cosm[m] + h[n, m] * sinm[m]
            sr = sr + gc * P[n, m]
            st = st + gc * dP[n, m]
            sl = sl + m * (g[n, m] * sinm[m] - h[n, m] * cosm[m]) * P[n, m]
        Br = Br + (n + 1) * f * sr
        Bt = Bt - f * st
        Bl = Bl + f * sl
    Bl = Bl / np.sin(theta)   # the 87 deg orbit keeps sin(theta) >= sin 3 deg
    return Br, Bt, Bl


def igrf_earth_fixed(g, h, r_ef_m):
    """Field (nT) in Earth-fixed Cartesian components at Earth-fixed positions (m), shape (N, 3)."""
    x, y, z = r_ef_m[:, 0], r_ef_m[:, 1], r_ef_m[:, 2]
    rho = np.hypot(x, y)
    r_km = np.sqrt(x * x + y * y + z * z) / 1000.0
    theta = np.arctan2(rho, z)
    lam = np.arctan2(y, x)
    Br, Bt, Bl = igrf_spherical(g, h, r_km, theta, lam)
    st, ct, sl, cl = np.sin(theta), np.cos(theta), np.sin(lam), np.cos(lam)
    bx = Br * st * cl + Bt * ct * cl - Bl * sl
    by = Br * st * sl + Bt * ct * sl + Bl * cl
    bz = Br * ct - Bt * st
    return np.stack([bx, by, bz], axis=1)


# ----------------------------------------------------------------------------- time, orbit, frames
def parse_epoch(s):
    s = s.rstrip("Z")
    fmt = "%Y-%m-%dT%H:%M:%S.%f" if "." in s else "%Y-%m-%dT%H:%M:%S"
    return _dt.datetime.strptime(s, fmt)


def julian_date(d):
    """Julian date of a naive (UT1 = UTC) datetime, split (jd_int_part_half, day_fraction)."""
    y, m = d.year, d.month
    if m <= 2:
        y -= 1
        m += 12
    a = y // 100
    b = 2 - a + a // 4
    jd0 = math.floor(365.25 * (y + 4716)) + math.floor(30.6001 * (m + 1)) + d.day + b - 1524.5
    frac = (d.hour * 3600 + d.minute * 60 + d.second + d.microsecond * 1e-6) / 86400.0
    return jd0, frac


def decimal_year(d):
    start = _dt.datetime(d.year, 1, 1)
    end = _dt.datetime(d.year + 1, 1, 1)
    return d.year + (d - start).total_seconds() / (end - start).total_seconds()


class Environment:
    """Orbit (Table 1), Earth rotation angle (IERS), IGRF-14 field held at the epoch's date."""

    def __init__(self, sc):
        ep = parse_epoch(sc["epoch_utc"])
        self.jd0, self.jd_frac = julian_date(ep)
        self.g, self.h = igrf_coefficients(decimal_year(ep))
        self.n = 2.0 * math.pi / float(sc["orbit_period_s"])
        self.a = (MU_EARTH / (self.n * self.n)) ** (1.0 / 3.0)
        self.inc = math.radians(float(sc["inclination_deg"]))
        self.raan = math.radians(float(sc["raan_deg"]))
        self.u0 = math.radians(float(sc["argument_of_perigee_deg"]) + float(sc["mean_anomaly_at_epoch_deg"]))

    def position(self, t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        u = self.u0 + self.n * t
        cu, su = np.cos(u), np.sin(u)
        p = np.stack([cu, math.cos(self.inc) * su, math.sin(self.inc) * su], axis=1)
        cO, sO = math.cos(self.raan), math.sin(self.raan)
        Rz = np.array([[cO, -sO, 0.0], [sO, cO, 0.0], [0.0, 0.0, 1.0]])
        return self.a * (p @ Rz.T)

    def era(self, t):
        """gamma_E = 2 pi (0.7790572732640 + 1.00273781191135448 D_U), evaluated as
        frac(JD) + 0.7790572732640 + 0.00273781191135448 D_U to keep digits."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        day = t / 86400.0
        du = (self.jd0 - 2451545.0) + (self.jd_frac + day)
        f = np.fmod(self.jd0, 1.0) + self.jd_frac + day
        th = 2.0 * math.pi * (f + 0.7790572732640 + 0.00273781191135448 * du)
        return np.mod(th, 2.0 * math.pi)

    def field_inertial_nT(self, t):
        """B_I(t) (nT, ECI) at the spacecraft: r_EF = R(gamma, e3)^T r_ECI, b_ECI = R(gamma, e3) b_EF."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        r = self.position(t)
        ga = self.era(t)
        c, s = np.cos(ga), np.sin(ga)
        ref = np.stack([c * r[:, 0] + s * r[:, 1], -s * r[:, 0] + c * r[:, 1], r[:, 2]], axis=1)
        bef = igrf_earth_fixed(self.g, self.h, ref)
        return np.stack([c * bef[:, 0] - s * bef[:, 1], s * bef[:, 0] + c * bef[:, 1], bef[:, 2]], axis=1)


def averaged_input_matrix(env, window_s, step_s, mode="ceil"):
    """B~'_SC of (B.57): time average of I - b' b'^T / |b'|^2 along the orbit over [0, window],
    composite trapezoid (B-5). The docs give the window (84225 s) and the step (10 s) but not how a
    window that is not a whole number of steps is handled; `mode` picks the reading:
      ceil  : n = ceil(window/step) equal intervals of width window/n
      round : n = round(window/step) equal intervals
      partial: steps of exactly `step` and one shorter last interval ending at the window
      floor : floor(window/step) steps of `step` (the window truncated)."""
    q = window_s / step_s
    if mode == "ceil":
        n = int(math.ceil(q - 1e-12))
        ts = np.linspace(0.0, window_s, n + 1)
    elif mode == "round":
        n = int(round(q))
        ts = np.linspace(0.0, window_s, n + 1)
    elif mode == "partial":
        n = int(math.floor(q + 1e-12))
        ts = np.arange(n + 1) * step_s
        if ts[-1] < window_s:
            ts = np.append(ts, window_s)
    elif mode == "floor":
        n = int(math.floor(q + 1e-12))
        ts = np.arange(n + 1) * step_s
    else:
        raise ValueError(mode)
    b = env.field_inertial_nT(ts)
    bb = np.einsum("ti,ti->t", b, b)
    F = np.eye(3)[None, :, :] - np.einsum("ti,tj->tij", b, b) / bb[:, None, None]
    w = np.diff(ts)
    integral = np.einsum("t,tij->ij", w, 0.5 * (F[:-1] + F[1:]))
    return integral / (ts[-1] - ts[0])


# ----------------------------------------------------------------------------- RCAC
class RcacBlock:
    """One RCAC controller (B.27-B.33) with l_u inputs, l_z outputs, order n_c; RLS of B-1 default
    (unit term, sign toward u_hat), q_g = 1 (B-2), newest retrospective control fitted (B-3)."""

    def __init__(self, l_u, l_z, n_c, P0, R_Z, R_U, normalization="unit_term"):
        self.l_u, self.l_z, self.n_c = l_u, l_z, n_c
        self.dim = n_c * (l_u + l_z)
        self.Theta = np.zeros((l_u, self.dim))
        self.P = P0 * np.eye(self.dim)
        self.sqrtRZ = np.sqrt(np.asarray(R_Z, dtype=float))   # diagonal weights
        self.sqrtRU = math.sqrt(R_U)
        self.u_hist = [np.zeros(l_u) for _ in range(n_c + 1)]   # u(k-1), u(k-2), ...
        self.z_hist = [np.zeros(l_z) for _ in range(n_c + 1)]   # z(k-1), z(k-2), ...
        self.norm = normalization

    def phi(self, lag):
        """phi(k-lag) = [u(k-lag) .. u(k-lag-n_c+1); z(k-lag) .. z(k-lag-n_c+1)] from the history
        (lag 1: phi(k-1); lag 2: phi(k-2))."""
        us = self.u_hist[lag - 1:lag - 1 + self.n_c]
        zs = self.z_hist[lag - 1:lag - 1 + self.n_c]
        return np.concatenate(us + zs)

    def retrospective(self, H, z_k):
        """u_hat(k-1) = argmin || R_Z^1/2 (z(k) - H u(k-1) + H u_hat) ||^2 + R_U ||u_hat||^2,
        by least squares on the stacked weighted problem ((B.21), (B.26), B-3)."""
        u_prev = self.u_hist[0]
        A = np.vstack([self.sqrtRZ[:, None] * H, self.sqrtRU * np.eye(self.l_u)])
        y = np.concatenate([-self.sqrtRZ * (z_k - H @ u_prev), np.zeros(self.l_u)])
        return np.linalg.lstsq(A, y, rcond=None)[0]

    def step(self, H, z_k):
        uhat = self.retrospective(H, z_k)
        ph2 = self.phi(2)                      # phi(k-2), paired with u_hat(k-1) (q_g = 1)
        if np.any(ph2 != 0.0):
            Pp = self.P @ ph2
            g = ph2 @ Pp + (1.0 if self.norm == "unit_term" else 0.0)
            e = self.Theta @ ph2 - uhat
            self.Theta = self.Theta - np.outer(e, Pp) / g
            self.P = self.P - np.outer(Pp, Pp) / g
            self.P = 0.5 * (self.P + self.P.T)
        u = self.Theta @ self.phi(1)           # u(k) = Theta(k) phi(k-1)
        # push u(k), z(k)
        self.u_hist = [u.copy()] + self.u_hist[:-1]
        self.z_hist = [np.asarray(z_k, dtype=float).copy()] + self.z_hist[:-1]
        return u, uhat


# ----------------------------------------------------------------------------- scenario
def set_path(obj, path, value):
    """Apply KEY=VALUE (dotted path with [i] indices) to the scenario JSON."""
    import re
    toks = re.findall(r"[^.\[\]]+|\[\d+\]", path)
    cur = obj
    for i, tk in enumerate(toks):
        last = i == len(toks) - 1
        if tk.startswith("["):
            idx = int(tk[1:-1])
            if last:
                if idx == len(cur):
                    cur.append(value)
                else:
                    cur[idx] = value
            else:
                cur = cur[idx]
        else:
            if last:
                if tk not in cur:
                    raise KeyError(f"{path}: unknown key")
                if isinstance(cur[tk], dict) and isinstance(value, dict):
                    cur[tk].update(value)
                else:
                    cur[tk] = value
            else:
                cur = cur[tk]


def parse_value(v):
    try:
        return json.loads(v)
    except json.JSONDecodeError:
        return v


def load_scenario(name, overrides):
    if not os.path.isfile(name):
        raise SystemExit(f"--scenario {name}: not a file; write it with `rcac scenario show {name} > FILE` "
                         "(the oracle does not run rcac, oracles/README.md)")
    with open(name) as f:
        sc = json.load(f)
    for o in overrides:
        k, _, v = o.partition("=")
        set_path(sc, k, parse_value(v))
    return sc


def command_at(sc, t):
    """R_d(t) exactly (product of the rotations of the rate segments) and omega_d(t)."""
    R = rot_of(sc["command_attitude"])
    wd = np.zeros(3)
    for seg in sc["command_rate"]:
        w = np.asarray(seg["omega_rad_s"], dtype=float)
        t0, t1 = float(seg["t_start_s"]), float(seg["t_end_s"])
        d = min(max(t - t0, 0.0), t1 - t0)
        nw = np.linalg.norm(w)
        if d > 0.0 and nw > 0.0:
            R = R @ rodrigues(nw * d, w / nw)
        if t0 <= t < t1:
            wd = w
    return R, wd


# ----------------------------------------------------------------------------- simulation
def simulate(sc, dt=0.125, avg_mode="ceil", verbose=False):
    if sc.get("system") != "magnetic":
        raise SystemExit("not a System B scenario")
    if sc.get("actuation_hold", "dipole") != "dipole":
        raise SystemExit("only actuation_hold = dipole is implemented")
    if float(sc.get("field_noise_std_nT", 0.0)) != 0.0:
        raise SystemExit("field noise is not implemented (noise off in these scenarios)")
    if sc.get("dipole_limit_Am2") is not None:
        raise SystemExit("dipole saturation is not implemented")
    if int(sc.get("q_g", 1)) != 1:
        raise SystemExit("only q_g = 1 (B-2 default) is implemented")

    h = float(sc["sample_time_s"])
    nsub = int(round(h / dt))
    if abs(nsub * dt - h) > 1e-12:
        raise SystemExit("dt must divide the sample time")
    N = int(round(float(sc["duration_s"]) / h))
    if abs(N * h - float(sc["duration_s"])) > 1e-9 * h:
        raise SystemExit("duration_s: is not a whole number of samples of sample_time_s")
    J = np.asarray(sc["J_kgm2"], dtype=float)
    Jinv = np.linalg.inv(J)
    a = np.asarray(sc["a"], dtype=float)
    Mdiag = np.array([a[1] + a[2], a[0] + a[2], a[0] + a[1]])   # M = tr(A) I - A
    M = np.diag(Mdiag)
    env = Environment(sc)

    ctrl = sc["controller"]
    eps = float(sc["epsilon"])
    alpha = float(sc["alpha"])
    n_c = int(sc["n_c"])
    P0 = float(sc["P0"])
    R_U = float(sc["R_U"])
    norm = sc.get("rls_normalization", "unit_term")
    if ctrl == "rcac_averaged":
        Bavg = averaged_input_matrix(env, float(sc["averaging_window_s"]), float(sc["averaging_step_s"]), avg_mode)
        blocks = [RcacBlock(3, 6, n_c, P0, [eps] * 3 + [eps * eps] * 3, R_U, norm)]
    elif ctrl == "rcac_decentralized":
        Bavg = None
        blocks = [RcacBlock(1, 2, n_c, P0, [eps, eps * eps], R_U, norm) for _ in range(3)]
    else:
        Bavg = None
        blocks = []

    R = rot_of(sc["initial_attitude"])
    w = np.asarray(sc["initial_omega_rad_s"], dtype=float)
    wbound = float(sc["omega_divergence_bound_rad_s"])

    # stage times within an interval: t_k + j dt/2, j = 0..2 nsub
    offs = np.arange(2 * nsub + 1) * (dt / 2.0)

    def rhs(Rm, wv, d, bI_T):
        b = Rm.T @ bI_T
        tau = np.cross(d, b)
        wdot = Jinv @ (np.cross(J @ wv, wv) + tau)
        return Rm @ hat(wv), wdot

    rows = []
    diverged = None
    for k in range(N + 1):
        tk = k * h
        bI_all = env.field_inertial_nT(tk + offs) * 1e-9       # tesla, stage times of [t_k, t_k+h]
        rI = env.position(tk)[0]
        era = env.era(tk)[0]
        b_nT = R.T @ (bI_all[0] * 1e9)
        b_meas_nT = b_nT.copy()
        Rd, wd = command_at(sc, tk)
        Rt = Rd.T @ R
        wt = w - Rt.T @ wd
        S = np.array([a[2] * Rt[2, 1] - a[1] * Rt[1, 2], a[0] * Rt[0, 2] - a[2] * Rt[2, 0],
                      a[1] * Rt[1, 0] - a[0] * Rt[0, 1]])
        z = np.concatenate([wt, S])
        phi_eig = math.degrees(math.atan2(np.linalg.norm(vee(Rt)), 0.5 * (np.trace(Rt) - 1.0)))

        bT = b_meas_nT * 1e-9
        if ctrl == "none":
            u = np.zeros(3)
        elif ctrl == "pd":
            u = -float(sc["pd_k_S_Nm"]) * S - float(sc["pd_k_omega_Nms"]) * wt
        elif ctrl == "rcac_averaged":
            Bt = R.T @ Bavg @ R                                   # (B.58), attitude at t_k
            H = alpha * np.vstack([h * Bt, 0.5 * h * h * M @ Bt])   # (B.60)
            u, _ = blocks[0].step(H, z)
        elif ctrl == "rcac_decentralized":
            bb = bT @ bT
            u = np.zeros(3)
            for i in range(3):
                c = 1.0 - bT[i] * bT[i] / bb                      # e_i^T B_SC e_i
                Hi = np.array([[h * c], [0.5 * h * h * Mdiag[i] * c]])   # (B.67), no alpha
                ui, _ = blocks[i].step(Hi, np.array([wt[i], S[i]]))
                u[i] = ui[0]
        else:
            raise SystemExit(f"unknown controller {ctrl}")
        d = np.cross(bT, u) / (bT @ bT)                          # (B.53)
        torque = np.cross(d, b_nT * 1e-9)
        rows.append([k, tk] + list(R.reshape(-1)) + list(w) + list(rI) + [era] + list(b_nT)
                    + list(b_meas_nT) + list(z) + list(u) + list(d) + list(torque)
                    + [phi_eig, float(np.linalg.norm(wt))])
        if not np.all(np.isfinite(u)):
            diverged = f"u not finite at k = {k}"
            break
        if k == N:
            break
        # RK4 over [t_k, t_k + h], dipole held, field at every stage
        for j in range(nsub):
            b0, bm, b1 = bI_all[2 * j], bI_all[2 * j + 1], bI_all[2 * j + 2]
            k1R, k1w = rhs(R, w, d, b0)
            k2R, k2w = rhs(R + 0.5 * dt * k1R, w + 0.5 * dt * k1w, d, bm)
            k3R, k3w = rhs(R + 0.5 * dt * k2R, w + 0.5 * dt * k2w, d, bm)
            k4R, k4w = rhs(R + dt * k3R, w + dt * k3w, d, b1)
            R = R + (dt / 6.0) * (k1R + 2.0 * k2R + 2.0 * k3R + k4R)
            w = w + (dt / 6.0) * (k1w + 2.0 * k2w + 2.0 * k3w + k4w)
        if not (np.all(np.isfinite(R)) and np.all(np.isfinite(w))):
            diverged = f"state not finite after k = {k}"
            break
        if np.linalg.norm(w) > wbound:
            diverged = f"|omega| > bound after k = {k}"
            # the project keeps the sample at which the bound is exceeded? not needed here
            break
        if verbose and k % 500 == 0:
            print(f"k = {k}", file=sys.stderr)
    return COLUMNS, rows, {"diverged": diverged, "B_avg_inertial": None if Bavg is None else Bavg.tolist()}


COLUMNS = (["k", "t_s"] + [f"R_{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3)]
           + [f"omega_{i}_rad_s" for i in (1, 2, 3)] + [f"r_I_{i}_m" for i in (1, 2, 3)] + ["era_rad"]
           + [f"b_{i}_nT" for i in (1, 2, 3)] + [f"b_meas_{i}_nT" for i in (1, 2, 3)]
           + [f"z_{i}" for i in range(1, 7)] + [f"u_{i}_Nm" for i in (1, 2, 3)]
           + [f"d_{i}_Am2" for i in (1, 2, 3)] + [f"torque_{i}_Nm" for i in (1, 2, 3)]
           + ["phi_eig_deg", "omega_tilde_norm_rad_s"])


def write_csv(path, cols, rows, comment):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(f"# {comment}\n")
        f.write(",".join(cols) + "\n")
        for r in rows:
            f.write(str(int(r[0])) + "," + ",".join("%.17g" % v for v in r[1:]) + "\n")
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--set", action="append", default=[], dest="sets")
    ap.add_argument("--dt", type=float, default=0.125, help="RK4 substep (s), must divide h")
    ap.add_argument("--avg-mode", default="ceil", choices=["ceil", "round", "partial", "floor"],
                    help="how the B-5 window/step is split when not a whole number of steps")
    ap.add_argument("--out", required=True, help="CSV file to write")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    sc = load_scenario(a.scenario, a.sets)
    t0 = time.time()
    cols, rows, info = simulate(sc, a.dt, a.avg_mode)
    wall = time.time() - t0
    write_csv(a.out, cols, rows, f"independent magnetic_rcac.py, scenario {sc['name']}, RK4 dt = {a.dt} s, "
              f"avg_mode = {a.avg_mode}, overrides {a.sets}")
    res = {"out": a.out, "rows": len(rows), "dt": a.dt, "avg_mode": a.avg_mode, "wall_time_s": wall,
           "final_phi_eig_deg": rows[-1][-2], **info}
    if a.json:
        print(json.dumps(res))
    else:
        print(f"wrote {a.out}: {len(rows)} rows, {wall:.1f} s, final phi_eig {rows[-1][-2]:.6g} deg,"
              f" diverged: {info['diverged']}")


if __name__ == "__main__":
    main()
