#!/usr/bin/env python3
"""Regenerates the study presets ng-cu2.0 ... wg-cu3.5 (docs/gsd.md explains the choice).

Each curve is a log-normal grading truncated at +-1.5 sigma around d50 = 1 mm, tabulated
at 13 points evenly spaced in z and rounded to 4 significant digits. sigma is adjusted
until the tabulated curve, interpolated log-linearly as SoilFabric does, has the target
Cu (for Cu = 3.0 a hair above, so rounding can never classify it as narrow-graded).
Usage: resources/scenes/generate_presets.py  (writes next to this script)
"""
import json
import math
import os

TRUNCATION = 1.5  # in standard deviations
POINTS = 13
D50_MM = 1.0
BOX_M = 0.02


def phi(z):
    return 0.5 * (1.0 + math.erf(z / math.sqrt(2.0)))


def truncated_inverse(p):
    lo, hi = -TRUNCATION, TRUNCATION
    a, b = phi(-TRUNCATION), phi(TRUNCATION)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (phi(mid) - a) / (b - a) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def tabulate(cu):
    sigma = math.log(cu) / (truncated_inverse(0.6) - truncated_inverse(0.1))
    a, b = phi(-TRUNCATION), phi(TRUNCATION)
    points = []
    for k in range(POINTS):
        z = -TRUNCATION + 2.0 * TRUNCATION * k / (POINTS - 1)
        percent = 100.0 * (phi(z) - a) / (b - a)
        points.append([float("%.4g" % (D50_MM * math.exp(sigma * z))), float("%.4g" % percent)])
    points[0][1], points[-1][1] = 0.0, 100.0
    return points


def diameter_at(points, percent):
    for (d0, p0), (d1, p1) in zip(points, points[1:]):
        if p1 >= percent:
            t = (percent - p0) / (p1 - p0)
            return math.exp(math.log(d0) + t * (math.log(d1) - math.log(d0)))
    return points[-1][0]


def curve_for(cu_target):
    aim = cu_target * (1.0003 if cu_target == 3.0 else 1.0)
    cu = cu_target
    for _ in range(30):
        points = tabulate(cu)
        got = diameter_at(points, 60) / diameter_at(points, 10)
        cu *= aim / got
    return points


def scene(points):
    return {
        "format": "soilfabric-scene/1",
        "gsd": {"points_mm_percent": points, "intervals": 20},
        "specimen": {"container": {"box": [BOX_M, BOX_M, BOX_M]}, "porosity": 0.35,
                     "density": 2650, "arrangement": "layer-wise", "fill": "complete",
                     "seed": 1},
        "contact": {"kn": 2.0e7, "kt": 2.0e7, "gn": 1.6e4, "gt": 0.8e4, "mu": 0.5,
                    "beta": 0.12, "eta": 1.0},
        "gravity": [0, 0, 0],
        "time": {"dt": "auto", "dt_safety": 0.1, "t_end": 0.012, "output_every": 3.2e-4},
        "oedometer": {"mode": "stress", "stress": 1.0e5},
        "stop": {"kinetic_energy": 1.0e-7},
        "fabric": {"min_contacts": 4, "force_threshold": 1e-12},
    }


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    for cu in (2.0, 2.5, 3.0, 3.5):
        name = "%s-cu%.1f.json" % ("ng" if cu < 3.0 else "wg", cu)
        with open(os.path.join(here, name), "w") as f:
            f.write(json.dumps(scene(curve_for(cu)), indent=2) + "\n")
        print(name)
