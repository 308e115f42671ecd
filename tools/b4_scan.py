#!/usr/bin/env python3
"""B-4, first pass: what the control weight R_U does to the paper's 12 System B scenarios.

Runs `rcac run --path fast` for every built-in M2R/M2S scenario and every R_U of the grid (the
published tuning otherwise: epsilon = 1e-5, alpha = 0.1, n_c = 10, P0 = 100), 10 orbits each, and
prints one row per run: the settling time (phi_eig <= 3 deg from then on), phi_eig at the end of
each orbit, the largest |omega_tilde| and the largest coil dipole. Machine-readable with --json.

Usage: python3 tools/b4_scan.py [--rcac build/cli/rcac] [--R_U 10,1e-3,1e-4,1e-5] [--orbits 10] [--json]
(about 30 s on one core for the default grid).
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

SCENARIOS = [f"{m}-{i}-{c}" for m in ("M2R", "M2S") for i in ("sphere", "cylinder", "arbitrary")
             for c in ("averaged", "decentralized")]
ORBIT_S = 5615.0


def run(rcac, scenario, R_U, orbits, tmp):
    out = os.path.join(tmp, f"{scenario}-{R_U}")
    duration = 10.0 * round(orbits * ORBIT_S / 10.0)
    p = subprocess.run([rcac, "run", "--path", "fast", "--scenario", scenario, "--set", f"R_U={R_U}",
                        "--set", f"duration_s={duration}", "--out", out, "--json"], capture_output=True, text=True)
    if p.returncode not in (0, 3):  # 3: diverged (the trace so far is written)
        raise RuntimeError(f"{scenario} R_U={R_U}: exit {p.returncode}: {p.stderr.strip()}")
    summary = json.loads(p.stdout.splitlines()[-1])
    rows = [r for r in csv.reader(line for line in open(os.path.join(out, "trace.csv")) if not line.startswith("#"))]
    header, data = rows[0], rows[1:]
    col = {name: i for i, name in enumerate(header)}
    t = [float(r[col["t_s"]]) for r in data]
    phi = [float(r[col["phi_eig_deg"]]) for r in data]
    w = [float(r[col["omega_tilde_norm_rad_s"]]) for r in data]
    d = [max(abs(float(r[col[f"d_{i}_Am2"]])) for i in (1, 2, 3)) for r in data]
    per_orbit = []
    for n in range(1, int(orbits) + 1):
        k = min(range(len(t)), key=lambda j: abs(t[j] - n * ORBIT_S))
        per_orbit.append(phi[k] if abs(t[k] - n * ORBIT_S) <= 10 else None)
    return {"scenario": scenario, "R_U": R_U, "settling_time_s": summary["settling_time_s"],
            "diverged": summary["diverged"], "phi_eig_deg_end_of_orbit": per_orbit,
            "max_omega_tilde_rad_s": max(w), "max_dipole_Am2": max(d), "final_phi_eig_deg": phi[-1]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rcac", default="build/cli/rcac")
    ap.add_argument("--R_U", default="10,1e-3,1e-4,1e-5")
    ap.add_argument("--orbits", type=float, default=10)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for s in SCENARIOS:
            for R_U in a.R_U.split(","):
                results.append(run(a.rcac, s, R_U, a.orbits, tmp))
                print(f"  {s} R_U={R_U} done", file=sys.stderr)
    if a.json:
        print(json.dumps(results))
        return
    print(f"{'scenario':30s} {'R_U':>6s} {'settles (orbits)':>16s} {'final phi (deg)':>15s} {'max |w~| (rad/s)':>16s} {'max |d| (A m2)':>14s}")
    for r in results:
        st = "diverged" if r["diverged"] else ("never" if r["settling_time_s"] is None else f"{r['settling_time_s'] / ORBIT_S:.2f}")
        print(f"{r['scenario']:30s} {r['R_U']:>6s} {st:>16s} {r['final_phi_eig_deg']:15.3f} {r['max_omega_tilde_rad_s']:16.3e} {r['max_dipole_Am2']:14.3e}")


if __name__ == "__main__":
    main()
