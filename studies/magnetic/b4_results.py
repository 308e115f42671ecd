"""What b4_plot.py and b4_tables.py share: the scenario order, the key of a run, and
reading DIR/results.json written by b4_scan.py --out DIR (all in studies/magnetic/)."""
import json
import os

ORBIT_S = 5615.0
INERTIAS = ("sphere", "cylinder", "arbitrary")
MANEUVERS = ("M2R", "M2S")
CONTROLLERS = ("averaged", "decentralized")
SCENARIOS = [f"{m}-{i}-{c}" for m in MANEUVERS for i in INERTIAS for c in CONTROLLERS]


def key(x):
    """A weight as a lookup key: 12 significant digits, so 10 * 1e-5**2 finds 1e-9."""
    return float(f"{x:.12g}")


def lookup(runs):
    """(scenario, R_U, epsilon, alpha) -> run."""
    return {(r["scenario"], key(r["R_U"]), key(r["epsilon"]), key(r["alpha"])): r for r in runs}


def load(results_dir):
    """(metadata, runs, lookup) of DIR/results.json."""
    with open(os.path.join(results_dir, "results.json")) as f:
        res = json.load(f)
    return res["metadata"], res["runs"], lookup(res["runs"])
