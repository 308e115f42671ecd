#!/usr/bin/env python3
"""How fast the IGRF field turns along System B's orbit, in the inertial frame (docs/ERRATA.md,
"Measured field and held dipole"): the angle between B_I(t) and B_I(t + 10 s) over one orbit,
from `rcac.eval(..., path="fast")` (the Python module; `rcac eval --path fast`) component
magnetic_plant at R = I (so b = B_I), scenario orbit-uncontrolled (Table 1 orbit, epoch
2010-01-01T00:00Z). Prints only; writes no file.

Usage: PYTHONPATH=build/python python3 studies/magnetic/field_turn_rate.py [--step 10] (about 1 s).
"""
import argparse
import math

import rcac


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--step", type=float, default=10.0)
    a = ap.parse_args()
    fields = []
    for k in range(int(5620 / a.step) + 1):
        rq = {"component": "magnetic_plant", "scenario": "orbit-uncontrolled", "t_s": k * a.step,
              "state": {"R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "omega": [0, 0, 0]}, "dipole_Am2": [0, 0, 0]}
        fields.append(rcac.eval(rq, path="fast")["B_inertial_nT"])
    turns = []
    for x, y in zip(fields, fields[1:]):
        c = sum(p * q for p, q in zip(x, y)) / math.sqrt(sum(p * p for p in x) * sum(q * q for q in y))
        turns.append(math.degrees(math.acos(min(1.0, c))))
    print(f"field turn per {a.step:g} s over one orbit: mean {sum(turns) / len(turns):.3f} deg, max {max(turns):.3f} deg")


if __name__ == "__main__":
    main()
