#!/usr/bin/env python3
"""The System A study's figures (the equivalents of the paper's Figs. 6-12) from sweep tables and traces.

Usage (from the repository root, Debian's python3 with python3-matplotlib):
    PYTHONPATH=build/python /usr/bin/python3 studies/sgcmg/study_figures.py --out OUT [--data DIR] [--jobs 2] [--reuse]

It runs, with the fast path, through the Python module:
  - the five sweeps (rcac.sweep(NAME, jobs=J, out=DIR/sweeps/NAME), as rcac sweep), unless --reuse
    is given and DIR already holds them (DIR/sweeps/NAME/table.csv); a sweep stopped by Ctrl-C
    resumes where it stopped when the script is run again;
  - the slew, passthrough, gimbal-lock and thrusters scenarios (rcac.run(NAME, path="fast",
    out=DIR/traces/NAME));
then draws, as PNG and SVG into --out (default: the current directory):
  study_angle_sweep       settling time and final error against the command angle, per axis
  study_inertia_grid      settling time over the principal-moment grid, one panel per lambda1
  study_rotated_inertia   settling time and final error against the inertia rotation angle
  study_misalignment      settling time and final error against the misalignment angle, per axis
  study_passthrough       min singular value of B_CMG over the grid (no noise), below 0.1 marked
  study_time_<scenario>   eigenangle, gimbal rates, gimbal angles and min sv(B_CMG) against time
  study_cmg_vs_thrusters  eigenangle against time, the gimbal-lock CMG run and its thruster variant
and prints (and writes to OUT/summary.txt) the numbers docs/RESULTS.md quotes from the tables.
Every figure's data comes from the files in DIR; docs/RESULTS.md gives the command and what each shows.
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import rcac  # noqa: E402

SWEEPS = ["angle-sweep", "inertia-grid", "rotated-inertia", "passthrough", "misalignment"]
TRACES = ["slew", "passthrough", "gimbal-lock", "thrusters"]
AXES = [("111", "[1 1 1]"), ("e1", "e1"), ("e2", "e2"), ("e3", "e3")]


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def num(x):
    return float(x) if x not in ("", None) else math.nan


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=130, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {out}/{name}.png, .svg")


def settling_and_error(rows, xkey, xlabel, title, out, name, by_axis):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    groups = [(lab, [r for r in rows if r["axis"] == key]) for key, lab in AXES] if by_axis else [("", rows)]
    for lab, g in groups:
        x = [num(r[xkey]) for r in g]
        a1.plot(x, [num(r["settling_time_s"]) for r in g], ".-", ms=3, lw=0.8, label=f"axis {lab}" if lab else None)
        a2.semilogy(x, [max(num(r["final_error_deg"]), 1e-12) for r in g], ".-", ms=3, lw=0.8, label=f"axis {lab}" if lab else None)
    a1.set_ylabel("settling time (s)\n(phi_eig <= 3 deg from then on)")
    a2.set_ylabel("final error (deg)\n(mean phi_eig, last 1 s)")
    a2.set_xlabel(xlabel)
    a1.set_title(title)
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
        if by_axis:
            a.legend(fontsize=8)
    never = sum(1 for r in rows if math.isnan(num(r["settling_time_s"])))
    if never:
        a1.text(0.01, 0.95, f"{never} runs never settle (not drawn)", transform=a1.transAxes, va="top", fontsize=8)
    save(fig, out, name)


def inertia_grid(rows, value_key, label, title, out, name, mark_below=None, log=False):
    fig, axs = plt.subplots(1, 4, figsize=(15, 3.8))
    for ax, l1 in zip(axs, (8.0, 10.0, 20.0, 30.0)):
        g = [r for r in rows if num(r["lambda1_kgm2"]) == l1]
        x = [num(r["lambda2_kgm2"]) for r in g]
        y = [num(r["lambda3_kgm2"]) for r in g]
        v = [num(r[value_key]) for r in g]
        if log:
            v = [math.log10(max(t, 1e-12)) for t in v]
        sc = ax.scatter(x, y, c=v, s=22, cmap="viridis")
        if mark_below is not None:
            low = [r for r in g if num(r[value_key]) < mark_below]
            ax.scatter([num(r["lambda2_kgm2"]) for r in low], [num(r["lambda3_kgm2"]) for r in low], s=70,
                       facecolors="none", edgecolors="red", label=f"< {mark_below}")
            if low:
                ax.legend(fontsize=8, loc="upper left")
        ax.set_title(f"lambda1 = {l1:g} kg m^2", fontsize=10)
        ax.set_xlabel("lambda2 (kg m^2)")
        ax.set_ylabel("lambda3 (kg m^2)")
        ax.grid(True, alpha=0.3)
        fig.colorbar(sc, ax=ax, label=label)
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, out, name)


def time_histories(trace, title, out, name):
    rows = read_csv(trace)
    t = [num(r["t_s"]) for r in rows]
    fig, axs = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    axs[0].semilogy(t, [max(num(r["phi_eig_deg"]), 1e-12) for r in rows], lw=0.9)
    axs[0].set_ylabel("eigenangle phi_eig (deg)")
    for i in range(1, 5):
        axs[1].plot(t, [num(r[f"u_{i}"]) for r in rows], lw=0.8, label=f"CMG {i}")
        axs[2].plot(t, [math.degrees(num(r[f"gimbal_angle_{i}_rad"])) for r in rows], lw=0.8, label=f"CMG {i}")
    axs[1].set_ylabel("gimbal rate u (rad/s)")
    axs[2].set_ylabel("gimbal angle (deg)")
    axs[3].plot(t, [num(r["min_sv_B_cmg"]) for r in rows], lw=0.9)
    axs[3].set_ylabel("min sv(B_CMG)\n(N m s/rad)")
    axs[3].set_xlabel("t (s)")
    for a in axs:
        a.grid(True, alpha=0.3)
    axs[1].legend(fontsize=7, ncol=4)
    axs[0].set_title(title)
    save(fig, out, name)


def median(v):
    v = sorted(v)
    return v[len(v) // 2] if v else math.nan


def summary(tab):
    """The numbers docs/RESULTS.md quotes, from the sweep tables."""
    lines = []
    p = lines.append
    for s in SWEEPS:
        rows = tab[s]
        ts = [num(r["settling_time_s"]) for r in rows]
        fe = [num(r["final_error_deg"]) for r in rows]
        settled = [t for t in ts if not math.isnan(t)]
        p(f"{s}: {len(rows)} points, {len(settled)} settle (median {median(settled):.1f} s, max {max(settled):.1f} s), "
          f"final error median {median(fe):.3g} deg, range {min(fe):.3g}..{max(fe):.3g} deg")
        if "axis" in rows[0]:
            for key, lab in AXES:
                g = [num(r["settling_time_s"]) for r in rows if r["axis"] == key]
                ok = [t for t in g if not math.isnan(t)]
                p(f"  axis {lab}: {len(ok)} of {len(g)} settle, median {median(ok):.1f} s, {sum(t > 40 for t in ok)} take > 40 s")
        if "lambda1_kgm2" in rows[0]:
            for l1 in ("8", "10", "20", "30"):
                g = [r for r in rows if r["lambda1_kgm2"] == l1]
                p(f"  lambda1 = {l1}: {sum(not math.isnan(num(r['settling_time_s'])) for r in g)} of {len(g)} settle")
        for r in rows:
            if r["diverged"] == "1":
                p(f"  diverged: point {r['point']} " + " ".join(f"{k}={r[k]}" for k in rows[0] if k.endswith(("_deg", "_kgm2", "axis")) and k != "final_error_deg") +
                  f": {r['divergence_reason']}")
        if s == "rotated-inertia":
            p("  never settle: " + ", ".join(r["inertia_rotation_deg"] for r in rows if math.isnan(num(r["settling_time_s"]))) +
              "; settle after 100 s: " + ", ".join(f"{r['inertia_rotation_deg']} ({num(r['settling_time_s']):.1f} s)"
                                                   for r in rows if num(r["settling_time_s"]) > 100))
        if s == "passthrough":
            low = [r for r in rows if num(r["min_singular_value"]) < 0.1]
            best = min(rows, key=lambda r: num(r["min_singular_value"]))
            p(f"  min sv below 0.1: {len(low)} runs; smallest {num(best['min_singular_value']):.2g} at diag({best['lambda1_kgm2']}, "
              f"{best['lambda2_kgm2']}, {best['lambda3_kgm2']}), settling {best['settling_time_s']} s")
            for r in rows:
                if (r["lambda1_kgm2"], r["lambda2_kgm2"], r["lambda3_kgm2"]) == ("30", "22", "15"):
                    p(f"  diag(30, 22, 15): min sv {num(r['min_singular_value']):.2g} at {r['min_singular_value_time_s']} s, "
                      f"settling {r['settling_time_s']}, final error {num(r['final_error_deg']):.4g} deg")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=".", help="where the figures and summary.txt go (default: the current directory)")
    ap.add_argument("--data", default=None, help="where the sweeps and traces go (default: OUT/data)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--reuse", action="store_true", help="use the tables and traces already in DATA")
    a = ap.parse_args()
    data = a.data or os.path.join(a.out, "data")
    os.makedirs(a.out, exist_ok=True)
    for s in SWEEPS:
        d = os.path.join(data, "sweeps", s)
        if not (a.reuse and os.path.exists(os.path.join(d, "table.csv"))):
            rcac.sweep(s, jobs=a.jobs, out=d)  # DIR/table.csv, timing.csv, manifest.json
    for s in TRACES:
        d = os.path.join(data, "traces", s)
        if not (a.reuse and os.path.exists(os.path.join(d, "trace.csv"))):
            rcac.run(s, path="fast", out=d)  # DIR/trace.csv and manifest.json; a diverged run is returned
    tab = {s: read_csv(os.path.join(data, "sweeps", s, "table.csv")) for s in SWEEPS}
    text = summary(tab)
    with open(os.path.join(a.out, "summary.txt"), "w") as f:
        f.write(text)
    print(text, end="")
    settling_and_error(tab["angle-sweep"], "command_angle_deg", "command angle phi_C (deg)",
                       "Angle sweep: R_C = R(phi_C, axis), noisy omega, 50 s", a.out,
                       "study_angle_sweep", True)
    inertia_grid(tab["inertia-grid"], "settling_time_s", "settling time (s)",
                 "Inertia grid: J_B = diag(lambda1, lambda2, lambda3), R_C = R(-150 deg, [1 1 1]), noisy",
                 a.out, "study_inertia_grid")
    settling_and_error(tab["rotated-inertia"], "inertia_rotation_deg", "inertia rotation theta about [1 1 1] (deg)",
                       "Rotated inertia: J_B,rot = R(theta, [1 1 1])^T J_B R(theta, [1 1 1]), noisy, 300 s",
                       a.out, "study_rotated_inertia", False)
    settling_and_error(tab["misalignment"], "misalignment_angle_deg", "misalignment angle (deg)",
                       "Misalignment sweep: CMG axes rotated by theta' about the axis, noisy, 50 s",
                       a.out, "study_misalignment", True)
    inertia_grid(tab["passthrough"], "min_singular_value", "log10 min sv(B_CMG) (N m s/rad)",
                 "Passthrough: the inertia grid without noise, smallest singular value of B_CMG over each run",
                 a.out, "study_passthrough", mark_below=0.1, log=True)
    titles = {"slew": "Slew: omega_C = 0.18 e2 rad/s on [0.5, 15) s",
              "passthrough": "Singularity passthrough: J_B = diag(30, 22, 15), no noise",
              "gimbal-lock": "Gimbal lock: theta(0) = [-90, 90, -90, 90] deg, R_C = R(-150 deg, e3)"}
    for s, title in titles.items():
        time_histories(os.path.join(data, "traces", s, "trace.csv"), title + ", fast path", a.out, "study_time_" + s.replace("-", "_"))
    fig, ax = plt.subplots(figsize=(8, 4))
    for s, lab in (("gimbal-lock", "CMGs (gimbal-lock start)"), ("thrusters", "thrusters (tau = u)")):
        rows = read_csv(os.path.join(data, "traces", s, "trace.csv"))
        ax.semilogy([num(r["t_s"]) for r in rows], [max(num(r["phi_eig_deg"]), 1e-12) for r in rows], lw=0.9, label=lab)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("eigenangle phi_eig (deg)")
    ax.set_title("CMGs against thrusters, R_C = R(-150 deg, e3)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    save(fig, a.out, "study_cmg_vs_thrusters")


if __name__ == "__main__":
    main()
