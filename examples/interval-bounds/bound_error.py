"""Bound your own implementation's error rigorously with rcac's certified enclosures.

"Your implementation" here is the dipole allocation of System B (B.51-B.55) in plain Python
doubles: d = b × u / |b|², τ = d × b. For random desired torques u and fields b it sends the same
doubles to ``rcac.eval(..., precision="interval")`` (a JSON number is exactly its double,
docs/CLI.md "Certified enclosures"), gets [lo, hi] around the exact value of each output, and
bounds the error of each of your numbers x:

    dist(x, [lo, hi]) ≤ |x − exact| ≤ max(|x − lo|, |x − hi|)

It passes when every error is certified at most 4 units in the last place (of the largest entry of
its vector); WRONG_VARIANT=1 swaps the cross product (d = u × b / |b|²) and fails, with a certain
lower bound on the error.

Run: PYTHONPATH=build/python python3 examples/interval-bounds/bound_error.py
"""

import math
import os
import random
import sys
from decimal import Decimal

import rcac

WRONG = os.environ.get("WRONG_VARIANT") == "1"


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def my_dipole_allocation(u, b):
    """Your code: (B.53) and (B.51), in double."""
    bb = sum(x * x for x in b)
    d = [x / bb for x in (cross(u, b) if WRONG else cross(b, u))]
    return {"d_Am2": d, "torque_Nm": cross(d, b)}


def main():
    rng = random.Random(1)
    worst_ulps = 0.0
    for trial in range(200):
        u = [rng.uniform(-1e-4, 1e-4) for _ in range(3)]
        b = [rng.uniform(-5e-5, 5e-5) for _ in range(3)]
        mine = my_dipole_allocation(u, b)
        enc = rcac.eval({"component": "dipole_allocation", "u": u, "b": b}, precision="interval")
        for key, values in mine.items():
            ulp = math.ulp(max(abs(x) for x in values))  # the unit of the vector's largest entry
            for i, x in enumerate(values):
                lo, hi = enc[key][i]
                X = Decimal(x)  # exactly your double
                at_least = max(lo - X, X - hi, Decimal(0))  # certified: |x − exact| ≥ this
                at_most = max(abs(X - lo), abs(X - hi))     # certified: |x − exact| ≤ this
                if float(at_most) > 4 * ulp:
                    print(f"bound_error: {key}[{i}] = {x!r}: its error is at least {at_least:.3e} "
                          f"({float(at_least) / ulp:.3g} ulp; the exact value is in [{lo:.17e}, {hi:.17e}]; "
                          f"trial {trial}, u={u}, b={b})")
                    return 1
                worst_ulps = max(worst_ulps, float(at_most) / ulp)
    print(f"ok: 200 dipole allocations, every |error| certified at most {worst_ulps:.2f} ulp")
    return 0


if __name__ == "__main__":
    sys.exit(main())
