#!/usr/bin/python3
"""Compare the project's System B closed loop (frozen binary, `--path reference` in long double and
`--path fast` in double) with the independent implementation magnetic_rcac.py, per orbit.

Usage:
  /usr/bin/python3 compare_magnetic.py --scenario M2R-arbitrary-averaged \
      --set R_U=1e-4 --set duration_s=11230 [--dt 0.125] [--work /tmp/ind/cmp] \
      [--thresholds R=1e-9,omega=1e-12,u=1e-12,d=1e-9,phi=1e-7] [--json]

Prints, for each pair (independent vs reference, independent vs fast, fast vs reference) and each
orbit (5615 s, the last one possibly partial), the largest absolute differences of R (the 9 entries),
omega (rad/s), u (N m), d (A m^2) and phi_eig (deg), and for each group the first sample k at which
the difference exceeds its threshold. `--json` prints the same machine-readably.
`--halving` also runs the independent loop with dt/2 and adds the pairs independent vs
independent_half_dt (the RK4 integration error of the dt run) and independent_half_dt vs reference.
`--reuse` reuses traces already in the work directory (same arguments).
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
RCAC_BIN = os.environ.get("RCAC_BIN", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "cli", "rcac"))
T_ORBIT = 5615.0
GROUPS = {
    "R": [f"R_{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3)],
    "omega": [f"omega_{i}_rad_s" for i in (1, 2, 3)],
    "u": [f"u_{i}_Nm" for i in (1, 2, 3)],
    "d": [f"d_{i}_Am2" for i in (1, 2, 3)],
    "phi": ["phi_eig_deg"],
}
DEFAULT_THR = {"R": 1e-9, "omega": 1e-12, "u": 1e-12, "d": 1e-9, "phi": 1e-7}


def read_trace(path):
    with open(path) as f:
        lines = [l for l in f if l.strip() and not l.lstrip().startswith("#")]
    cols = lines[0].strip().split(",")
    data = np.array([[float(x) for x in l.strip().split(",")] for l in lines[1:]])
    return {c: data[:, i] for i, c in enumerate(cols)}


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in (0, 3):
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr}")
    return r


def compare(a, b, thr):
    n = min(len(a["t_s"]), len(b["t_s"]))
    t = a["t_s"][:n]
    norb = int(math.ceil((t[-1] + 1e-9) / T_ORBIT)) if t[-1] > 0 else 1
    out = {"rows": [len(a["t_s"]), len(b["t_s"])], "per_orbit": [], "first_beyond": {}, "max": {},
           "scale": {g: float(max(np.max(np.abs(b[c][:n])) for c in cols)) for g, cols in GROUPS.items()}}
    diffs = {}
    for g, cols in GROUPS.items():
        diffs[g] = np.max(np.abs(np.stack([a[c][:n] - b[c][:n] for c in cols])), axis=0)
        idx = np.nonzero(diffs[g] > thr[g])[0]
        out["first_beyond"][g] = None if len(idx) == 0 else {"k": int(idx[0]), "t_s": float(t[idx[0]]),
                                                             "diff": float(diffs[g][idx[0]])}
        worst = int(np.argmax(diffs[g]))
        out["max"][g] = {"value": float(diffs[g][worst]), "k": worst}
    for o in range(norb):
        lo, hi = o * T_ORBIT, (o + 1) * T_ORBIT
        sel = (t > lo - 1e-9 if o == 0 else t > lo) & (t <= hi + 1e-9)
        if o == 0:
            sel = (t >= 0) & (t <= hi + 1e-9)
        if not np.any(sel):
            continue
        rec = {"orbit": o + 1, "t_end_s": float(t[sel][-1])}
        for g in GROUPS:
            rec[g] = float(np.max(diffs[g][sel]))
        out["per_orbit"].append(rec)
    return out


def fmt_table(name, res, thr):
    s = [f"== {name}   (rows {res['rows'][0]} / {res['rows'][1]})",
         f"   {'orbit':>5} {'t_end_s':>9} " + " ".join(f"{'max|d' + g + '|':>12}" for g in GROUPS)]
    for r in res["per_orbit"]:
        s.append(f"   {r['orbit']:>5} {r['t_end_s']:>9.0f} " + " ".join(f"{r[g]:>12.3e}" for g in GROUPS))
    fb = []
    for g in GROUPS:
        x = res["first_beyond"][g]
        fb.append(f"{g} > {thr[g]:.0e}: " + ("never" if x is None else f"k = {x['k']} (t = {x['t_s']:.0f} s, {x['diff']:.2e})"))
    s.append(f"   {'scale':>15} " + " ".join(f"{res['scale'][g]:>12.3e}" for g in GROUPS)
             + "   (max |value| of the second trace)")
    s.append("   first beyond: " + "; ".join(fb))
    return "\n".join(s)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--set", action="append", default=[], dest="sets")
    ap.add_argument("--dt", type=float, default=0.125)
    ap.add_argument("--avg-mode", default="ceil")
    ap.add_argument("--work", default=None)
    ap.add_argument("--thresholds", default="")
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--halving", action="store_true",
                    help="also run the independent loop with dt/2 and compare it with dt (integration error)")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    thr = dict(DEFAULT_THR)
    for kv in filter(None, a.thresholds.split(",")):
        k, v = kv.split("=")
        thr[k] = float(v)
    tag = a.scenario + "".join("_" + s.replace("=", "-").replace("/", "") for s in a.sets)
    work = a.work or os.path.join("/tmp/ind/cmp", tag)
    os.makedirs(work, exist_ok=True)
    sets = sum([["--set", s] for s in a.sets], [])
    paths = {"reference": os.path.join(work, "ref"), "fast": os.path.join(work, "fast")}
    for p, d in paths.items():
        if not (a.reuse and os.path.exists(os.path.join(d, "trace.csv"))):
            run([RCAC_BIN, "run", "--scenario", a.scenario, "--path", p, *sets, "--out", d, "--json"])
    # The oracle does not run rcac (oracles/README.md): the scenario's JSON is written here, as data.
    scenario_file = a.scenario
    if not os.path.isfile(scenario_file):
        scenario_file = os.path.join(work, "scenario.json")
        with open(scenario_file, "w") as f:
            f.write(run([RCAC_BIN, "scenario", "show", a.scenario]).stdout)
    ind = os.path.join(work, f"independent_dt{a.dt}_{a.avg_mode}.csv")
    if not (a.reuse and os.path.exists(ind)):
        run(["/usr/bin/python3", os.path.join(HERE, "magnetic_rcac.py"), "--scenario", scenario_file, *sets,
             "--dt", str(a.dt), "--avg-mode", a.avg_mode, "--out", ind])
    tr = {"reference": read_trace(os.path.join(paths["reference"], "trace.csv")),
          "fast": read_trace(os.path.join(paths["fast"], "trace.csv")),
          "independent": read_trace(ind)}
    pairs = [("independent", "reference"), ("independent", "fast"), ("fast", "reference")]
    if a.halving:
        ind2 = os.path.join(work, f"independent_dt{a.dt / 2}_{a.avg_mode}.csv")
        if not (a.reuse and os.path.exists(ind2)):
            run(["/usr/bin/python3", os.path.join(HERE, "magnetic_rcac.py"), "--scenario", scenario_file, *sets,
                 "--dt", str(a.dt / 2), "--avg-mode", a.avg_mode, "--out", ind2])
        tr["independent_half_dt"] = read_trace(ind2)
        pairs += [("independent", "independent_half_dt"), ("independent_half_dt", "reference")]
    result = {"scenario": a.scenario, "sets": a.sets, "dt": a.dt, "avg_mode": a.avg_mode, "thresholds": thr,
              "work": work, "final_phi_eig_deg": {k: float(v["phi_eig_deg"][-1]) for k, v in tr.items()},
              "pairs": {}}
    for x, y in pairs:
        result["pairs"][f"{x}-{y}"] = compare(tr[x], tr[y], thr)
    if a.json:
        print(json.dumps(result, indent=1))
    else:
        print(f"scenario {a.scenario} {' '.join(a.sets)}; independent RK4 dt = {a.dt} s; work {work}")
        print("final phi_eig (deg): " + ", ".join(f"{k} {v:.10g}" for k, v in result["final_phi_eig_deg"].items()))
        for name, res in result["pairs"].items():
            print(fmt_table(name, res, thr))


if __name__ == "__main__":
    main()
