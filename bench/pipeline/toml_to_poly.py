#!/usr/bin/env python3
"""A metree TOML device whose regions are all boxes, as a TetGen .poly with one region attribute per region.

The boxes' coordinates make a tensor grid; every grid cell belongs to the box that holds its centre (or to
none: outside). The facets are the grid cells' faces between different regions or the outside, so the
piecewise linear complex is conforming by construction, and one region point per grid cell marks it.
Coordinates are written as the TOML's own decimals (TetGen reads doubles; metree's .poly reader reads them
exactly). Usage: toml_to_poly.py DEVICE.toml OUT.poly
"""
import sys
import tomllib
from fractions import Fraction


def decimal(x: Fraction) -> str:
    # The boxes' short decimals: the shortest repr of their double is the decimal itself.
    return str(x.numerator) if x.denominator == 1 else repr(float(x))


def exact(v) -> Fraction:
    return Fraction(str(v))  # the decimal as written, not its nearest double


def main(device_path: str, out_path: str) -> None:
    with open(device_path, "rb") as f:
        device = tomllib.load(f)
    boxes = []
    for r in device["region"]:
        if "box" not in r:
            sys.exit(f"{device_path}: region '{r['name']}' is no box; only box devices are converted")
        boxes.append(([exact(v) for v in r["box"]["min"]], [exact(v) for v in r["box"]["max"]]))
    lines = [sorted({b[s][a] for b in boxes for s in (0, 1)}) for a in range(3)]
    n = [len(l) - 1 for l in lines]

    def owner(i, j, k):
        if min(i, j, k) < 0 or i >= n[0] or j >= n[1] or k >= n[2]:
            return 0
        c = [(lines[0][i] + lines[0][i + 1]) / 2, (lines[1][j] + lines[1][j + 1]) / 2, (lines[2][k] + lines[2][k + 1]) / 2]
        for r, (lo, hi) in enumerate(boxes):
            if all(lo[a] < c[a] < hi[a] for a in range(3)):
                return r + 1
        return 0

    label = {(i, j, k): owner(i, j, k) for i in range(-1, n[0] + 1) for j in range(-1, n[1] + 1) for k in range(-1, n[2] + 1)}
    vertex = {}

    def v(i, j, k):
        return vertex.setdefault((i, j, k), len(vertex) + 1)

    facets = []
    for (i, j, k), r in label.items():
        if min(i, j, k) < 0:
            continue
        for axis in range(3):
            # The face between cell (i, j, k) and its neighbour below along axis.
            below = [i, j, k]
            below[axis] -= 1
            if label.get(tuple(below), 0) == r:
                continue
            if r == 0 and label.get(tuple(below), 0) == 0:
                continue
            u, w = [a for a in range(3) if a != axis]
            corners = []
            for du, dw in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = [i, j, k]
                p[u] += du
                p[w] += dw
                corners.append(v(*p))
            facets.append(corners)
    with open(out_path, "w") as out:
        out.write(f"# {device.get('name', device_path)}: converted by bench/pipeline/toml_to_poly.py\n")
        out.write(f"{len(vertex)} 3 0 0\n")
        for (i, j, k), number in sorted(vertex.items(), key=lambda e: e[1]):
            out.write(f"{number} {decimal(lines[0][i])} {decimal(lines[1][j])} {decimal(lines[2][k])}\n")
        out.write(f"{len(facets)} 0\n")
        for f in facets:
            out.write("1\n4 " + " ".join(map(str, f)) + "\n")
        out.write("0\n")  # no holes
        cells = [(c, r) for c, r in label.items() if r > 0]
        out.write(f"{len(cells)}\n")
        for number, ((i, j, k), r) in enumerate(sorted(cells), start=1):
            c = [(lines[0][i] + lines[0][i + 1]) / 2, (lines[1][j] + lines[1][j + 1]) / 2, (lines[2][k] + lines[2][k + 1]) / 2]
            out.write(f"{number} {float(c[0])!r} {float(c[1])!r} {float(c[2])!r} {r}\n")
    volume = sum((lines[0][i + 1] - lines[0][i]) * (lines[1][j + 1] - lines[1][j]) * (lines[2][k + 1] - lines[2][k])
                 for (i, j, k), r in label.items() if r > 0)
    print(float(volume))


if __name__ == "__main__":
    main(*sys.argv[1:])
