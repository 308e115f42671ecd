#!/usr/bin/python3
"""B-4: what the weights R_U, epsilon and alpha do to the paper's 12 System B scenarios.

Runs `rcac.run(..., path="fast")` (the Python module; `rcac run --path fast`) for the built-in M2R/M2S scenarios (the published tuning otherwise:
epsilon = 1e-5, alpha = 0.1, n_c = 10, P0 = 100), 10 orbits each.

Two modes.

* Without --out (the first pass): the R_U grid of --R_U only; one row per run printed on
  stdout (settling time to phi_eig <= 3 deg for good, phi_eig at the end, the largest |omega_tilde|
  and the largest coil dipole); machine-readable with --json.

* With --out DIR (the study of docs/B4_WEIGHTS.md): the union of these sets of runs, each for every scenario,
  every distinct (scenario, R_U, epsilon, alpha) run once:
    published  R_U = 10, eps = 1e-5, alpha = 0.1 (Table 2)
    RU         R_U in --grid-RU, eps = 1e-5, alpha = 0.1
    eps        eps in --grid-eps  x  R_U in --eps-RU, alpha = 0.1
    alpha      alpha in --grid-alpha  x  R_U in --alpha-RU, eps = 1e-5
    reading    "natural readings" of Table 2's R_U = 10 I: R_U = 10 eps and R_U = 10 eps^2,
               for every eps in --readings-eps (alpha = 0.1)
  and writes DIR/results.csv and DIR/results.json (a metadata header: the module, its version and
  the sha256 of its extension, the exact command, the grids, the date), plus DIR/traces/*.csv (phi_eig, |omega_tilde|,
  max |d_i|, |u| every --trace-every samples) for the published runs and the readings at
  eps = 1e-5. Per run: settling time to 3 deg (rcac's) and to 1 deg (from the trace; same
  definition: the smallest sample time after which phi_eig stays at or below the threshold), final
  phi_eig, phi_eig at the end of each orbit, max |omega_tilde|, max |d_i| and max ||d||, max ||u||
  and max |u_i|, diverged (and why). --plot then draws the figures (b4_plot.py) into --figures
  (default: DIR itself).

Progress, with an estimate of the time left, goes to stderr.

Usage:
  PYTHONPATH=build/python /usr/bin/python3 studies/magnetic/b4_scan.py [--R_U 10,1e-3,1e-4,1e-5] [--orbits 10] [--json]
  PYTHONPATH=build/python /usr/bin/python3 studies/magnetic/b4_scan.py --out DIR --jobs 2 --plot
(first pass: about 30 s on one core; the study's default grids: about 430 runs, some minutes.)
"""
import argparse
import concurrent.futures as cf
import csv
import datetime
import hashlib
import json
import os
import platform
import shlex
import subprocess
import sys
import time

import numpy as np

import rcac

SCENARIOS = [f"{m}-{i}-{c}" for m in ("M2R", "M2S") for i in ("sphere", "cylinder", "arbitrary")
             for c in ("averaged", "decentralized")]
ORBIT_S = 5615.0
PUBLISHED = {"R_U": 10.0, "epsilon": 1e-5, "alpha": 0.1}

DEFAULT_GRID_RU = "10,1,1e-1,1e-2,3e-3,1e-3,3e-4,1e-4,3e-5,1e-5,1e-6"
DEFAULT_GRID_EPS = "1e-3,1e-4,1e-5,1e-6"
DEFAULT_EPS_RU = "10,1e-3,1e-4,1e-5"
DEFAULT_GRID_ALPHA = "0.01,0.1,1"
DEFAULT_ALPHA_RU = "10,1e-3,1e-4,1e-5"
DEFAULT_READINGS_EPS = "1e-3,1e-4,1e-5,1e-6"

TRACE_COLS = ("t_s", "phi_eig_deg", "omega_tilde_norm_rad_s", "d_1_Am2", "d_2_Am2", "d_3_Am2",
              "u_1_Nm", "u_2_Nm", "u_3_Nm")


def norm(x):
    """A float with at most 12 significant digits (10 * 1e-5**2 is 1e-9, not 1.0000000000000003e-09)."""
    return float(f"{float(x):.12g}")


def fmt(x):
    return f"{norm(x):g}"


def floats(s):
    return [norm(v) for v in s.split(",") if v.strip()]


def settling(t, phi, thr):
    """Smallest sample time T with phi(t_k) <= thr for every t_k >= T (MODEL.md section 6); None if the last exceeds."""
    above = np.nonzero(~(phi <= thr))[0]  # nan counts as above
    if len(above) == 0:
        return float(t[0])
    k = above[-1]
    return None if k + 1 >= len(t) else float(t[k + 1])


def run_one(scenario, R_U, eps, alpha, orbits, extra_sets, trace_path=None, trace_every=10):
    """One closed loop; returns the metrics (a JSON-able dict)."""
    duration = 10.0 * round(orbits * ORBIT_S / 10.0)
    sets = [f"R_U={fmt(R_U)}", f"epsilon={fmt(eps)}", f"alpha={fmt(alpha)}", f"duration_s={duration:g}",
            *extra_sets]  # the --set texts of `rcac run`, parsed by the module as the command does
    t0 = time.time()
    try:
        res = rcac.run(scenario, path="fast", set=sets)  # a diverged run is returned with the trace so far
    except rcac.InputError as e:
        raise RuntimeError(f"{scenario} R_U={R_U} eps={eps} alpha={alpha}: {e}") from None
    wall = time.time() - t0
    summary = res.summary
    exit_code = 3 if summary["diverged"] else 0  # rcac run's exit status: 3 = diverged
    tr = {c: res.trace[c] for c in TRACE_COLS}  # float64, bit for bit float() of trace.csv's text
    t, phi, w = tr["t_s"], tr["phi_eig_deg"], tr["omega_tilde_norm_rad_s"]
    d = np.column_stack([tr["d_1_Am2"], tr["d_2_Am2"], tr["d_3_Am2"]])
    u = np.column_stack([tr["u_1_Nm"], tr["u_2_Nm"], tr["u_3_Nm"]])
    dmax = np.max(np.abs(d), axis=1)
    unorm = np.linalg.norm(u, axis=1)
    diverged = bool(summary["diverged"])
    st3 = summary["settling_time_s"]
    st3_trace = None if diverged else settling(t, phi, 3.0)
    st1 = None if diverged else settling(t, phi, 1.0)

    def fin(x):
        x = float(x)
        return x if np.isfinite(x) else None

    r = {"scenario": scenario, "maneuver": scenario.split("-")[0], "inertia": scenario.split("-")[1],
         "controller": scenario.split("-")[2], "R_U": R_U, "epsilon": eps, "alpha": alpha,
         "diverged": diverged, "divergence_reason": summary.get("divergence_reason"),
         "exit_code": exit_code, "t_end_s": float(t[-1]),
         "settling_time_s": st3, "settling_time_orbits": None if st3 is None else st3 / ORBIT_S,
         "settling_1deg_s": st1, "settling_1deg_orbits": None if st1 is None else st1 / ORBIT_S,
         "settling_3deg_trace_s": st3_trace,
         "final_phi_eig_deg": fin(phi[-1]), "final_error_deg": summary.get("final_error_deg"),
         "min_phi_eig_deg": fin(np.nanmin(phi)),
         "phi_eig_deg_end_of_orbit": [o["phi_eig_deg_at_end"] for o in summary.get("per_orbit", [])],
         "max_dipole_Am2_per_orbit": [o["max_dipole_Am2"] for o in summary.get("per_orbit", [])],
         "max_omega_tilde_rad_s": fin(np.nanmax(w)), "max_dipole_Am2": fin(np.nanmax(dmax)),
         "max_dipole_norm_Am2": fin(np.nanmax(np.linalg.norm(d, axis=1))),
         "max_u_norm_Nm": fin(np.nanmax(unorm)), "max_u_component_Nm": fin(np.nanmax(np.abs(u))),
         "wall_time_s": round(wall, 3), "rcac_wall_time_s": summary.get("wall_time_s")}
    if trace_path:
        sel = np.arange(0, len(t), trace_every)
        if sel[-1] != len(t) - 1:
            sel = np.append(sel, len(t) - 1)
        np.savetxt(trace_path, np.column_stack([t[sel], phi[sel], w[sel], dmax[sel], unorm[sel]]), delimiter=",",
                   fmt="%.6g", header=f"{scenario} R_U={fmt(R_U)} epsilon={fmt(eps)} alpha={fmt(alpha)}"
                   f" (every {trace_every}th sample of rcac's trace)\nt_s,phi_eig_deg,omega_tilde_norm_rad_s,"
                   "max_abs_d_i_Am2,u_norm_Nm", comments="# ")
        r["trace_file"] = os.path.basename(trace_path)
    return r


def _job(args):
    return run_one(*args)


def run_pool(jobs, tasks, label):
    """Run tasks (argument tuples of run_one) with a process pool; progress and time left on stderr."""
    results = [None] * len(tasks)
    t0 = time.time()
    done = 0
    with cf.ProcessPoolExecutor(max_workers=max(1, jobs)) as ex:
        futs = {ex.submit(_job, a): i for i, a in enumerate(tasks)}
        for f in cf.as_completed(futs):
            i = futs[f]
            results[i] = f.result()
            done += 1
            el = time.time() - t0
            left = el / done * (len(tasks) - done)
            r = results[i]
            st = "diverged" if r["diverged"] else ("never" if r["settling_time_s"] is None
                                                  else f"{r['settling_time_orbits']:.2f} orb")
            print(f"[{label} {done}/{len(tasks)}] {r['scenario']} R_U={fmt(r['R_U'])} eps={fmt(r['epsilon'])} "
                  f"alpha={fmt(r['alpha'])}: {st}; elapsed {el:.0f} s, about {left:.0f} s left",
                  file=sys.stderr, flush=True)
    return results


def rcac_identity():
    """The module that ran the loops: its extension (rcac._core, the C++), its sha256, and the version
    line `rcac --version` prints, from the module (version and precisions built)."""
    path = rcac._core.__file__
    v = (f"rcac {rcac.__version__} (precisions built: "
         + ", ".join(f"{p['path']} {p['precision']}" for p in rcac.precisions()) + ")")
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    # The source it was built from: the commit of the checkout, and whether it had local changes.
    here = os.path.dirname(os.path.abspath(__file__))
    git = lambda *args: subprocess.run(["git", "-C", here, *args], capture_output=True, text=True).stdout.strip()
    commit = git("rev-parse", "HEAD") or "(not a git checkout)"
    dirty = bool(git("status", "--porcelain", "--untracked-files=no"))
    return {"path": os.path.abspath(path), "version": v, "sha256": h.hexdigest(), "source_commit": commit,
            "source_dirty": dirty}


def study(a):
    grid_RU, grid_eps, eps_RU = floats(a.grid_RU), floats(a.grid_eps), floats(a.eps_RU)
    grid_alpha, alpha_RU, readings_eps = floats(a.grid_alpha), floats(a.alpha_RU), floats(a.readings_eps)
    scenarios = a.scenarios.split(",") if a.scenarios else SCENARIOS
    P = PUBLISHED
    # set name -> list of (R_U, eps, alpha, tag)
    sets = {"published": [(P["R_U"], P["epsilon"], P["alpha"], "")],
            "RU": [(r, P["epsilon"], P["alpha"], "") for r in grid_RU],
            "eps": [(r, e, P["alpha"], "") for r in eps_RU for e in grid_eps],
            "alpha": [(r, P["epsilon"], al, "") for r in alpha_RU for al in grid_alpha],
            "reading": [(norm(10 * e), e, P["alpha"], "10eps") for e in readings_eps]
                       + [(norm(10 * e * e), e, P["alpha"], "10eps2") for e in readings_eps]}
    keys, member = [], {}
    for name, pts in sets.items():
        for (r, e, al, tag) in pts:
            for s in scenarios:
                k = (s, r, e, al)
                if k not in member:
                    keys.append(k)
                    member[k] = []
                member[k].append(name + (f":{tag}" if tag else ""))
    os.makedirs(a.out, exist_ok=True)
    tdir = os.path.join(a.out, "traces")
    os.makedirs(tdir, exist_ok=True)
    extra = a.set or []
    tasks = []
    for (s, r, e, al) in keys:
        save = ("published" in member[(s, r, e, al)]
                or (abs(e - P["epsilon"]) < 1e-18 and any(m.startswith("reading") for m in member[(s, r, e, al)])))
        tp = os.path.join(tdir, f"{s}_RU{fmt(r)}_eps{fmt(e)}_alpha{fmt(al)}.csv") if save else None
        tasks.append((s, r, e, al, a.orbits, extra, tp, a.trace_every))
    print(f"b4_scan: {len(tasks)} runs ({len(scenarios)} scenarios), {a.jobs} job(s)", file=sys.stderr)
    t0 = time.time()
    results = run_pool(a.jobs, tasks, "b4")
    for r, k in zip(results, keys):
        r["sets"] = member[k]
    meta = {"tool": "studies/magnetic/b4_scan.py", "command": " ".join(shlex.quote(x) for x in [sys.executable] + sys.argv),
            "cwd": os.getcwd(), "date_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "rcac": rcac_identity(), "path": "fast", "orbits": a.orbits, "orbit_period_s": ORBIT_S,
            "duration_s": 10.0 * round(a.orbits * ORBIT_S / 10.0), "extra_set": extra,
            "published": P, "scenarios": scenarios,
            "grids": {"RU": grid_RU, "eps": grid_eps, "eps_RU": eps_RU, "alpha": grid_alpha, "alpha_RU": alpha_RU,
                      "readings_eps": readings_eps},
            "sets": {"published": "R_U = 10, eps = 1e-5, alpha = 0.1 (Table 2)",
                     "RU": "R_U in grids.RU; eps = 1e-5, alpha = 0.1",
                     "eps": "eps in grids.eps x R_U in grids.eps_RU; alpha = 0.1",
                     "alpha": "alpha in grids.alpha x R_U in grids.alpha_RU; eps = 1e-5",
                     "reading:10eps": "R_U = 10 eps, eps in grids.readings_eps; alpha = 0.1",
                     "reading:10eps2": "R_U = 10 eps^2, eps in grids.readings_eps; alpha = 0.1"},
            "definitions": {
                "settling_time_s": "rcac's: smallest sample time after which phi_eig <= 3 deg at every sample (null: not within the run)",
                "settling_1deg_s": "the same with 1 deg, from the trace",
                "final_phi_eig_deg": "phi_eig at the last sample",
                "max_dipole_Am2": "max over the run of max_i |d_i| (per coil)",
                "max_dipole_norm_Am2": "max over the run of ||d||",
                "max_u_norm_Nm": "max over the run of ||u|| (the controller's desired torque)",
                "diverged": "rcac exit 3: |omega| above 10 rad/s or state not finite; settling times null"},
            "n_runs": len(results), "wall_time_s": round(time.time() - t0, 1)}
    with open(os.path.join(a.out, "results.json"), "w") as f:
        json.dump({"metadata": meta, "runs": results}, f, indent=1)
    cols = ["scenario", "maneuver", "inertia", "controller", "R_U", "epsilon", "alpha", "sets", "diverged",
            "settling_time_s", "settling_time_orbits", "settling_1deg_s", "settling_1deg_orbits",
            "final_phi_eig_deg", "min_phi_eig_deg", "max_omega_tilde_rad_s", "max_dipole_Am2",
            "max_dipole_norm_Am2", "max_u_norm_Nm", "max_u_component_Nm", "t_end_s", "divergence_reason"]
    with open(os.path.join(a.out, "results.csv"), "w", newline="") as f:
        for line in json.dumps(meta, indent=1).splitlines():
            f.write("# " + line + "\n")
        w = csv.writer(f)
        w.writerow(cols)
        for r in results:
            w.writerow(["" if r[c] is None else (" ".join(r[c]) if c == "sets" else
                        (f"{r[c]:.6g}" if isinstance(r[c], float) else r[c])) for c in cols])
    print(f"b4_scan: {len(results)} runs in {meta['wall_time_s']} s -> {a.out}/results.csv, results.json",
          file=sys.stderr)
    if a.plot:
        here = os.path.dirname(os.path.abspath(__file__))
        subprocess.run([sys.executable, os.path.join(here, "b4_plot.py"), "--results", a.out,
                        "--out", a.figures or a.out], check=True)


def first_pass(a):
    tasks = [(s, norm(R_U), PUBLISHED["epsilon"], PUBLISHED["alpha"], a.orbits, a.set or [])
             for s in SCENARIOS for R_U in a.R_U.split(",")]
    results = run_pool(a.jobs, tasks, "b4")
    for r, R_U in zip(results, [R_U for s in SCENARIOS for R_U in a.R_U.split(",")]):
        r["R_U"] = R_U  # the string as given
    if a.json:
        print(json.dumps(results))
        return
    print(f"{'scenario':30s} {'R_U':>6s} {'settles (orbits)':>16s} {'final phi (deg)':>15s} {'max |w~| (rad/s)':>16s} {'max |d| (A m2)':>14s}")
    for r in results:
        st = "diverged" if r["diverged"] else ("never" if r["settling_time_s"] is None else f"{r['settling_time_s'] / ORBIT_S:.2f}")
        print(f"{r['scenario']:30s} {r['R_U']:>6s} {st:>16s} {r['final_phi_eig_deg']:15.3f} {r['max_omega_tilde_rad_s']:16.3e} {r['max_dipole_Am2']:14.3e}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--R_U", default="10,1e-3,1e-4,1e-5", help="first pass (no --out): the R_U grid")
    ap.add_argument("--orbits", type=float, default=10)
    ap.add_argument("--json", action="store_true", help="first pass: JSON on stdout")
    ap.add_argument("--jobs", type=int, default=2, help="parallel runs (process pool; default 2)")
    ap.add_argument("--set", action="append", metavar="KEY=VALUE", help="extra rcac --set for every run")
    ap.add_argument("--out", help="run the study and write DIR/results.csv, results.json, traces/")
    ap.add_argument("--grid-RU", default=DEFAULT_GRID_RU, help=f"R_U scan at eps=1e-5, alpha=0.1 (default {DEFAULT_GRID_RU})")
    ap.add_argument("--grid-eps", default=DEFAULT_GRID_EPS, help=f"eps scan (default {DEFAULT_GRID_EPS})")
    ap.add_argument("--eps-RU", default=DEFAULT_EPS_RU, help=f"R_U values crossed with --grid-eps (default {DEFAULT_EPS_RU})")
    ap.add_argument("--grid-alpha", default=DEFAULT_GRID_ALPHA, help=f"alpha scan (default {DEFAULT_GRID_ALPHA})")
    ap.add_argument("--alpha-RU", default=DEFAULT_ALPHA_RU, help=f"R_U values crossed with --grid-alpha (default {DEFAULT_ALPHA_RU})")
    ap.add_argument("--readings-eps", default=DEFAULT_READINGS_EPS,
                    help=f"eps values of the readings R_U = 10 eps and 10 eps^2 (default {DEFAULT_READINGS_EPS})")
    ap.add_argument("--scenarios", help="comma-separated subset of the 12 scenarios (default all)")
    ap.add_argument("--trace-every", type=int, default=10, help="decimation of the saved traces (samples; default 10 = 100 s)")
    ap.add_argument("--plot", action="store_true", help="after --out: draw the figures (b4_plot.py)")
    ap.add_argument("--figures", default=None, help="where --plot writes (default: --out)")
    a = ap.parse_args()
    if a.out:
        study(a)
    else:
        first_pass(a)


if __name__ == "__main__":
    main()
