"""Hypothesis strategies for property tests of RCAC attitude code (this project's and yours).

They mirror the RapidCheck generators of testing/include/rcac/testing/generators.hpp: every value
is built from integers, so a counterexample is exact in double, long double and multiprecision,
and shrinks towards simple values (small angles, axes on e_i). Physical meaning first: rotations
come from an axis and an angle, inertias from principal moments that satisfy the triangle
inequality and a rotation, RCAC data from bounded signals of a consistent history.

Example (your own ``my_rodrigues``, checked for RᵀR = I)::

    from hypothesis import given
    from rcac.testing import strategies as rst

    @given(rst.axis_angle())
    def test_orthogonal(axis_angle):
        axis, angle = axis_angle
        R = my_rodrigues(angle, axis)
        assert np.abs(R.T @ R - np.eye(3)).max() < 1e-14
"""

import math

import numpy as np
from hypothesis import strategies as st

__all__ = ["signed_unit", "in_range", "axis", "angle_rad", "axis_angle", "rodrigues", "rotation",
           "principal_moments", "inertia", "vector", "rcac_step_data"]


def signed_unit(bits=20):
    """k / 2^bits for an integer k in [-2^bits, 2^bits]: a number in [-1, 1] exact in every binary type."""
    n = 1 << bits
    return st.integers(-n, n).map(lambda k: k / n)


def in_range(lo, hi, bits=20):
    """A number in [lo, hi] on a grid of (hi - lo) / 2^bits."""
    return signed_unit(bits).map(lambda x: lo + (hi - lo) * (x + 1) / 2)


def axis():
    """A non-zero axis with integer components in [-1000, 1000] (not normalized: callers normalize)."""
    c = st.integers(-1000, 1000)
    return st.tuples(c, c, c).filter(lambda t: t != (0, 0, 0)).map(lambda t: np.array(t, dtype=float))


def angle_rad(max_deg=180):
    """An angle in radians from an integer number of millidegrees in [-max_deg, max_deg]."""
    return st.integers(-max_deg * 1000, max_deg * 1000).map(lambda mdeg: (mdeg / 1000) * math.pi / 180)


def axis_angle(max_deg=180):
    """(axis, angle in radians)."""
    return st.tuples(axis(), angle_rad(max_deg))


def rodrigues(phi_rad, axis):
    """R(φ, ξ) = cos φ I + (1 - cos φ) ξξᵀ + sin φ ξ^× (docs/MODEL.md (A.33)), the axis normalized."""
    xi = np.asarray(axis, dtype=float)
    xi = xi / np.linalg.norm(xi)
    c, s = math.cos(phi_rad), math.sin(phi_rad)
    cross = np.array([[0, -xi[2], xi[1]], [xi[2], 0, -xi[0]], [-xi[1], xi[0], 0]])
    return c * np.eye(3) + (1 - c) * np.outer(xi, xi) + s * cross


def rotation(max_deg=180):
    """A rotation R(φ, ξ) (A.33), 3 x 3 float64, from a random axis and angle."""
    return axis_angle(max_deg).map(lambda p: rodrigues(p[1], p[0]))


def principal_moments(lo=1, hi=30):
    """Principal moments in [lo, hi] kg·m², satisfying the triangle inequality λ_i + λ_j >= λ_k."""
    m = in_range(lo, hi, 12)
    return (st.tuples(m, m, m)
            .filter(lambda l: l[0] + l[1] >= l[2] and l[0] + l[2] >= l[1] and l[1] + l[2] >= l[0])
            .map(lambda l: np.array(l)))


def inertia(lo=1, hi=30):
    """An inertia Rᵀ diag(λ) R (kg·m², 3 x 3) from principal moments and a rotation."""
    return st.tuples(principal_moments(lo, hi), rotation()).map(lambda p: p[1].T @ np.diag(p[0]) @ p[1])


def vector(n, scale=1, bits=20):
    """A float64 vector of n entries in [-scale, scale]: scale · k_i / 2^bits, integers k_i."""
    m = 1 << bits
    # One map for the whole list (not one per entry): Hypothesis draws long vectors several times faster.
    return st.lists(st.integers(-m, m), min_size=n, max_size=n).map(lambda ks: scale * (np.array(ks, dtype=float) / m))


@st.composite
def rcac_step_data(draw, l_u=4, l_z=7, n_c=2, k_min=0, k_max=50, P_rank=1):
    """The inputs of one RCAC step (docs/MODEL.md §4), as the keys of the ``rcac_step`` request of
    ``rcac eval``: k, Theta (Θ_k), P (P_k), phi_prev (φ_{k-1}), u_prev (u_{k-1}), z (z_k), phi (φ_k).

    From one history of controls u_{k-1..k-1-n_c} in [-1, 1] and performance z_{k-1..k-1-n_c} in
    [-1, 1], so that φ_k = [u_{k-1}; ...; u_{k-n_c}; z_{k-1}; ...; z_{k-n_c}] (A.26), φ_{k-1} its
    predecessor and u_prev = u_{k-1} agree as in a closed loop; Θ_k in [-0.1, 0.1]^{l_Θ} and
    P_k = 100 I + B Bᵀ (symmetric positive definite, B of rank P_rank with entries in [-10, 10]).
    Defaults: System A with CMGs (l_u = 4, l_z = 7, n_c = 2; l_Θ = 88).
    """
    us = [draw(vector(l_u)) for _ in range(n_c + 1)]  # u_{k-1}, ..., u_{k-1-n_c}
    zs = [draw(vector(l_z)) for _ in range(n_c + 1)]
    n_phi = n_c * (l_u + l_z)
    l_Theta = l_u * n_phi
    B = draw(vector(l_Theta * P_rank, 10)).reshape(l_Theta, P_rank)
    return {
        "k": draw(st.integers(k_min, k_max)),
        "Theta": draw(vector(l_Theta, 0.1)),
        "P": 100 * np.eye(l_Theta) + B @ B.T,
        "phi_prev": np.concatenate(us[1:] + zs[1:]),
        "u_prev": us[0],
        "z": draw(vector(l_z)),
        "phi": np.concatenate(us[:-1] + zs[:-1]),
    }
