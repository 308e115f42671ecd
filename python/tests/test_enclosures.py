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

import math
import random
import statistics
import unittest
from decimal import Decimal

import rcac

PER_COMPONENT = 6
MP50_EXCESS = Decimal("1e-44")
MAX_WIDTH = Decimal("1e-30")


def dec(x, digits=25):
    """x as a decimal string of `digits` significant digits (an exact decimal input)."""
    return f"{x:.{digits - 1}e}"


def vec(rng, n, lo=-1.0, hi=1.0):
    return [dec(rng.uniform(lo, hi)) for _ in range(n)]


def rotation(rng):
    """A rotation matrix (to 25 digits) from a random axis and angle (Rodrigues)."""
    a = [rng.gauss(0, 1) for _ in range(3)]
    n = math.sqrt(sum(x * x for x in a))
    k = [x / n for x in a]
    phi = rng.uniform(-3.0, 3.0)
    c, s, v = math.cos(phi), math.sin(phi), 1 - math.cos(phi)
    R = [[c + k[0] * k[0] * v, k[0] * k[1] * v - k[2] * s, k[0] * k[2] * v + k[1] * s],
         [k[1] * k[0] * v + k[2] * s, c + k[1] * k[1] * v, k[1] * k[2] * v - k[0] * s],
         [k[2] * k[0] * v - k[1] * s, k[2] * k[1] * v + k[0] * s, c + k[2] * k[2] * v]]
    return [[dec(x) for x in row] for row in R]


def spd(rng, n, scale=100.0):
    """scale·I + b bᵀ with b in [-10, 10]^n: symmetric positive definite, as decimal strings."""
    b = [rng.uniform(-10, 10) for _ in range(n)]
    return [[dec((scale if i == j else 0.0) + b[i] * b[j]) for j in range(n)] for i in range(n)]


# One generator per component: a random request at well-conditioned inputs.
def plant_cmg(rng):
    return {"component": "plant", "state": {"R": rotation(rng), "omega": vec(rng, 3, -0.5, 0.5),
            "gimbal_angle": vec(rng, 4, -3, 3)}, "u": vec(rng, 4)}


def plant_thrusters(rng):
    return {"component": "plant", "scenario": "thrusters",
            "state": {"R": rotation(rng), "omega": vec(rng, 3, -0.5, 0.5)}, "u": vec(rng, 3)}


def performance(rng):
    return {"component": "performance", "R_B": rotation(rng), "omega": vec(rng, 3), "R_C": rotation(rng),
            "omega_C": vec(rng, 3)}


def rcac_step(rng):
    l_u, l_z, n_c = 4, 7, 2
    n_phi = n_c * (l_u + l_z)
    return {"component": "rcac_step", "k": rng.randint(3, 50), "Theta": vec(rng, l_u * n_phi, -0.1, 0.1),
            "P": spd(rng, l_u * n_phi), "phi_prev": vec(rng, n_phi), "u_prev": vec(rng, l_u), "z": vec(rng, l_z),
            "phi": vec(rng, n_phi)}


def igrf(rng):
    where = ({"geocentric": {"colatitude_deg": dec(rng.uniform(1, 179)), "longitude_deg": dec(rng.uniform(-180, 180)),
                             "radius_km": dec(rng.uniform(6371, 8000))}} if rng.random() < 0.5 else
             {"geodetic": {"latitude_deg": dec(rng.uniform(-89, 89)), "longitude_deg": dec(rng.uniform(-180, 180)),
                           "height_km": dec(rng.uniform(0, 1500))}})
    return {"component": "igrf", "decimal_year": dec(rng.uniform(1900, 2030)), **where}


def orbit(rng):
    return {"component": "orbit", "t_s": dec(rng.uniform(0, 20000))}


def magnetic_plant(rng):
    return {"component": "magnetic_plant", "scenario": "orbit-uncontrolled", "t_s": dec(rng.uniform(0, 20000)),
            "state": {"R": rotation(rng), "omega": vec(rng, 3, -0.01, 0.01)}, "dipole_Am2": vec(rng, 3, -5, 5)}


def dipole_allocation(rng):
    return {"component": "dipole_allocation", "u": vec(rng, 3, -1e-4, 1e-4), "b": vec(rng, 3, -5e-5, 5e-5)}


def magnetic_retrospective_control(rng):
    l_z, l_u = 6, 3
    H = [vec(rng, l_u) for _ in range(l_z)]
    return {"component": "magnetic_retrospective_control", "H": H, "z": vec(rng, l_z), "u_prev": vec(rng, l_u),
            "R_Z": vec(rng, l_z, 0.1, 2), "R_U": vec(rng, l_u, 0.1, 2)}


def magnetic_rls_step(rng):
    l_u, n = 3, 12
    return {"component": "magnetic_rls_step", "Theta": [vec(rng, n, -0.1, 0.1) for _ in range(l_u)],
            "P": spd(rng, n, 10.0), "phi": vec(rng, n), "u_hat": vec(rng, l_u),
            "normalization": rng.choice(["unit_term", "printed"])}


GENERATORS = [plant_cmg, plant_thrusters, performance, rcac_step, igrf, orbit, magnetic_plant, dipole_allocation,
              magnetic_retrospective_control, magnetic_rls_step]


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
