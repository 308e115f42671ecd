#!/usr/bin/env python3
"""The dropped B₁u̇ term of (A.12) (docs/ERRATA.md A-14): the nominal, slew and passthrough
scenarios with the gimbal-rate servo ẇ = (u_k − w)/τ_g for τ_g = 0.1 ms … 1 s, in both paths.

    PYTHONPATH=build/python /usr/bin/python3 studies/sgcmg/gimbal_servo_study.py --out DIR

For each scenario and path (fast: double, Dormand–Prince; reference: long double, extrapolation)
it runs the paper's model (servo off, B₁u̇ dropped) and, at each τ_g, the servo with B₁ẇ kept
(`options.gimbal_servo_B1_term = kept`, the physical model) and with it dropped (`dropped`: the
servo's lag alone), each `rcac.run(S, path=P, set=[...])` (the Python module; `rcac run --scenario S
--set options.gimbal_servo_time_constant_s=τ_g --set options.gimbal_servo_B1_term=B --json`), and
from the trace:

  settling_time_s, final_error_deg   rcac's own summary (docs/MODEL.md §6)
  max_abs_w                          max_k |w(t_k)|_∞, rad/s (the gimbal_rate_i_rad_s columns)
  max_abs_u                          max_k |u_k|_∞, rad/s
  max_lag                            max_k |u_k − w(t_k)|_∞, rad/s: the rate step the servo has to make
  max_momentum_drift                 max_k |h_I(t_k) − h_I(0)|, N·m·s, h_I = R_B (J ω + Σ α ν O e₁ − B₁ r)
                                     of (A.B25) with r = w(t_k) (servo) or r = u_k (off, h_I right
                                     after the sample: it jumps by −R_B B₁ (u_k − u_{k−1}) there)
  max_dphi_vs_off_deg                max_k |φ_eig(t_k) − φ_eig,off(t_k)|, deg, against the same path's
                                     paper-model run
  max_dphi_fast_vs_reference_deg     the same between the two paths at this point (fast rows)

Writes DIR/gimbal_servo_study.csv, .md (tables), .png and .svg (DIR: default the current
directory; --name changes the file stem). h_I is evaluated with the plant of the oracle
oracles/sgcmg/rcac_closed_loop.py (J, B₁, Σ α ν O e₁ of (A.9–A.13)) from the trace's R_B, ω, θ; the
oracle is loaded from its file, by its path relative to this one.
"""
import argparse
import csv
import importlib.util
import math
import os
import sys

import numpy as np

import rcac

# The independent plant, for h_I: the oracle, loaded from its file (no sys.path entry).
_spec = importlib.util.spec_from_file_location(
    "rcac_closed_loop", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "oracles", "sgcmg",
                                     "rcac_closed_loop.py"))
py = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(py)

SCENARIOS = {"nominal": None, "slew": None, "passthrough": np.diag([30.0, 22.0, 15.0])}
TAUS_MS = [0.1, 0.3, 1, 3, 10, 30, 100, 300, 1000]
PATHS = [("fast", None), ("reference", "long-double")]


def run(scenario, path, precision, tau_s, b1_term):
    """rcac's summary and the trace's columns as float64 arrays (bit for bit float() of trace.csv)."""
    sets = []
    if tau_s:
        sets = [f"options.gimbal_servo_time_constant_s={tau_s!r}", f"options.gimbal_servo_B1_term={b1_term}"]
    r = rcac.run(scenario, path=path, precision=precision, set=sets)
    return r.summary, {c: r.trace[c] for c in r.trace.columns}


def metrics(summary, tr, plant, servo):
    n = len(tr["k"])
    u = np.column_stack([tr[f"u_{i}"] for i in range(1, 5)])
    w = np.column_stack([tr[f"gimbal_rate_{i}_rad_s"] for i in range(1, 5)]) if servo else None
    rate = w if servo else u
    h = []
    for k in range(n):
        R = np.array([[tr[f"R_B_{i}{j}"][k] for j in range(1, 4)] for i in range(1, 4)])
        om = np.array([tr[f"omega_{i}_rad_s"][k] for i in range(1, 4)])
        th = np.array([tr[f"gimbal_angle_{i}_rad"][k] for i in range(1, 5)])
        J, B1, _, _, hw = plant.matrices(om, th)
        h.append(R @ (J @ om + hw - B1 @ rate[k]))
    h = np.array(h)
    return {
        "settling_time_s": summary["settling_time_s"],
        "final_error_deg": summary["final_error_deg"],
        "diverged": summary["diverged"],
        "max_abs_w": float(np.abs(w).max()) if servo else None,
        "max_abs_u": float(np.abs(u).max()),
        "max_lag": float(np.abs(u - w).max()) if servo else None,
        "max_momentum_drift": float(np.linalg.norm(h - h[0], axis=1).max()),
    }


def fmt(v, spec):
    if v is None:
        return "–"
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)
    return format(v, spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=".", help="directory to write into (default: the current directory)")
    ap.add_argument("--name", default="gimbal_servo_study", help="file stem (default gimbal_servo_study)")
    ap.add_argument("--no-reference", action="store_true", help="fast path only")
    ap.add_argument("--no-dropped", action="store_true", help="skip the lag-only (B1 w_dot dropped) runs")
    ap.add_argument("--replot", action="store_true", help="only redraw OUT.png/.svg from an existing OUT.csv")
    a = ap.parse_args()
    stem = os.path.join(a.out, a.name)
    if a.replot:
        plot(read_rows(stem + ".csv"), stem)
        return
    os.makedirs(a.out, exist_ok=True)
    paths = PATHS[:1] if a.no_reference else PATHS
    rows = []
    phi = {}
    for scenario, J_B in SCENARIOS.items():
        plant = py.CmgPlant(J_B)
        for path, precision in paths:
            configs = [(0.0, "off")] + [(t / 1000, b) for t in TAUS_MS
                                        for b in (["kept"] if a.no_dropped else ["kept", "dropped"])]
            for tau, b1 in configs:
                summary, tr = run(scenario, path, precision, tau, b1)
                m = metrics(summary, tr, plant, tau > 0)
                phi[(scenario, path, tau, b1)] = tr["phi_eig_deg"]
                off = phi[(scenario, path, 0.0, "off")]
                nn = min(len(off), len(tr["phi_eig_deg"]))
                row = {"scenario": scenario, "path": path, "precision": summary["precision"],
                       "tau_g_s": tau, "B1_term": b1, **m,
                       "max_dphi_vs_off_deg": float(np.abs(tr["phi_eig_deg"][:nn] - off[:nn]).max()),
                       "max_dphi_fast_vs_reference_deg": None}
                rows.append(row)
                print(f"{scenario:11s} {path:9s} tau {tau:g} s {b1:7s}: settling {m['settling_time_s']} s, "
                      f"final {m['final_error_deg']:.3g} deg, drift {m['max_momentum_drift']:.2e}", file=sys.stderr)
    if not a.no_reference:
        for r in rows:
            if r["path"] == "fast":
                f = phi[(r["scenario"], "fast", r["tau_g_s"], r["B1_term"])]
                g = phi[(r["scenario"], "reference", r["tau_g_s"], r["B1_term"])]
                nn = min(len(f), len(g))
                r["max_dphi_fast_vs_reference_deg"] = float(np.abs(f[:nn] - g[:nn]).max())
    with open(stem + ".csv", "w", newline="") as f:
        f.write("# rcac gimbal-rate servo study (ERRATA A-14): " + " ".join(sys.argv[1:]) + "\n")
        wr = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        wr.writeheader()
        wr.writerows(rows)
    with open(stem + ".md", "w") as f:
        f.write("<!-- written by studies/sgcmg/gimbal_servo_study.py; do not edit -->\n")
        for scenario in SCENARIOS:
            f.write(f"\n### {scenario}\n\n")
            f.write("| τ_g | B₁ẇ | path | settling (s) | final error (°) | max \\|w\\| (rad/s) | max \\|u_k − w(t_k)\\| (rad/s) "
                    "| max \\|h_I − h_I(0)\\| (N·m·s) | max \\|φ − φ_off\\| (°) | max \\|φ_fast − φ_ref\\| (°) |\n")
            f.write("|---|---|---|---|---|---|---|---|---|---|\n")
            for r in rows:
                if r["scenario"] != scenario:
                    continue
                tau = "off (paper)" if r["tau_g_s"] == 0 else f"{r['tau_g_s'] * 1000:g} ms"
                st = "never" if r["settling_time_s"] is None else f"{r['settling_time_s']:.1f}"
                if r["diverged"]:
                    st += " (diverged)"
                f.write(f"| {tau} | {'–' if r['B1_term'] == 'off' else r['B1_term']} | {r['path']} | {st} | "
                        f"{fmt(r['final_error_deg'], '.3g')} | {fmt(r['max_abs_w'], '.3g')} | {fmt(r['max_lag'], '.3g')} | "
                        f"{fmt(r['max_momentum_drift'], '.2e')} | {fmt(r['max_dphi_vs_off_deg'], '.3g')} | "
                        f"{fmt(r['max_dphi_fast_vs_reference_deg'], '.2e')} |\n")
    plot(rows, stem)


def read_rows(path):
    def value(v):
        if v == "":
            return None
        if v in ("True", "False"):
            return v == "True"
        try:
            return float(v)
        except ValueError:
            return v
    with open(path) as f:
        return [{k: value(v) for k, v in r.items()} for r in csv.DictReader(l for l in f if not l.startswith("#"))]


def plot(rows, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 3, figsize=(13, 7), constrained_layout=True, sharex=True)
    styles = {("fast", "kept"): "o-", ("reference", "kept"): "x--", ("fast", "dropped"): "s:",
              ("reference", "dropped"): "+:"}
    for c, scenario in enumerate(SCENARIOS):
        for (path, b1), st in styles.items():
            pts = [r for r in rows if r["scenario"] == scenario and r["path"] == path and r["B1_term"] == b1]
            if not pts:
                continue
            x = [r["tau_g_s"] for r in pts]
            label = f"{path}, B₁ẇ {b1}" + (" (lag only)" if b1 == "dropped" else "")
            axes[0, c].semilogx(x, [r["settling_time_s"] if r["settling_time_s"] is not None else np.nan for r in pts],
                                st, label=label)
            axes[1, c].loglog(x, [max(r["max_dphi_vs_off_deg"], 1e-16) for r in pts], st, label=label)
        off = [r for r in rows if r["scenario"] == scenario and r["B1_term"] == "off" and r["path"] == "fast"][0]
        if off["settling_time_s"] is not None:
            axes[0, c].axhline(off["settling_time_s"], color="0.5", linestyle=":", label="off (paper)")
        if all(r["settling_time_s"] is None for r in rows if r["scenario"] == scenario):
            axes[0, c].text(0.5, 0.5, "never settles within the run\n(servo off and every τ_g, both paths)",
                            transform=axes[0, c].transAxes, ha="center", va="center")
        axes[0, c].set_title(scenario)
        axes[0, c].set_ylabel("settling time (s); missing: never")
        axes[1, c].set_ylabel("max |φ_eig − φ_eig,off| (°)")
        axes[1, c].set_xlabel("servo time constant τ_g (s)")
        for ax in axes[:, c]:
            ax.grid(True, which="both", alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle("Gimbal-rate servo ẇ = (u_k − w)/τ_g (A-14): with B₁ẇ kept (physical) and dropped (lag only)",
                 fontsize=11)
    for ext in ("png", "svg"):
        fig.savefig(f"{out}.{ext}", dpi=110)
    print(f"wrote {out}.png, .svg (and with a run, .csv and .md)", file=sys.stderr)


if __name__ == "__main__":
    main()
