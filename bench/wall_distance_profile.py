#!/usr/bin/env python3
"""Porosity by distance from the side walls of a box specimen, integrated exactly
(docs/benchmarks.md, "The packing measures without aliasing"): an independent check of
the sampled measures in packing.json, and the wall layer's structure in fine steps.

Each slab parallel to a side wall gets, from every sphere, the exact volume of the sphere
between the slab's two planes; the four side walls are averaged (the corners, where two
walls' slabs meet, count in both). The bottom and top are left out: they are
given by z slabs, which `--z` prints instead.

usage: bench/wall_distance_profile.py PARTICLES.csv BOX_X BOX_Y [--bins N] [--step D]
                                        [--z N]
  PARTICLES.csv  soilfabric-cli export --in SPECIMEN.h5 --csv DIR writes DIR/particles.csv
  BOX_X BOX_Y    the box's side lengths (m), centred on the origin like the specimen
  --bins N       slabs to print (default 24)
  --step D       slab thickness in finest diameters (default 0.25)
  --z N          instead: porosity of N equal slabs from the bottom to the top grain
"""
import argparse
import csv
import math


def slab_volume(radius, centre_to_lo, centre_to_hi):
    """Volume of a sphere between two planes at signed distances from its centre (m^3)."""
    lo = max(-radius, min(radius, centre_to_lo))
    hi = max(-radius, min(radius, centre_to_hi))
    if hi <= lo:
        return 0.0
    cap = lambda t: math.pi * (radius * radius * t - t ** 3 / 3.0)
    return cap(hi) - cap(lo)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("particles")
    parser.add_argument("box_x", type=float)
    parser.add_argument("box_y", type=float)
    parser.add_argument("--bins", type=int, default=24)
    parser.add_argument("--step", type=float, default=0.25)
    parser.add_argument("--z", type=int, default=0)
    args = parser.parse_args()

    centres, radii = [], []
    with open(args.particles) as f:
        for row in csv.DictReader(f):
            centres.append((float(row["x"]), float(row["y"]), float(row["z"])))
            radii.append(float(row["radius"]))
    bottom = min(c[2] - r for c, r in zip(centres, radii))
    top = max(c[2] + r for c, r in zip(centres, radii))
    height = top - bottom
    solid = sum(4.0 / 3.0 * math.pi * r ** 3 for r in radii)
    print("grains %d, finest diameter %.4g mm, height %.4g mm, porosity %.4f"
          % (len(radii), 2e3 * min(radii), 1e3 * height,
             1.0 - solid / (args.box_x * args.box_y * height)))

    if args.z > 0:
        thickness = height / args.z
        filled = [0.0] * args.z
        for c, r in zip(centres, radii):
            for k in range(args.z):
                lo = bottom + k * thickness
                filled[k] += slab_volume(r, lo - c[2], lo + thickness - c[2])
        area = args.box_x * args.box_y
        print("z slabs, bottom to top:",
              " ".join("%.3f" % (1.0 - s / (area * thickness)) for s in filled))
        return

    thickness = args.step * 2.0 * min(radii)
    reach = args.bins * thickness
    filled = [0.0] * args.bins
    halves = (0.5 * args.box_x, 0.5 * args.box_y)
    for c, r in zip(centres, radii):
        for axis in (0, 1):
            for sign in (-1.0, 1.0):
                to_wall = halves[axis] - sign * c[axis]  # centre's distance from that wall
                if to_wall - r > reach:
                    continue
                for k in range(args.bins):
                    filled[k] += slab_volume(r, k * thickness - to_wall,
                                             (k + 1) * thickness - to_wall)
    # Two walls of length box_y (the x walls) and two of length box_x.
    slab = thickness * height * 2.0 * (args.box_x + args.box_y)
    print("from the side walls, in slabs of %.3g finest diameters:" % args.step)
    print(" ".join("%.3f" % (1.0 - s / slab) for s in filled))


if __name__ == "__main__":
    main()
