#!/usr/bin/python3
"""B-4 figures from the results of b4_scan.py --out DIR (results.json, traces/).

Writes PNG and SVG into --out (default: the current directory):
  b4_settling_RU       settling time (orbits) to 3 deg and to 1 deg over R_U, rows = the 12 scenarios
  b4_settling_eps      settling time to 3 deg over eps, one panel per R_U of the eps scan
  b4_settling_alpha    settling time to 3 deg over alpha, one panel per R_U of the alpha scan
  b4_settling_readings settling time to 3 deg for the readings R_U = 10 eps and R_U = 10 eps^2
  b4_phi_reading_10eps phi_eig against time, averaged vs decentralized, R_U = 10 eps = 1e-4 (eps = 1e-5),
                       one panel per inertia and manoeuvre, max coil dipole in the legend
  b4_phi_published     the same for the published tuning R_U = 10
  b4_dipole_reading_10eps  max_i |d_i| against time for the runs of b4_phi_reading_10eps
Cells: a number = settling time in orbits; "-" (grey) = not settled within the run; "X" (black) = diverged.

Usage: /usr/bin/python3 studies/magnetic/b4_plot.py --results DIR [--out FIGURES]
(reads files only: no rcac needed)
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from b4_results import CONTROLLERS, INERTIAS, MANEUVERS, ORBIT_S, SCENARIOS, key, load  # noqa: E402

VMAX = 10.0
CMAP = plt.get_cmap("viridis_r")
NOT_SETTLED = "#d0d0d0"
DIVERGED = "#000000"


def label_g(x):
    return f"{x:g}"


def cell(r, field):
    """(value for the colour map or nan, text, state) of one run."""
    if r is None:
        return np.nan, "n/a", "missing"
    if r["diverged"]:
        return np.nan, "X", "diverged"
    v = r[field]
    if v is None:
        return np.nan, "–", "never"
    return v / ORBIT_S, f"{v / ORBIT_S:.1f}", "settled"


def heat(ax, rows, cols, get, field, title, xlabel, collabels):
    """rows: scenario names; cols: column keys; get(scenario, col) -> run or None."""
    n, m = len(rows), len(cols)
    rgba = np.zeros((n, m, 4))
    texts = []
    norm = mcolors.Normalize(0, VMAX)
    for i, s in enumerate(rows):
        for j, c in enumerate(cols):
            v, t, state = cell(get(s, c), field)
            if state == "settled":
                rgba[i, j] = CMAP(norm(v))
            elif state == "diverged":
                rgba[i, j] = mcolors.to_rgba(DIVERGED)
            else:
                rgba[i, j] = mcolors.to_rgba(NOT_SETTLED)
            dark = state == "diverged" or (state == "settled" and v > 0.55 * VMAX)
            texts.append((j, i, t, "white" if dark else "black"))
    ax.imshow(rgba, aspect="auto", interpolation="nearest")
    for j, i, t, col in texts:
        ax.text(j, i, t, ha="center", va="center", fontsize=7, color=col)
    ax.set_xticks(range(m))
    ax.set_xticklabels(collabels, fontsize=7, rotation=0)
    ax.set_yticks(range(n))
    ax.set_yticklabels([s.replace("-decentralized", "-decentr.") for s in rows], fontsize=7)
    ax.set_xlabel(xlabel, fontsize=8)
    ax.set_title(title, fontsize=9)
    for i in range(1, n):
        if i % 2 == 0:
            ax.axhline(i - 0.5, color="white", lw=1.5)


def legend_bar(fig, ax_list):
    sm = plt.cm.ScalarMappable(cmap=CMAP, norm=mcolors.Normalize(0, VMAX))
    cb = fig.colorbar(sm, ax=ax_list, fraction=0.03, pad=0.02)
    cb.set_label("settling time (orbits of 5615 s)", fontsize=8)
    from matplotlib.patches import Patch
    fig.legend(handles=[Patch(color=NOT_SETTLED, label="– not settled within 10 orbits"),
                        Patch(color=DIVERGED, label="X diverged (|ω| > 10 rad/s)")],
               loc="lower center", ncol=2, fontsize=8, frameon=False)


def save(fig, figures, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(figures, f"{name}.{ext}"), dpi=130)
    plt.close(fig)
    print(f"wrote {figures}/{name}.png, .svg")


def phi_figure(runs_by, meta, tdir, R_U, eps, alpha, title, name, figures, dipole=False):
    fig, axes = plt.subplots(2, 3, figsize=(13, 7), sharex=True, sharey=True)
    for a_i, m in enumerate(MANEUVERS):
        for b_i, inert in enumerate(INERTIAS):
            ax = axes[a_i, b_i]
            for c, color in zip(CONTROLLERS, ("tab:blue", "tab:orange")):
                r = runs_by.get((f"{m}-{inert}-{c}", key(R_U), key(eps), key(alpha)))
                if r is None or "trace_file" not in r:
                    continue
                d = np.loadtxt(os.path.join(tdir, r["trace_file"]), delimiter=",", comments="#", ndmin=2)
                t = d[:, 0] / ORBIT_S
                y = d[:, 3] if dipole else d[:, 1]
                st = ("diverged" if r["diverged"] else "not settled" if r["settling_time_s"] is None
                      else f"settles {r['settling_time_orbits']:.2f} orb")
                lab = f"{c}: {st}, max |d_i| = {r['max_dipole_Am2']:.3g} A·m²"
                ax.plot(t, np.maximum(y, 1e-12) if dipole else y, color=color, lw=1.1, label=lab)
                if r["diverged"]:
                    ax.plot(t[-1], y[-1], "x", color=color, ms=9, mew=2)
            if not dipole:
                for thr, ls in ((3, "--"), (1, ":")):
                    ax.axhline(thr, color="grey", ls=ls, lw=0.8)
                ax.set_yscale("log")
                ax.set_ylim(1e-3, 300)
            else:
                ax.set_yscale("log")
            ax.set_title(f"{m}, {inert}", fontsize=10)
            ax.legend(fontsize=7, loc="lower left" if not dipole else "upper right")
            ax.grid(True, which="major", alpha=0.3)
            ax.set_xlim(0, meta["orbits"])
            if a_i == 1:
                ax.set_xlabel("time (orbits of 5615 s)")
            if b_i == 0:
                ax.set_ylabel("max_i |d_i| (A·m²)" if dipole else "φ_eig (deg); dashed 3°, dotted 1°")
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    save(fig, figures, name)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", default=".", help="the directory b4_scan.py --out wrote (default: the current one)")
    ap.add_argument("--out", dest="figures", default=".",
                    help="where the figures go (default: the current directory)")
    a = ap.parse_args()
    meta, runs, by = load(a.results)
    g = meta["grids"]
    P = meta["published"]
    E, AL = key(P["epsilon"]), key(P["alpha"])
    os.makedirs(a.figures, exist_ok=True)
    rows = [s for s in SCENARIOS if s in meta["scenarios"]]
    sub = f"{meta['rcac']['version']}, fast path, {meta['orbits']:g} orbits per run"

    # (a) R_U
    RU = sorted(g["RU"], reverse=True)
    fig, axes = plt.subplots(1, 2, figsize=(15, 6.2))
    for ax, field, thr in zip(axes, ("settling_time_s", "settling_1deg_s"), ("3°", "1°")):
        heat(ax, rows, RU, lambda s, c: by.get((s, key(c), E, AL)), field,
             f"settling to φ_eig ≤ {thr} (orbits); ε = {E:g}, α = {AL:g}", "R_U (R_U I; published 10)",
             [label_g(x) for x in RU])
    fig.suptitle(f"B-4: settling time over R_U ({sub})", fontsize=11)
    fig.subplots_adjust(left=0.14, right=0.9, bottom=0.16, top=0.88, wspace=0.35)
    legend_bar(fig, list(axes))
    save(fig, a.figures, "b4_settling_RU")

    # (b) eps and alpha
    for what, grid, rus, fixed in (("eps", g["eps"], g["eps_RU"], "α = %g" % AL),
                                   ("alpha", g["alpha"], g["alpha_RU"], "ε = %g" % E)):
        cols = sorted(grid, reverse=(what == "eps"))
        fig, axes = plt.subplots(1, len(rus), figsize=(3.6 * len(rus) + 1.5, 6.2), squeeze=False)
        axes = axes[0]
        for ax, ru in zip(axes, sorted(rus, reverse=True)):
            if what == "eps":
                get = (lambda ru: lambda s, c: by.get((s, key(ru), key(c), AL)))(ru)
            else:
                get = (lambda ru: lambda s, c: by.get((s, key(ru), E, key(c))))(ru)
            heat(ax, rows, cols, get, "settling_time_s", f"R_U = {ru:g}", "ε" if what == "eps" else "α (1/(kg·m²))",
                 [label_g(x) for x in cols])
        for ax in axes[1:]:
            ax.set_yticklabels([])
        fig.suptitle(f"B-4: settling to φ_eig ≤ 3° (orbits) over {'ε' if what == 'eps' else 'α'}, {fixed} "
                     f"({sub}){'; α is not used by the decentralized (B.67)' if what == 'alpha' else ''}",
                     fontsize=10)
        fig.subplots_adjust(left=0.12, right=0.9, bottom=0.16, top=0.88, wspace=0.08)
        legend_bar(fig, list(axes))
        save(fig, a.figures, f"b4_settling_{what}")

    # readings
    reps = sorted(g["readings_eps"], reverse=True)
    fig, axes = plt.subplots(1, 2, figsize=(11, 6.2))
    for ax, (fac, lab) in zip(axes, ((lambda e: 10 * e, "R_U = 10 ε"), (lambda e: 10 * e * e, "R_U = 10 ε²"))):
        heat(ax, rows, reps, (lambda fac: lambda s, e: by.get((s, key(fac(e)), key(e), AL)))(fac), "settling_time_s",
             f"{lab}, α = {AL:g}", "ε (R_U given under each)",
             [f"{e:g}\n({key(fac(e)):g})" for e in reps])
    axes[1].set_yticklabels([])
    fig.suptitle(f"B-4: readings of Table 2's R_U = 10 I: settling to φ_eig ≤ 3° (orbits) ({sub})", fontsize=10)
    fig.subplots_adjust(left=0.16, right=0.88, bottom=0.18, top=0.88, wspace=0.08)
    legend_bar(fig, list(axes))
    save(fig, a.figures, "b4_settling_readings")

    # (c) phi against time
    tdir = os.path.join(a.results, "traces")
    ru10e = key(10 * E)
    phi_figure(by, meta, tdir, ru10e, E, AL,
               f"φ_eig, averaged vs decentralized, reading R_U = 10 ε = {ru10e:g} (ε = {E:g}, α = {AL:g}, n_c = 10, P0 = 100); {sub}",
               "b4_phi_reading_10eps", a.figures)
    phi_figure(by, meta, tdir, ru10e, E, AL,
               f"largest coil dipole, averaged vs decentralized, R_U = 10 ε = {ru10e:g} (ε = {E:g}, α = {AL:g}); {sub}",
               "b4_dipole_reading_10eps", a.figures, dipole=True)
    phi_figure(by, meta, tdir, P["R_U"], E, AL,
               f"φ_eig, averaged vs decentralized, published tuning R_U = {P['R_U']:g} (ε = {E:g}, α = {AL:g}); {sub}",
               "b4_phi_published", a.figures)


if __name__ == "__main__":
    main()
