"""Random well-conditioned requests for every `rcac eval` component, with inputs as 25-digit
decimal strings (exact decimals in the interval precision). Standard library only, so that a script
without the module rcac (tests/mutation/enclosure_mutation.sh) can use them too.
Each generator takes a random.Random and returns one request dict.
"""

import math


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
