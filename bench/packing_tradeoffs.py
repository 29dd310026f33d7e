#!/usr/bin/env python3
"""Packing run time against accuracy (docs/benchmarks.md, "Packing: run time against
accuracy"): the knobs that trade time in the packing stage (gsd.intervals, specimen.fill,
specimen.densify) on one scene, each run measured for time, fidelity to the asked grading
(D10, D30, D60 of the placed grains by mass against the curve's) and porosity (against the
target, and core against shell).

usage: bench/packing_tradeoffs.py SCENE.json WORK_DIR [BUILD_DIR]
Prints a Markdown table; with python3-matplotlib also writes WORK_DIR/packing-tradeoffs.png
(run time against the D-value error and the porosity error, per fill).
"""
import csv
import json
import os
import subprocess
import sys
import time


def percent_finer_diameter(diameters_masses, percent):
    """Diameter below which `percent` of the mass lies (log-linear between grains)."""
    total = sum(m for _, m in diameters_masses)
    cumulative = 0.0
    previous_d, previous_p = diameters_masses[0][0], 0.0
    for d, m in diameters_masses:
        cumulative += m
        p = 100.0 * cumulative / total
        if p >= percent:
            if p == previous_p:
                return d
            t = (percent - previous_p) / (p - previous_p)
            return previous_d * (d / previous_d) ** t
        previous_d, previous_p = d, p
    return diameters_masses[-1][0]


def placed_grading(particles_csv):
    grains = []
    with open(particles_csv, newline="") as f:
        for row in csv.DictReader(f):
            r = float(row["radius"])
            grains.append((2.0 * r, r ** 3))  # mass proportional to r^3 (one density)
    grains.sort()
    return {x: percent_finer_diameter(grains, x) for x in (10, 30, 60)}


def run(cli, scene, work, name):
    path = os.path.join(work, name + ".json")
    with open(path, "w") as f:
        json.dump(scene, f)
    out = os.path.join(work, name)
    os.makedirs(out, exist_ok=True)
    asked = json.loads(subprocess.run([cli, "gsd", path, "--json"], check=True,
                                      capture_output=True, text=True).stdout)
    start = time.monotonic()
    packed = subprocess.run([cli, "pack", path, "--out", os.path.join(out, "s.h5"), "--json",
                             "--csv", out], check=True, capture_output=True, text=True)
    seconds = time.monotonic() - start
    report = json.loads(packed.stdout)
    placed = placed_grading(os.path.join(out, "particles.csv"))
    d_error = max(abs(placed[x] / asked["d%d" % x] - 1.0) for x in (10, 30, 60))
    return seconds, report, d_error


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    scene_path, work = sys.argv[1], sys.argv[2]
    build = sys.argv[3] if len(sys.argv) > 3 else "build/release"
    cli = os.path.join(build, "app", "soilfabric-cli")
    os.makedirs(work, exist_ok=True)
    with open(scene_path) as f:
        base = json.load(f)
    print("| gsd.intervals | fill | densify | time (s) | grains placed | placed by mass | "
          "worst D10/D30/D60 error | porosity (target %g) | core / shell / wall layer |"
          % base.get("specimen", {}).get("porosity", 0.35))
    print("|---|---|---|---|---|---|---|---|---|")
    rows = []
    for intervals in (10, 20, 40):
        for fill, densify in (("original", False), ("complete", False), ("complete", True)):
            scene = json.loads(json.dumps(base))
            scene.setdefault("gsd", {})["intervals"] = intervals
            scene.setdefault("specimen", {})["fill"] = fill
            scene["specimen"]["densify"] = densify
            name = "i%d-%s-%s" % (intervals, fill, "d" if densify else "g")
            seconds, r, d_error = run(cli, scene, work, name)
            # A region the wall layer covers has no porosity (null).
            region = lambda p: "-" if p is None else "%.3f" % p
            print("| %d | %s | %s | %.2f | %d of %d | %.1f %% | %.1f %% | %.3f | %s / %s / %s |"
                  % (intervals, fill, "yes" if densify else "no", seconds, r["placed"],
                     r["asked"], 100.0 * r["placed_fraction_mass"], 100.0 * d_error,
                     r["porosity"], region(r["core_porosity"]), region(r["shell_porosity"]),
                     region(r["wall_layer_porosity"])), flush=True)
            rows.append((intervals, fill, densify, seconds, 100.0 * d_error,
                         abs(r["porosity"] - r["target_porosity"])))
    plot(rows, os.path.join(work, "packing-tradeoffs.png"))


def plot(rows, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("no figure: python3-matplotlib is not installed", file=sys.stderr)
        return
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
    for fill, densify, marker in (("original", False, "s"), ("complete", False, "o"),
                                  ("complete", True, "^")):
        mine = [r for r in rows if r[1] == fill and r[2] == densify]
        label = fill + (" + densify" if densify else "")
        for axis, column in ((left, 4), (right, 5)):
            axis.plot([r[3] for r in mine], [r[column] for r in mine], marker=marker,
                      label=label)
            for r in mine:
                axis.annotate("%d" % r[0], (r[3], r[column]), textcoords="offset points",
                              xytext=(4, 4), fontsize=8)
    left.set_ylabel("worst D10/D30/D60 error (%)")
    right.set_ylabel("|porosity - target| (-)")
    for axis in (left, right):
        axis.set_xscale("log")
        axis.set_xlabel("packing time (s), labels: gsd.intervals")
        axis.grid(True, alpha=0.3)
    left.legend()
    fig.suptitle("Packing: run time against accuracy (default scene, 3911 grains)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print("wrote", path, file=sys.stderr)


if __name__ == "__main__":
    main()
