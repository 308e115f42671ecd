"""rcac.testing.strategies produce valid values: orthogonal rotations, physical inertias, RCAC data
that the module accepts; and every function of rcac has a docstring (help(rcac.run))."""

import unittest

import numpy as np
from hypothesis import given, settings

import rcac
from rcac.testing import strategies as rst

SETTINGS = settings(max_examples=100, deadline=None, derandomize=True, database=None)


class Strategies(unittest.TestCase):
    @SETTINGS
    @given(R=rst.rotation())
    def test_rotations_are_orthogonal(self, R):
        self.assertLess(np.abs(R.T @ R - np.eye(3)).max(), 1e-14)
        self.assertAlmostEqual(np.linalg.det(R), 1.0, delta=1e-14)

    @SETTINGS
    @given(aa=rst.axis_angle())
    def test_rotation_has_its_axis_and_angle(self, aa):
        axis, angle = aa
        R = rst.rodrigues(angle, axis)
        self.assertLess(np.abs(R @ axis - axis).max(), 1e-12 * np.abs(axis).max())
        self.assertAlmostEqual((np.trace(R) - 1) / 2, np.cos(angle), delta=1e-14)

    @SETTINGS
    @given(lam=rst.principal_moments(), J=rst.inertia())
    def test_inertias_are_physical(self, lam, J):
        self.assertTrue(np.all((lam >= 1) & (lam <= 30)))
        self.assertGreaterEqual(lam[0] + lam[1], lam[2])
        self.assertLess(np.abs(J - J.T).max(), 1e-12 * np.abs(J).max())
        ev = np.linalg.eigvalsh(J)
        self.assertGreater(ev[0], 0)
        self.assertGreaterEqual(ev[0] + ev[1], ev[2] * (1 - 1e-12))

    @settings(max_examples=10, deadline=None, derandomize=True, database=None)
    @given(J=rst.inertia())
    def test_the_module_accepts_the_inertias(self, J):
        r = rcac.eval({"component": "plant", "scenario": {"base": "nominal", "J_B_kgm2": J},
                       "state": {"R": np.eye(3), "omega": [0, 0, 0], "gimbal_angle": [0, 0, 0, 0]}, "u": [0, 0, 0, 0]},
                      path="fast")
        self.assertEqual(np.array(r["J"]).shape, (3, 3))

    @settings(max_examples=10, deadline=None, derandomize=True, database=None)
    @given(d=rst.rcac_step_data())
    def test_rcac_data_is_consistent_and_accepted(self, d):
        self.assertEqual(d["Theta"].shape, (88,))
        self.assertTrue(np.array_equal(d["phi"][:4], d["u_prev"]))  # φ_k starts with u_{k-1}
        self.assertTrue(np.array_equal(d["phi"][4:8], d["phi_prev"][:4]))  # u_{k-2} in both
        self.assertGreater(np.linalg.eigvalsh(d["P"])[0], 0)
        r = rcac.eval(dict(d, component="rcac_step"), path="fast")
        self.assertEqual(len(r["Theta_next"]), 88)


class Docstrings(unittest.TestCase):
    def test_every_public_function_is_documented(self):
        for name in rcac.__all__ + ["eval"]:
            with self.subTest(name=name):
                doc = getattr(rcac, name).__doc__
                self.assertTrue(doc and len(doc) > 40, name)
        for name in ("scenario", "path", "precision", "set", "Returns"):
            self.assertIn(name, rcac.run.__doc__)


if __name__ == "__main__":
    unittest.main()
