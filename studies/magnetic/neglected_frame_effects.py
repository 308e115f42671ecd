#!/usr/bin/env python3
"""How large, on the field at the spacecraft, is each Earth-orientation effect that System B's
frames neglect (docs/ERRATA.md, "Earth orientation")?

The project takes the Earth-fixed frame as the inertial frame rotated about z by the Earth rotation
angle alone (UT1 = UTC). Each neglected effect is, over a run, a small rotation eps of the
Earth-fixed frame about an axis n: the field model is then evaluated at R(-eps, n) r_EF and its
vector is rotated by R(eps, n). This script evaluates that change of the field, |dB|, with
`rcac.eval(..., path="fast")` (the Python module; the fast path's IGRF-14, GeographicLib) at every
10 s sample of one orbit (the orbit of docs/MODEL.md §8, epoch 2010-01-01T00:00 UTC), and prints
the largest |dB| in nT for each effect. Prints only; writes no file.

Usage: PYTHONPATH=build/python python3 studies/magnetic/neglected_frame_effects.py
"""
import math
import sys

import rcac

if len(sys.argv) > 1:
    sys.exit(__doc__)
ARCSEC = math.pi / (180 * 3600)
EARTH_RATE = 2 * math.pi * 1.00273781191135448 / 86400  # rad/s, d(ERA)/dt
DECIMAL_YEAR = 2010.0

# (name, rotation angle eps in rad, axis, why that size)
EFFECTS = [
    ("UT1 - UTC (|UT1 - UTC| <= 0.9 s)", 0.9 * EARTH_RATE, (0, 0, 1),
     "0.9 s of Earth rotation"),
    ("polar motion (pole offset <= 0.5 arcsec)", 0.5 * ARCSEC, (1, 0, 0),
     "largest pole offset of recent decades, about an equatorial axis"),
    ("precession over a 10-orbit run (50.3 arcsec/yr)", 50.3 * ARCSEC * 10 * 5615 / (365.25 * 86400), (1, 0, 0),
     "the frame's drift during the run; a constant offset only relabels the inertial frame"),
    ("nutation over a 10-orbit run (<= 0.2 arcsec per 0.65 d)", 0.2 * ARCSEC, (1, 0, 0),
     "the fortnightly and semiannual terms' change within the run (the 18.6-yr term changes less)"),
]


def evaluate(request):
    return rcac.eval(request, path="fast")


def rotate(v, axis, angle):
    """Rodrigues: R(angle, axis) v."""
    c, s = math.cos(angle), math.sin(angle)
    k = axis
    kv = sum(a * b for a, b in zip(k, v))
    cross = (k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0])
    return [v[i] * c + cross[i] * s + k[i] * kv * (1 - c) for i in range(3)]


def field_ef(r_m):
    x, y, z = r_m
    r = math.sqrt(x * x + y * y + z * z)
    colat = math.degrees(math.acos(z / r))
    lon = math.degrees(math.atan2(y, x))
    b = evaluate({"component": "igrf", "decimal_year": DECIMAL_YEAR,
                  "geocentric": {"colatitude_deg": colat, "longitude_deg": lon, "radius_km": r / 1000}})
    return b["earth_fixed_nT"]


worst = {name: (0.0, 0.0) for name, *_ in EFFECTS}
for t in range(0, 5615, 10):
    r = evaluate({"component": "orbit", "t_s": t})["position_earth_fixed_m"]
    b0 = field_ef(r)
    for name, eps, axis, _ in EFFECTS:
        b1 = rotate(field_ef(rotate(r, axis, -eps)), axis, eps)
        d = math.sqrt(sum((p - q) ** 2 for p, q in zip(b1, b0)))
        if d > worst[name][0]:
            worst[name] = (d, math.sqrt(sum(p * p for p in b0)))

print(f"largest |dB| over one orbit (562 samples of 10 s), IGRF-14 at {DECIMAL_YEAR}, rcac eval --path fast")
print(f"{'effect':58} {'eps (rad)':>10} {'max |dB| (nT)':>14} {'|B| there (nT)':>15}")
for name, eps, _, why in EFFECTS:
    d, b = worst[name]
    print(f"{name:58} {eps:10.2e} {d:14.3f} {b:15.0f}   ({why})")
