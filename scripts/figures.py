#!/usr/bin/python3
"""The figures of docs/figures/, drawn from metree's own output (docs/tutorial.md, docs/table1.md).

Each figure is made by running `metree mesh` on a device and reading the mesh.vtu it writes (meshio), or
`metree explain leaf` on one leaf and reading its JSON:
  patterns.png        the refinement of one brick, one prism and one pyramid across chosen axes (Figs. 5 to 7)
  <device>.png        a cut through the device's mesh, whole and zoomed: regions coloured, then the net
                      doping shaded (Figs. 18 to 20), for examples/mosfet.toml and examples/paper/
  oct-me-cmos.png     Omega_oct beside Omega_me on examples/paper/cmos.toml, the same input (Fig. 21)
  oct-me-mosfet.png   the same on examples/mosfet.toml
  algorithm3.png      one prism leaf before and after Algorithm 3's insertion (Fig. 16), from `metree explain
                      leaf`: tall, one point settles it; flat, the same pattern needs two

  scripts/figures.py --metree build/dev/metree                  # all of them into docs/figures/
  scripts/figures.py --metree M --only mosfet --out DIR --size 0.2   # one, coarser (the test's)

Needs Debian's python3-meshio, python3-matplotlib and python3-numpy (/usr/bin/python3).
"""
import argparse
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection  # noqa: E402

SOURCE = Path(__file__).resolve().parent.parent
DPI = 100
# A device: its file, the axis the cut is normal to, where (a fraction of that extent), and the zoomed
# window in the cut's two coordinates (micrometres).
DEVICES = {
    "mosfet": ("examples/mosfet.toml", 1, 0.5, ((0.5, 1.5), (-0.3, 0.1))),
    "ecl": ("examples/paper/ecl.toml", 1, 0.5, ((2.5, 5.5), (-1.5, 0.5))),
    "locos": ("examples/paper/locos.toml", 1, 0.5, ((0.5, 2.5), (-0.6, 0.3))),
    "mct": ("examples/paper/mct.toml", 1, 0.5, ((0, 10), (-8, 0.6))),
    "cmos": ("examples/paper/cmos.toml", 1, 0.5, ((0.5, 3.5), (-1.5, 0.5))),
}
OCT_ME = ("cmos", "mosfet")  # the devices of the oct-me figures
EDGES = {  # VTK's vertex order
    "tetra": [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)],
    "pyramid": [(0, 1), (1, 2), (2, 3), (3, 0), (0, 4), (1, 4), (2, 4), (3, 4)],
    "wedge": [(0, 1), (1, 2), (2, 0), (3, 4), (4, 5), (5, 3), (0, 3), (1, 4), (2, 5)],
    "hexahedron": [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)],
}


def run_mesh(metree, device, options, work):
    out = Path(work) / f"mesh-{len(list(Path(work).iterdir()))}"
    command = [metree, "mesh", str(device), "-o", str(out), "--quiet", *options]
    r = subprocess.run(command, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"figures: {' '.join(command)} failed with exit {r.returncode}: {r.stderr.strip()}")
    return meshio.read(out / "mesh.vtu")


def cells_of(mesh):
    """(type, vertex indices, region) for every cell."""
    regions = mesh.cell_data["region"]
    for block, region in zip(mesh.cells, regions):
        for vertices, r in zip(block.data, region):
            yield block.type, vertices, int(r)


def cut(mesh, axis, level):
    """The polygons where the plane x_axis = level cuts the cells: (2-D vertices, region, mean doping)."""
    keep = [a for a in range(3) if a != axis]
    doping = mesh.point_data.get("net_doping", np.zeros(len(mesh.points)))
    polygons = []
    for kind, vertices, region in cells_of(mesh):
        p = mesh.points[vertices]
        d = doping[vertices]
        on = p[:, axis] == level
        hits, values = list(p[on][:, keep]), list(d[on])
        for i, j in EDGES[kind]:
            a, b = p[i][axis] - level, p[j][axis] - level
            if (a < 0 < b) or (b < 0 < a):
                t = a / (a - b)
                hits.append(p[i][keep] + t * (p[j][keep] - p[i][keep])), values.append(d[i] + t * (d[j] - d[i]))
        if len(hits) < 3:
            continue
        hits = np.unique(np.round(np.array(hits), 12), axis=0)
        if len(hits) < 3:
            continue
        centre = hits.mean(axis=0)
        order = np.argsort(np.arctan2(hits[:, 1] - centre[1], hits[:, 0] - centre[0]))
        polygons.append((hits[order], region, float(np.mean(values))))
    return polygons


def signed_log(n):
    """sign(N) log10(1 + |N| / 10^10): the doping in decades above an intrinsic-like 10^10 cm^-3."""
    return math.copysign(math.log10(1 + abs(n) / 1e10), n)


def draw_cut(ax, polygons, names, colour_by, window=None):
    verts = [p for p, _, _ in polygons]
    if colour_by == "region":
        colours = [plt.cm.tab10(r % 10) for _, r, _ in polygons]
        collection = PolyCollection(verts, facecolors=colours, edgecolors="black", linewidths=0.15)
    else:
        values = np.array([signed_log(n) for _, _, n in polygons])
        limit = max(1.0, float(np.abs(values).max()))
        collection = PolyCollection(verts, array=values, cmap="RdBu_r", clim=(-limit, limit), edgecolors="black",
                                    linewidths=0.15)
    ax.add_collection(collection)
    lo, hi = np.min([v.min(axis=0) for v in verts], axis=0), np.max([v.max(axis=0) for v in verts], axis=0)
    extent = window or ((lo[0], hi[0]), (lo[1], hi[1]))
    # Equal scales unless that makes the picture a sliver (MCT is 10 x 500 micrometres).
    tall = (extent[1][1] - extent[1][0]) / (extent[0][1] - extent[0][0])
    ax.set_aspect("equal" if 1 / 8 <= tall <= 8 else "auto")
    ax.autoscale_view()
    if window:
        ax.set_xlim(*window[0])
        ax.set_ylim(*window[1])
    if colour_by == "region":
        used = sorted({r for _, r, _ in polygons})
        handles = [plt.Rectangle((0, 0), 1, 1, color=plt.cm.tab10(r % 10)) for r in used]
        ax.legend(handles, [names[r] for r in used], fontsize=6, loc="lower left", framealpha=0.8)
    return collection


def region_names(mesh):
    """Region number -> name: VTU's field region_names, the names NUL-terminated in region order."""
    raw = bytes(mesh.field_data["region_names"].tolist()).decode()
    return dict(enumerate(raw.split("\0")[:-1]))


def device_figure(metree, name, work, out, size):
    file, axis, fraction, window = DEVICES[name]
    options = ["--max-size", str(size)] if size else []
    mesh = run_mesh(metree, SOURCE / file, options, work)
    lo, hi = mesh.points[:, axis].min(), mesh.points[:, axis].max()
    level = lo + fraction * (hi - lo)
    polygons = cut(mesh, axis, level)
    names = region_names(mesh)
    axes_names = [a for i, a in enumerate("xyz") if i != axis]
    fig, grid = plt.subplots(2, 2, figsize=(10, 8), dpi=DPI)
    for row, colour_by in enumerate(("region", "doping")):
        for col, zoom in enumerate((None, window)):
            ax = grid[row][col]
            c = draw_cut(ax, polygons, names, colour_by, zoom)
            ax.set_xlabel(f"{axes_names[0]} (µm)")
            ax.set_ylabel(f"{axes_names[1]} (µm)")
            ax.set_title(("whole" if zoom is None else "zoomed") + (", regions" if colour_by == "region" else
                                                                 ", net doping"), fontsize=9)
            if colour_by == "doping" and col == 1:
                fig.colorbar(c, ax=ax, label="sign(N) log10(1 + |N| / 1e10 cm^-3)")
    fig.suptitle(f"{file}: {len(mesh.points):,} points, {sum(len(b.data) for b in mesh.cells):,} cells; "
                 f"the cut {'xyz'[axis]} = {level:g} µm", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / f"{name}.png")
    plt.close(fig)


def oct_me_figure(metree, name, work, out):
    file, axis, fraction, window = DEVICES[name]
    fig, grid = plt.subplots(1, 2, figsize=(10, 4.5), dpi=DPI)
    for ax, (label, options) in zip(grid, (("Omega_oct (--isotropic)", ["--isotropic"]), ("Omega_me", []))):
        mesh = run_mesh(metree, SOURCE / file, options, work)
        lo, hi = mesh.points[:, axis].min(), mesh.points[:, axis].max()
        draw_cut(ax, cut(mesh, axis, lo + fraction * (hi - lo)), region_names(mesh), "region", window)
        ax.set_title(f"{label}: {len(mesh.points):,} points", fontsize=9)
    fig.suptitle(f"{file}, the same input, zoomed at the gate (cf. Fig. 21)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / f"oct-me-{name}.png")
    plt.close(fig)


# One macro-element per type, refined by max_size across the axes named (the split table closes the set).
PATTERN_SHAPES = {
    "brick": 'box = { min = [0, 0, 0], max = [1, 1, 1] }',
    "prism": 'extrude = { axis = "y", from = 0, to = 1, polygon = [[0, 0], [1, 0], [0, 1]] }',
    "pyramid": ('polyhedron = { vertices = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1]], '
                'faces = [[0, 3, 2, 1], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]] }'),
}
PATTERN_AXES = {"brick": ["x", "xy", "xyz"], "prism": ["y", "x", "xyz"], "pyramid": ["xyz"]}


def patterns_figure(metree, work, out):
    rows = list(PATTERN_SHAPES)
    fig = plt.figure(figsize=(10, 10), dpi=DPI)
    for r, shape in enumerate(rows):
        for c, axes in enumerate(PATTERN_AXES[shape]):
            sizes = ", ".join("0.6" if a in axes else "2" for a in "xyz")
            device = Path(work) / f"{shape}-{axes}.toml"
            device.write_text(f'name = "{shape}"\n\n[[region]]\nname = "{shape}"\nmaterial = "Silicon"\n'
                              f'{PATTERN_SHAPES[shape]}\n\n[refinement]\nmax_size = [{sizes}]\n')
            mesh = run_mesh(metree, device, [], work)
            ax = fig.add_subplot(len(rows), 3, 3 * r + c + 1, projection="3d")
            segments = []
            for kind, vertices, _ in cells_of(mesh):
                segments += [(mesh.points[vertices[i]], mesh.points[vertices[j]]) for i, j in EDGES[kind]]
            ax.add_collection3d(Line3DCollection(segments, colors="black", linewidths=0.8))
            ax.set_xlim(0, 1), ax.set_ylim(0, 1), ax.set_zlim(0, 1)
            ax.set_xlabel("x"), ax.set_ylabel("y"), ax.set_zlabel("z")
            ax.set_title(f"{shape}, max_size < 1 along {axes}: {sum(len(b.data) for b in mesh.cells)} cells",
                         fontsize=8)
    fig.suptitle("Refinement of the three macro-element types (cf. Figs. 5 to 7), from metree mesh", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "patterns.png")
    plt.close(fig)


# Fig. 16's prism: the midpoint of one leg at z = 0 makes the hypotenuse face's sphere hold a point.
# Tall (2 x 2 x 2), the hypotenuse midpoint below settles it; flat (4 x 4 x 2), that point lies inside the
# top triangle's sphere, and the one above it goes in too (docs/tessellate.md, "One leaf, before and after").
ALGORITHM3_LEAVES = [("prism", "1,1,1", "###.....#.........#.#.....#"), ("prism", "2,2,1", "###.....#.........#.#.....#")]
FACES = {  # VTK's vertex order, the same as Gmsh's for these cells
    "tetrahedron": [(0, 1, 2), (0, 1, 3), (1, 2, 3), (0, 2, 3)],
    "pyramid": [(0, 1, 2, 3), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)],
    "prism": [(0, 1, 2), (3, 4, 5), (0, 1, 4, 3), (1, 2, 5, 4), (2, 0, 3, 5)],
    "hexahedron": [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)],
}
CELL_COLOURS = {"tetrahedron": "tab:blue", "pyramid": "tab:orange", "prism": "tab:green", "hexahedron": "tab:purple"}


def explain_leaf(metree, kind, half_extents, key):
    command = [metree, "explain", "leaf", "--type", kind, "--half-extents", half_extents, "--key", key]
    r = subprocess.run(command, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"figures: {' '.join(command)} failed with exit {r.returncode}: {r.stderr.strip()}")
    return json.loads(r.stdout)


def coordinates(tessellation):
    return {p["position"]: np.array(p["double"]) for p in tessellation["points"]}


def plane_basis(points):
    """Two orthonormal vectors spanning the plane of these coplanar points."""
    u = points[1] - points[0]
    normal = next(n for n in (np.cross(u, q - points[0]) for q in points[2:]) if np.linalg.norm(n) > 0)
    u, normal = u / np.linalg.norm(u), normal / np.linalg.norm(normal)
    return u, np.cross(normal, u)


def leaf_axes(ax, leaf, title):
    extent = [2 * h for h in leaf["half_extents"]]
    ax.set_xlim(0, extent[0]), ax.set_ylim(0, extent[1]), ax.set_zlim(0, extent[2])
    ax.set_box_aspect(extent)
    ax.set_xticks([0, extent[0] / 2, extent[0]]), ax.set_yticks([0, extent[1] / 2, extent[1]])
    ax.set_zticks([0, extent[2] / 2, extent[2]])
    ax.tick_params(labelsize=7)
    ax.set_xlabel("x"), ax.set_ylabel("y"), ax.set_zlabel("z")
    ax.view_init(elev=30, azim=-75)
    ax.computed_zorder = False  # the points in front of the faces, whatever the depth
    ax.set_title(title, fontsize=8)


def draw_points(ax, at, positions, **style):
    xyz = np.array([at[p] for p in positions])
    ax.scatter(xyz[:, 0], xyz[:, 1], xyz[:, 2], depthshade=False, zorder=10, **style)


def draw_before(ax, leaf, label):
    before = leaf["before"]
    at = coordinates(before)
    ax.add_collection3d(Line3DCollection([(at[a], at[b]) for a, b in before["hull_edges"]], colors="black", linewidths=0.8))
    offending = set()
    for v in before["theorem_4_violations"]:
        polygon = np.array([at[p] for p in v["polygon"]])
        u, w = plane_basis(polygon)
        centre = np.array(v["centre"]["double"])
        order = np.argsort([math.atan2((q - centre) @ w, (q - centre) @ u) for q in polygon])
        ax.add_collection3d(Poly3DCollection([polygon[order]], facecolors="tab:red", alpha=0.25, edgecolors="tab:red"))
        t = np.linspace(0, 2 * math.pi, 120)
        r = math.sqrt(v["squared_radius"]["double"])
        circle = centre + r * (np.outer(np.cos(t), u) + np.outer(np.sin(t), w))
        ax.plot(circle[:, 0], circle[:, 1], circle[:, 2], color="tab:red", linestyle="--", linewidth=0.8)
        inside = at[v["point"]]
        ax.plot(*zip(centre, inside), color="tab:red", linestyle=":", linewidth=1)
        ax.scatter(*centre, color="tab:red", marker="+", s=60, depthshade=False, zorder=10)
        offending.add(v["point"])
    draw_points(ax, at, [p for p in at if p not in offending], color="black", s=12)
    draw_points(ax, at, sorted(offending), color="tab:red", s=80, marker="X")
    v = before["theorem_4_violations"][0]
    dims = " x ".join(str(2 * h) for h in leaf["half_extents"])
    leaf_axes(ax, leaf, f"({label}) {leaf['type']} {dims}, not splittable: the point x lies inside the diametral\n"
                        f"sphere of the red face (+ its centre; dashed: its circle in the face's plane),\n"
                        f"distance² {v['squared_distance']['exact']} < radius² {v['squared_radius']['exact']} (Theorem 4)")


def draw_after(ax, leaf, label):
    a = leaf["algorithm3"]
    after = a["after"]
    at = coordinates(after)
    counts = {}
    for cell in after["cells"]:
        # Each cell shrunk towards its centroid, so that the cells stand apart.
        xyz = np.array([at[p] for p in cell["vertices"]])
        xyz = xyz.mean(axis=0) + 0.9 * (xyz - xyz.mean(axis=0))
        faces = [xyz[list(f)] for f in FACES[cell["type"]]]
        ax.add_collection3d(Poly3DCollection(faces, facecolors=CELL_COLOURS[cell["type"]], alpha=0.2,
                                             edgecolors=CELL_COLOURS[cell["type"]], linewidths=0.8))
        counts[cell["type"]] = counts.get(cell["type"], 0) + 1
    inserted = [p["position"] for p in a["inserted"]]
    draw_points(ax, at, [p for p in at if p not in inserted], color="black", s=12)
    draw_points(ax, at, inserted, color="black", s=130, marker="*")
    plural = {"tetrahedron": "tetrahedra", "pyramid": "pyramids", "prism": "prisms", "hexahedron": "hexahedra"}
    cells = ", ".join(f"{n} {t if n == 1 else plural[t]}" for t, n in counts.items())
    points = " and ".join(str(tuple(int(c) for c in p["double"])) for p in a["inserted"])
    leaf_axes(ax, leaf, f"({label}) Algorithm 3's rule {a['rule']} inserts {points} (*):\n"
                        f"splittable, {cells} (shrunk apart)")
    handles = [plt.Rectangle((0, 0), 1, 1, color=CELL_COLOURS[t], alpha=0.4) for t in counts]
    ax.legend(handles, list(counts), fontsize=7, loc="upper left", framealpha=0.8)


def algorithm3_figure(metree, out):
    fig = plt.figure(figsize=(10, 10), dpi=DPI)
    for row, (kind, half_extents, key) in enumerate(ALGORITHM3_LEAVES):
        leaf = explain_leaf(metree, kind, half_extents, key)
        draw_before(fig.add_subplot(2, 2, 2 * row + 1, projection="3d"), leaf, "a" if row == 0 else "a'")
        draw_after(fig.add_subplot(2, 2, 2 * row + 2, projection="3d"), leaf, "b" if row == 0 else "c")
    fig.suptitle("Algorithm 3 on one 1-irregular prism leaf (cf. Fig. 16), from metree explain leaf: the same\n"
                 "pattern tall (top) takes one point, flat (bottom) two", fontsize=10)
    fig.subplots_adjust(left=0.02, right=0.96, bottom=0.03, top=0.9, wspace=0.08, hspace=0.22)  # tight_layout crowds 3-D axes
    fig.savefig(out / "algorithm3.png")
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--metree", required=True)
    p.add_argument("--out", default=str(SOURCE / "docs" / "figures"))
    p.add_argument("--only", nargs="*", help="figures to make: patterns, oct-me, algorithm3, or device names (default all)")
    p.add_argument("--size", help="a --max-size for the device figures (coarser, for the test)")
    a = p.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    wanted = a.only or ["patterns", "oct-me", "algorithm3", *DEVICES]
    with tempfile.TemporaryDirectory() as work:
        for name in wanted:
            if name == "patterns":
                patterns_figure(a.metree, work, out)
            elif name == "oct-me":
                for device in OCT_ME:
                    oct_me_figure(a.metree, device, work, out)
                    print(f"figures: wrote {out / f'oct-me-{device}.png'}")
                continue
            elif name == "algorithm3":
                algorithm3_figure(a.metree, out)
            elif name in DEVICES:
                device_figure(a.metree, name, work, out, a.size)
            else:
                sys.exit(f"figures: no figure '{name}' (patterns, oct-me, algorithm3, {', '.join(DEVICES)})")
            print(f"figures: wrote {out / name}.png")


if __name__ == "__main__":
    main()
