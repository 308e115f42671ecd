"""The independent NumPy plant and RCAC step (independent.py) against the rcac module, by Hypothesis.

Inputs come from the package's strategies (rcac.testing.strategies): rotations from an axis and an
angle, inertias from principal moments and a rotation, RCAC data from one consistent history.
The module answers in double on the fast path (rcac.eval(..., path="fast")); the two codings agree
to rounding, so each value is compared to a tolerance relative to its array's magnitude.

Run: python3 -m unittest -v test_crosscheck (with the rcac package importable; see README.md).
"""

import unittest

import numpy as np
from hypothesis import given, settings, strategies as st

import rcac
from rcac.testing import strategies as rst

import independent

# Small and deterministic: the suite runs in CTest (derandomize: the same examples every run).
SETTINGS = settings(max_examples=60, deadline=None, derandomize=True, database=None)


def assert_close(name, mine, theirs, rtol):
    mine, theirs = np.asarray(mine, dtype=float), np.asarray(theirs, dtype=float)
    assert mine.shape == theirs.shape, (name, mine.shape, theirs.shape)
    scale = max(1.0, float(np.abs(theirs).max(initial=0)))
    err = float(np.abs(mine - theirs).max(initial=0))
    assert err <= rtol * scale, f"{name}: max |independent - rcac| = {err:.3g} > {rtol:g} x {scale:.3g}"


class Plant(unittest.TestCase):
    @SETTINGS
    @given(R=rst.rotation(), omega=rst.vector(3, 0.5), gimbal=st.lists(rst.angle_rad(), min_size=4, max_size=4),
           u=rst.vector(4, 1.0), J_B=rst.inertia(1, 30))
    def test_plant_against_module(self, R, omega, gimbal, u, J_B):
        request = {"component": "plant", "scenario": {"base": "nominal", "J_B_kgm2": J_B},
                   "state": {"R": R, "omega": omega, "gimbal_angle": gimbal}, "u": u}
        theirs = rcac.eval(request, path="fast")
        mine = independent.plant(R, omega, gimbal, u, dict(independent.NOMINAL, J_B_kgm2=J_B))
        for key in ("R_dot", "omega_dot", "gimbal_angle_dot", "J", "B1", "B2", "B_cmg"):
            assert_close(key, mine[key], theirs[key], 1e-12)

    def test_B_cmg_at_rest_is_the_printed_one(self):
        # docs/MODEL.md §2: at θ = 0, ω = 0 the columns of B_CMG are 12 (±cos β or 0, ..., sin β).
        B = independent.plant(np.eye(3), np.zeros(3), np.zeros(4), np.zeros(4))["B_cmg"]
        printed = np.array([[0, 7.053, 0, -7.053], [-7.053, 0, 7.053, 0], [9.708, 9.708, 9.708, 9.708]])
        np.testing.assert_allclose(B, printed, atol=5e-4)


class RcacStep(unittest.TestCase):
    # n_c = 1 (l_Θ = 44): a quarter of the nominal P, so that Hypothesis shrinks a counterexample in
    # seconds; the nominal n_c = 2 is checked at one point below.
    @SETTINGS
    @given(data=rst.rcac_step_data(n_c=1))
    def test_rcac_step_against_module(self, data):
        theirs = rcac.eval(dict(data, component="rcac_step", scenario={"base": "nominal", "n_c": 1}), path="fast")
        mine = independent.rcac_step(**data)
        for key in ("Theta_next", "P_next", "u"):
            assert_close(key, mine[key], theirs[key], 1e-9)

    def test_rcac_step_nominal_against_module(self):
        # The nominal n_c = 2 (l_Θ = 88) at one fixed point of a closed-loop-like history.
        rng = np.random.default_rng(1)
        u, z = rng.uniform(-1, 1, (3, 4)), rng.uniform(-1, 1, (3, 7))  # u_{k-1..k-3}, z_{k-1..k-3}
        B = rng.uniform(-10, 10, (88, 1))
        data = {"k": 12, "Theta": rng.uniform(-0.1, 0.1, 88), "P": 100 * np.eye(88) + B @ B.T,
                "phi_prev": np.concatenate([u[1], u[2], z[1], z[2]]), "u_prev": u[0],
                "z": rng.uniform(-1, 1, 7), "phi": np.concatenate([u[0], u[1], z[0], z[1]])}
        theirs = rcac.eval(dict(data, component="rcac_step"), path="fast")
        mine = independent.rcac_step(**data)
        for key in ("Theta_next", "P_next", "u"):
            assert_close(key, mine[key], theirs[key], 1e-9)


if __name__ == "__main__":
    unittest.main()
