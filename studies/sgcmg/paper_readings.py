#!/usr/bin/env python3
"""The paper's published numbers against the readings of its text (docs/ERRATA.md
"Reconciliation with the published numbers").

    PYTHONPATH=build/python /usr/bin/python3 studies/sgcmg/paper_readings.py --out DIR

The paper reports, for the nominal scenario, T_s = 12.3 s and a final error of 1.1e-7 deg, and for
gimbal-lock the command reached at 357.8 s with a final error of 3.88e-5 deg.  This tool runs every
reading below on nominal and on gimbal-lock, and evaluates each run's eigenangle trace under every
metric definition below, so that a reading "explains" a number only if the same run gives it.

Readings of the controller and of the loop (one run each):
  * A-1 x A-2 x A-3 x A-4: the options of `rcac run` (3 x 2 x 2 x 2 = 24; run with `rcac.run`, the
    Python module), fast path (double,
    Dormand-Prince 5(4), ode45's method), at the path's tolerance and at ode45's default RelTol 1e-3.
  * readings the C++ has no option for, run in an independent NumPy/SciPy loop (the plant of
    oracles/sgcmg/rcac_closed_loop.py, the controller below written from docs/MODEL.md §4):
      - hold: u_k applied on [t_k, t_k+1) (the default), or one sample late, on [t_k+1, t_k+2)
        (a computational delay: the measurement at t_k, the control after the step);
      - k_w: u_k = 0 for k < k_w (default) or for k <= k_w;
      - A-2 as printed with the control penalty on Phi_k Theta (the C++ option) or on Phi_{k-1} Theta
        (the regressor that the filter uses);
      - integrator: RK45 at rtol 1e-10 (default) or as MATLAB's ode45 defaults (RelTol 1e-3,
        AbsTol 1e-6, MaxStep = interval / 10);
      - attitude: R_B integrated as nine entries (default, as (A.1) in ode45), or put back on SO(3)
        at every sample (what a quaternion or a re-orthonormalizing code would give); this matters
        for the acos form of (A.36), which turns a drift of tr R~ by d into an angle sqrt(d).
Metric definitions (from the same trace):
  * eigenangle: atan2 form (the project's) or acos((tr R~ - 1)/2) in double, as (A.36) is printed
    (MATLAB: real part of acos, so an argument rounded above 1 gives 0);
  * settling: last entry into the band phi <= 3 deg (the project's), first entry, and the bands 2 %
    and 5 % of the initial 150 deg (3, 7.5 deg), 1 deg;
  * final error: mean over the samples of the last 1 s (the project's: 11 samples), the last sample,
    the mean over t > t_end - 1 s (10 samples).

Writes DIR/paper_readings.csv (one row per run and metric), DIR/paper_readings.md (the tables of
docs/ERRATA.md) (DIR: default the current directory; --name changes the file stem), and prints the
readings nearest to each published number.  About 4 minutes. The independent loop's plant is the
oracle oracles/sgcmg/rcac_closed_loop.py, loaded from its file by its path relative to this one.
"""
import argparse
import csv
import importlib.util
import itertools
import json
import math
import os
import sys

import numpy as np
from scipy.integrate import solve_ivp

import rcac

HERE = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("independent", os.path.join(HERE, "..", "..", "oracles", "sgcmg",
                                                                           "rcac_closed_loop.py"))
ind = importlib.util.module_from_spec(spec)
spec.loader.exec_module(ind)

PUBLISHED = {"nominal": (12.3, 1.1e-7), "gimbal-lock": (357.8, 3.88e-5)}
TS = 0.1


# ------------------------------------------------------------------ metrics
def eigenangle_acos_deg(Rt):
    """(A.36) literally, in double: acos((tr R~ - 1)/2); MATLAB's real(acos(x)) is 0 for x > 1."""
    c = 0.5 * (Rt[0, 0] + Rt[1, 1] + Rt[2, 2] - 1.0)
    return 0.0 if c >= 1.0 else math.degrees(math.acos(max(c, -1.0)))


def metrics(t, phi, phi0=150.0):
    """Every settling and final-error definition of the module docstring, from one trace."""
    t = np.asarray(t)
    phi = np.asarray(phi)
    out = {}

    def last_entry(band):
        if phi[-1] > band:
            return None
        above = np.nonzero(phi > band)[0]
        return 0.0 if above.size == 0 else float(t[above[-1] + 1])

    def first_entry(band):
        below = np.nonzero(phi <= band)[0]
        return None if below.size == 0 else float(t[below[0]])

    out["Ts_last_3deg"] = last_entry(3.0)
    out["Ts_first_3deg"] = first_entry(3.0)
    out["Ts_last_5pct"] = last_entry(0.05 * phi0)
    out["Ts_last_1deg"] = last_entry(1.0)
    t_end = t[-1]
    out["final_mean_last_1s"] = float(phi[t >= t_end - 1.0 - 1e-9].mean())
    out["final_last_sample"] = float(phi[-1])
    out["final_mean_after_end_minus_1s"] = float(phi[t > t_end - 1.0 + 1e-9].mean())
    return out


# ------------------------------------------------------------------ C++ runs (rcac.run, the module)
def rcac_trace(scenario, opts, tol):
    sets = [f"options.{k}={v}" for k, v in opts.items()]
    r = rcac.run(scenario, path="fast", set=sets, tolerance=tol)  # a diverged run is returned, not raised
    tr = r.trace  # float64, bit for bit float() of trace.csv's text
    t = tr["t_s"].tolist()
    phi = tr["phi_eig_deg"].tolist()
    sc = ind.scenario(scenario, None)
    Rc = ind.rodrigues(math.radians(sc["Rc"][0]), sc["Rc"][1])
    R = {(i, j): tr[f"R_B_{i}{j}"].tolist() for i in (1, 2, 3) for j in (1, 2, 3)}
    phi_acos = []
    for n in range(len(t)):
        R_B = np.array([[R[(i, j)][n] for j in (1, 2, 3)] for i in (1, 2, 3)])
        phi_acos.append(eigenangle_acos_deg(Rc.T @ R_B))
    # The equivalent command line, as the table records it.
    args = ["rcac", "run", "--scenario", scenario, "--path", "fast", "--json"]
    for kv in sets:
        args += ["--set", kv]
    if tol:
        args += ["--tolerance", tol]
    return t, phi, phi_acos, " ".join(args), r.diverged


# ------------------------------------------------------------------ independent loop with the other readings
class Controller:
    """(A.24-A.31) with the readings of the docstring; R_z = eta_z I, R_u = eta_u I, P_0 = I / eta_Theta."""

    def __init__(self, H, control_term, theta_for_control, adapt_during_wait, kw_rule, n_c=2, eta_z=1.0,
                 eta_u=1.0, eta_theta=0.01, k_w=5):
        self.H, self.n_c, self.k_w = H, n_c, k_w
        self.lz, self.lu = H.shape
        self.control_term, self.theta_for_control = control_term, theta_for_control
        self.adapt_during_wait, self.kw_rule = adapt_during_wait, kw_rule
        self.eta_z, self.eta_u = eta_z, eta_u
        self.l_phi = n_c * (self.lu + self.lz)
        self.theta = np.zeros(self.lu * self.l_phi)
        self.P = np.eye(self.theta.size) / eta_theta
        self.u_hist = [np.zeros(self.lu)] * n_c
        self.z_hist = [np.zeros(self.lz)] * n_c
        self.phi_prev = np.zeros(self.l_phi)
        self.u_prev = np.zeros(self.lu)

    def Phi(self, phi):
        return np.kron(phi[None, :], np.eye(self.lu))  # Phi = phi^T kron I

    def update(self, z, phi):
        Phi_f = self.H @ self.Phi(self.phi_prev)
        u_f = self.H @ self.u_prev
        if self.control_term == "filtered":  # A-2 default
            Psi, y = Phi_f, -(self.eta_z / (self.eta_z + self.eta_u)) * (z - u_f)
            w_inv = np.full(self.lz, 1.0 / (self.eta_z + self.eta_u))
        else:  # A-2 as printed: eta_z |z + Phi_f Th - u_f|^2 + eta_u |Phi_i Th|^2, i = k or k-1
            Phi_u = self.Phi(phi if self.control_term == "unfiltered" else self.phi_prev)
            Psi = np.vstack([Phi_f, Phi_u])
            y = np.concatenate([u_f - z, np.zeros(self.lu)])
            w_inv = np.concatenate([np.full(self.lz, 1.0 / self.eta_z), np.full(self.lu, 1.0 / self.eta_u)])
        U = self.P @ Psi.T
        G = np.diag(w_inv) + Psi @ U
        G = 0.5 * (G + G.T)
        sol = np.linalg.solve(G, np.column_stack([Psi @ self.theta - y, U.T]))
        self.theta = self.theta - U @ sol[:, 0]
        P = self.P - U @ sol[:, 1:]
        self.P = 0.5 * (P + P.T)

    def step(self, k, z):
        phi = np.concatenate(self.u_hist + self.z_hist)
        adapt = k >= 1 and (self.adapt_during_wait or k >= self.k_w)
        waiting = k < self.k_w if self.kw_rule == "k<k_w" else k <= self.k_w

        def law():
            return np.zeros(self.lu) if waiting else self.Phi(phi) @ self.theta

        if self.theta_for_control == "printed":
            u = law()
        if adapt:
            self.update(z, phi)
        if self.theta_for_control == "updated":
            u = law()
        self.u_prev, self.phi_prev = u, phi
        self.u_hist = [u] + self.u_hist[:-1]
        self.z_hist = [z.copy()] + self.z_hist[:-1]
        return u


def python_trace(scenario, control_term, theta_for_control, adapt_during_wait, hold, kw_rule, integrator,
                 attitude="nine-entries"):
    sc = ind.scenario(scenario, None)
    plant = ind.CmgPlant()
    ctrl = Controller(ind.H_CMG, control_term, theta_for_control, adapt_during_wait, kw_rule)
    N = int(round(sc["T"] / TS))
    x = plant.initial_state(np.radians(sc["theta0_deg"]))
    Rc = ind.rodrigues(math.radians(sc["Rc"][0]), sc["Rc"][1])
    kw = dict(rtol=1e-10, atol=1e-12) if integrator == "tight" else dict(rtol=1e-3, atol=1e-6, max_step=TS / 10)
    t_list, phi, phi_acos = [], [], []
    applied = np.zeros(4)  # the control held over the coming interval
    for k in range(N + 1):
        t = round(k * TS, 12)
        if attitude == "projected":  # R_B put back on SO(3) at every sample (nearest rotation, by SVD)
            U, _, Vt = np.linalg.svd(x[0:9].reshape(3, 3))
            x = x.copy()
            x[0:9] = (U @ Vt).ravel()
        z, Rt = ind.performance(x[0:9].reshape(3, 3), x[9:12], Rc, np.zeros(3))
        t_list.append(t)
        phi.append(ind.eigenangle_deg(Rt))
        phi_acos.append(eigenangle_acos_deg(Rt))
        if k == N or not np.all(np.isfinite(x)) or np.linalg.norm(x[9:12]) > 10:
            break
        u = ctrl.step(k, z)
        if not np.all(np.isfinite(u)) or np.max(np.abs(u)) > 1e3:
            break  # gimbal rates beyond 1000 rad/s: diverged (the C++ stops on its step budget)
        if hold == "same-sample":
            applied = u
        sol = solve_ivp(plant.rhs, (t, t + TS), x, method="RK45", args=(applied, np.zeros(3)), **kw)
        x = sol.y[:, -1]
        if hold == "next-sample":
            applied = u  # u_k acts from t_{k+1}
    diverged = len(t_list) < N + 1
    return t_list, phi, phi_acos, diverged


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=".", help="directory to write into (default: the current directory)")
    ap.add_argument("--name", default="paper_readings", help="file stem (default paper_readings)")
    ap.add_argument("--scenarios", default="nominal,gimbal-lock")
    ap.add_argument("--skip-python", action="store_true", help="only the C++ option grid")
    a = ap.parse_args()
    rows = []

    def record(scenario, source, reading, t, phi, phi_acos, diverged, command):
        for form, series in (("atan2", phi), ("acos-double", phi_acos)):
            m = metrics(t, series)
            rows.append(dict(scenario=scenario, source=source, reading=reading, eigenangle=form, diverged=diverged,
                             command=command, **m))

    for scenario in a.scenarios.split(","):
        for cu, ct, th, aw in itertools.product(["symmetric", "literal", "joseph"], ["filtered", "unfiltered"],
                                                ["printed", "updated"], ["true", "false"]):
            opts = dict(covariance_update=cu, control_term=ct, Theta_for_control=th, adapt_during_wait=aw)
            for tol in ([None, "1e-3"] if cu == "symmetric" else [None]):
                t, phi, phi_acos, cmd, div = rcac_trace(scenario, opts, tol)
                reading = f"A-1 {cu}, A-2 {ct}, A-3 {th}, A-4 {aw}" + (f", tol {tol}" if tol else "")
                record(scenario, "rcac fast", reading, t, phi, phi_acos, div, cmd)
                print(f"{scenario}: {reading}: Ts {rows[-2]['Ts_last_3deg']}", file=sys.stderr)
        if a.skip_python:
            continue
        if scenario != "nominal":
            # 400 s in Python: the default reading under ode45's defaults, and the nominal
            # scenario's nearest reading (A-2 printed, A-3 updated, u one sample late), whose
            # gimbal-lock result is the check of it against a second published number.
            for ct, th, hold, integ in [("filtered", "printed", "same-sample", "ode45"),
                                        ("unfiltered", "updated", "next-sample", "tight")]:
                t, phi, phi_acos, div = python_trace(scenario, ct, th, True, hold, "k<k_w", integ)
                record(scenario, "python", f"A-2 {ct}, A-3 {th}, A-4 true, hold {hold}, u=0 for k<k_w, "
                       f"RK45 {'ode45 defaults' if integ == 'ode45' else integ}, R_B nine-entries", t, phi,
                       phi_acos, div, f"/usr/bin/python3 studies/sgcmg/paper_readings.py (python_trace {scenario} {ct} "
                       f"{th} True {hold} k<k_w {integ} nine-entries)")
            continue
        for ct, th, aw, hold, kwr, integ in itertools.product(
                ["filtered", "unfiltered", "unfiltered-phi-k-1"], ["printed", "updated"], [True, False],
                ["same-sample", "next-sample"], ["k<k_w", "k<=k_w"], ["tight"]):
            t, phi, phi_acos, div = python_trace(scenario, ct, th, aw, hold, kwr, integ)
            reading = f"A-2 {ct}, A-3 {th}, A-4 {str(aw).lower()}, hold {hold}, u=0 for {kwr}, RK45 {integ}"
            cmd = ("/usr/bin/python3 studies/sgcmg/paper_readings.py (python_trace " +
                   f"{scenario} {ct} {th} {aw} {hold} {kwr} {integ})")
            record(scenario, "python", reading, t, phi, phi_acos, div, cmd)
            print(f"{scenario}: {reading}: Ts {rows[-2]['Ts_last_3deg']}", file=sys.stderr)
        for (ct, th, aw), (integ, att) in itertools.product(
                [("filtered", "printed", True), ("unfiltered", "updated", False), ("unfiltered", "updated", True)],
                [("ode45", "nine-entries"), ("tight", "projected"), ("ode45", "projected")]):
            t, phi, phi_acos, div = python_trace(scenario, ct, th, aw, "same-sample", "k<k_w", integ, att)
            reading = (f"A-2 {ct}, A-3 {th}, A-4 {str(aw).lower()}, hold same-sample, u=0 for k<k_w, "
                       f"RK45 {'ode45 defaults' if integ == 'ode45' else integ}, R_B {att}")
            record(scenario, "python", reading, t, phi, phi_acos, div,
                   f"/usr/bin/python3 studies/sgcmg/paper_readings.py (python_trace {scenario} {ct} {th} {aw} "
                   f"same-sample k<k_w {integ} {att})")

    keys = list(rows[0].keys())
    os.makedirs(a.out, exist_ok=True)
    stem = os.path.join(a.out, a.name)
    with open(stem + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)

    def fmt(v, digits=3):
        return "never" if v is None else f"{v:.{digits}g}"

    with open(stem + ".md", "w") as f:
        for scenario in a.scenarios.split(","):
            ts_pub, fe_pub = PUBLISHED[scenario]
            f.write(f"\n### {scenario}: published T_s = {ts_pub} s, final error {fe_pub:g} deg\n\n")
            f.write("| source | reading | T_s last 3° | first 3° | last 7.5° | last 1° | final: mean last 1 s "
                    "(atan2) | (acos in double) | last sample (acos) |\n|---|---|---|---|---|---|---|---|---|\n")
            by = {}
            for r in rows:
                if r["scenario"] == scenario:
                    by.setdefault((r["source"], r["reading"]), {})[r["eigenangle"]] = r
            for (src, reading), d in by.items():
                at, ac = d["atan2"], d["acos-double"]
                f.write(f"| {src} | {reading}{' (diverged)' if at['diverged'] else ''} | {fmt(at['Ts_last_3deg'])} | "
                        f"{fmt(at['Ts_first_3deg'])} | {fmt(at['Ts_last_5pct'])} | {fmt(at['Ts_last_1deg'])} | "
                        f"{fmt(at['final_mean_last_1s'])} | {fmt(ac['final_mean_last_1s'])} | "
                        f"{fmt(ac['final_last_sample'])} |\n")
    # The nearest readings to each published number, over every settling definition.
    for scenario in a.scenarios.split(","):
        ts_pub, fe_pub = PUBLISHED[scenario]
        cands = []
        for r in rows:
            if r["scenario"] != scenario:
                continue
            for key in ("Ts_last_3deg", "Ts_first_3deg", "Ts_last_5pct", "Ts_last_1deg"):
                if r[key] is not None:
                    cands.append((abs(r[key] - ts_pub), key, r))
        cands.sort(key=lambda c: c[0])
        print(f"\n{scenario}: published T_s {ts_pub} s; nearest:")
        for d, key, r in cands[:8]:
            print(f"  {key} = {r[key]:.4g} s ({r['eigenangle']}), final {r['final_mean_last_1s']:.3g} deg: "
                  f"{r['source']}: {r['reading']}")


if __name__ == "__main__":
    main()
