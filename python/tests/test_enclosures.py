"""The certified enclosures of ``rcac eval --precision interval`` (docs/CLI.md, "Certified enclosures").

At random well-conditioned inputs of every component, given as decimal strings (enclosed exactly by
the interval precision, parsed to 100 digits by mp100 and to 50 by mp50):
- every mp100 point value lies inside its enclosure [lo, hi];
- every mp50 value lies inside to within mp50's own rounding: at most 1e-44 of the scale of its key
  (the largest |value| of that output), which allows a condition factor of 1e5 over mp50's unit
  roundoff 2^-167 = 5e-51;
- every enclosure is at most 1e-30 wide relative to that scale.
The widths' distribution per component is printed (log10 of width / scale: min, median, max).

A request the enclosure cannot decide is an InputError naming the component (test_undecided_branch).

Run: ctest -R python_test_enclosures (label python), or
PYTHONPATH=build/python python3 -m unittest -v test_enclosures (from python/tests).
"""

import random
import statistics
import unittest
from decimal import Decimal

import rcac
from enclosure_requests import GENERATORS, orbit

PER_COMPONENT = 6
MP50_EXCESS = Decimal("1e-44")
MAX_WIDTH = Decimal("1e-30")


def leaves(enclosure, point, mp50, key=""):
    """(key, (lo, hi), mp100 value, mp50 value) for every number of the three responses, in step."""
    if isinstance(enclosure, tuple):
        yield key, enclosure, Decimal(point), Decimal(mp50)
    elif isinstance(enclosure, dict):
        for k, v in enclosure.items():
            if k not in ("component", "path", "precision", "frame", "id"):
                yield from leaves(v, point[k], mp50[k], k)
    elif isinstance(enclosure, list):
        for e, p, m in zip(enclosure, point, mp50, strict=True):
            yield from leaves(e, p, m, key)
    else:
        raise AssertionError(f"{key}: not an enclosure: {enclosure!r}")


class Enclosures(unittest.TestCase):
    def test_points_inside_and_widths(self):
        report = []
        for gen in GENERATORS:
            rng = random.Random(f"enclosures-{gen.__name__}")
            widths, worst_excess = [], Decimal(0)
            for trial in range(PER_COMPONENT):
                request = gen(rng)
                enclosure = rcac.eval(request, precision="interval")
                point = rcac.eval(request, precision="mp100")
                mp50 = rcac.eval(request, precision="mp50")
                values = list(leaves(enclosure, point, mp50))
                self.assertTrue(values, gen.__name__)
                scale = {}
                for key, (lo, hi), x, _ in values:
                    scale[key] = max(scale.get(key, Decimal(0)), abs(x), abs(lo), abs(hi))
                for key, (lo, hi), x, y in values:
                    where = f"{gen.__name__} trial {trial}, {key}: [{lo}, {hi}]"
                    self.assertLessEqual(lo, hi, where)
                    self.assertTrue(lo <= x <= hi, f"{where} does not contain the mp100 value {x}")
                    s = scale[key] if scale[key] > 0 else Decimal(1)
                    excess = max(lo - y, y - hi, Decimal(0)) / s
                    self.assertLessEqual(excess, MP50_EXCESS, f"{where}: the mp50 value {y} is outside by {excess} of scale")
                    worst_excess = max(worst_excess, excess)
                    width = (hi - lo) / s
                    self.assertLessEqual(width, MAX_WIDTH, f"{where}: width {width} of scale")
                    widths.append(float((width if width > 0 else Decimal("1e-300")).log10()))
            report.append((gen.__name__, len(widths), min(widths), statistics.median(widths), max(widths), worst_excess))
        print("\nlog10(width / scale) per component (width 0 counted as -300): n, min, median, max; and the largest")
        print("distance of an mp50 value outside its enclosure, / scale")
        for name, n, lo, med, hi, excess in report:
            print(f"  {name:32s} {n:5d} {lo:8.1f} {med:8.1f} {hi:8.1f}   mp50 outside by {float(excess):.1e}")

    def test_enclosure_contains_a_decimal_input_exactly(self):
        # 0.1 as a decimal string is enclosed as the decimal 0.1 (not its double rounding):
        # omega_tilde = omega - R_tilde^T omega_C with R_B = R_C = I, omega_C = 0, is omega itself.
        eye = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        r = rcac.eval({"component": "performance", "R_B": eye, "omega": ["0.1", "0", "0"], "R_C": eye,
                       "omega_C": [0, 0, 0]}, precision="interval")
        lo, hi = r["omega_tilde"][0]
        self.assertTrue(lo <= Decimal("0.1") <= hi, (lo, hi))
        self.assertFalse(lo <= Decimal(0.1) <= hi, "the double 0.1 must lie outside a 60-digit enclosure of 0.1")

    def test_undecided_branch(self):
        # φᵀPφ = 0.1 − 0.1 at φ = (1, 1), P = diag(0.1, −0.1): exactly 0, but the enclosure of the
        # decimal 0.1 is not a point, so the enclosure of φᵀPφ has both signs, and the branch
        # "no update while φᵀPφ ≤ 0" (B.32) cannot be decided: an error naming it, never a guess.
        request = {"component": "magnetic_rls_step", "Theta": [[0, 0]], "P": [["0.1", 0], [0, "-0.1"]],
                   "phi": [1, 1], "u_hat": [1]}
        with self.assertRaises(rcac.InputError) as e:
            rcac.eval(request, precision="interval")
        self.assertEqual(e.exception.field, "magnetic_rls_step")
        self.assertIn("the sign of φᵀPφ (B.32) is not decided by the enclosures", e.exception.reason)
        # The same request in mp50 takes a branch (the rounded φᵀPφ is some number, or 0).
        rcac.eval(request, precision="mp50")
        # With P = diag(0.5, −0.5) (exact binary numbers) φᵀPφ is the point 0: decided, no update.
        request["P"] = [["0.5", 0], [0, "-0.5"]]
        r = rcac.eval(request, precision="interval")
        self.assertEqual(r["Theta_next"], [[(0, 0), (0, 0)]])

    def test_eval_many(self):
        requests = [orbit(random.Random(i)) for i in range(3)]
        many = rcac.eval_many(requests, precision="interval")
        self.assertEqual(many, [rcac.eval(r, precision="interval") for r in requests])
        lo, hi = many[0]["era_rad"]
        self.assertIsInstance(lo, Decimal)
        self.assertLess(lo, hi)


if __name__ == "__main__":
    unittest.main()
