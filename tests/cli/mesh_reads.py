"""meshio, a real client, reads the directory that `metree mesh` wrote: mesh.msh (4.1 or 2.2, whichever it
is) and mesh.vtu must hold the cell counts per type and per region that summary.json states, the regions'
names, and the point data. Usage: mesh_reads.py DIR [point-data-name ...]. Exit 1 with a message otherwise."""
import json
import sys

import meshio

directory = sys.argv[1]
point_data_names = sys.argv[2:]
summary = json.load(open(f"{directory}/summary.json"))
meshio_type = {"tetrahedron": "tetra", "pyramid": "pyramid", "prism": "wedge", "hexahedron": "hexahedron"}
expected_cells = {meshio_type[t]: n for t, n in summary["counts"]["elements"].items() if t != "total" and n > 0}
region_names = [r["name"] for r in summary["regions"]]
expected_regions = {r: summary["regions"][r]["cells"] for r in range(len(region_names)) if summary["regions"][r]["cells"] > 0}
points = summary["counts"]["points"]


def fail(message):
    print(f"mesh_reads: {directory}: {message}")
    sys.exit(1)


if not expected_cells or points == 0:
    fail(f"summary.json states an empty mesh: {summary['counts']}")
for name in ["mesh.msh", "mesh.vtu"]:
    mesh = meshio.read(f"{directory}/{name}")
    msh = name.endswith(".msh")
    data, offset = ("gmsh:physical", 1) if msh else ("region", 0)
    counts, regions = {}, {}
    for index, block in enumerate(mesh.cells):
        if block.type not in meshio_type.values():
            continue
        counts[block.type] = counts.get(block.type, 0) + len(block.data)
        for r in mesh.cell_data[data][index]:
            regions[int(r) - offset] = regions.get(int(r) - offset, 0) + 1
    if counts != expected_cells:
        fail(f"{name}: cell counts {counts}, summary.json says {expected_cells}")
    if regions != expected_regions:
        fail(f"{name}: cells per region {regions}, summary.json says {expected_regions}")
    if len(mesh.points) != points:
        fail(f"{name}: {len(mesh.points)} points, summary.json says {points}")
    if msh:
        names = {key: int(value[0]) for key, value in mesh.field_data.items() if value[1] == 3}
        if names != {n: r + 1 for r, n in enumerate(region_names)}:
            fail(f"{name}: physical volumes {names}, expected {region_names}")
        surfaces = [key for key, value in mesh.field_data.items() if value[1] == 2]
        if not any(s.startswith("boundary:") for s in surfaces):
            fail(f"{name}: no boundary physical surface among {surfaces}")
        if len(region_names) > 1 and not any(s.startswith("interface:") for s in surfaces):
            fail(f"{name}: no interface physical surface among {surfaces}")
    else:
        raw = bytes(int(b) for b in mesh.field_data["region_names"]).split(b"\0")[:-1]
        if raw != [n.encode() for n in region_names]:
            fail(f"{name}: region_names {raw}, expected {region_names}")
        if sorted(mesh.point_data) != sorted(point_data_names):
            fail(f"{name}: point data {sorted(mesh.point_data)}, expected {sorted(point_data_names)}")
        for key in point_data_names:
            if len(mesh.point_data[key]) != points:
                fail(f"{name}: point data {key} has {len(mesh.point_data[key])} values")
    print(f"mesh_reads: {directory}/{name}: {counts}, regions {regions} as summary.json says")
