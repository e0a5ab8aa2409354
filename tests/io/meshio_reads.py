"""meshio, a real client, reads the sample mesh that metree wrote (testing/include/metree/testing/sample_mesh.hpp): the cell
counts by type and the regions must be what metree wrote. Exit status 1 with a message otherwise."""
import sys

import meshio

directory = sys.argv[1]
expected_cells = {"hexahedron": 1, "pyramid": 3, "wedge": 2, "tetra": 6}
# Regions per cell type, in cell order: silicon 1, oxide 2, nitride 3 (MSH physical tags); 0, 1, 2 in VTU.
expected_regions = {"hexahedron": [0], "pyramid": [1, 1, 1], "wedge": [1, 1], "tetra": [2] * 6}


def fail(message):
    print(f"meshio_reads: {message}")
    sys.exit(1)


def volume_blocks(mesh):
    return [(block.type, index) for index, block in enumerate(mesh.cells) if block.type in expected_cells]


connectivity = {}
for name in ["mesh-4.1.msh", "mesh-2.2.msh", "mesh.vtu"]:
    mesh = meshio.read(f"{directory}/{name}")
    # meshio turns VTK's wedge into Gmsh's prism order: every file must give the same vertex lists.
    connectivity[name] = {block.type: block.data.tolist() for block in mesh.cells if block.type in expected_cells}
    if connectivity[name] != connectivity["mesh-4.1.msh"]:
        fail(f"{name}: cells {connectivity[name]} differ from mesh-4.1.msh's {connectivity['mesh-4.1.msh']}")
    counts = {}
    regions = {}
    data = "gmsh:physical" if name.endswith(".msh") else "region"
    offset = 1 if name.endswith(".msh") else 0
    for cell_type, index in volume_blocks(mesh):
        counts[cell_type] = counts.get(cell_type, 0) + len(mesh.cells[index].data)
        regions.setdefault(cell_type, []).extend(int(r) - offset for r in mesh.cell_data[data][index])
    if counts != expected_cells:
        fail(f"{name}: cell counts {counts}, expected {expected_cells}")
    if regions != expected_regions:
        fail(f"{name}: regions {regions}, expected {expected_regions}")
    if len(mesh.points) != 24:
        fail(f"{name}: {len(mesh.points)} points, expected 24")
    if name.endswith(".msh"):
        names = {key: value[0] for key, value in mesh.field_data.items() if value[1] == 3}
        if names != {"silicon": 1, "oxide": 2, "nitride": 3}:
            fail(f"{name}: physical volumes {names}")
        surfaces = sorted(key for key, value in mesh.field_data.items() if value[1] == 2)
        if "interface:silicon:oxide" not in surfaces or "boundary:nitride" not in surfaces:
            fail(f"{name}: physical surfaces {surfaces}")
    else:
        raw = bytes(int(b) for b in mesh.field_data["region_names"]).split(b"\0")[:-1]
        if raw != [b"silicon", b"oxide", b"nitride"]:
            fail(f"{name}: region_names {raw}")
        if "box_volume" not in mesh.point_data:
            fail(f"{name}: no point data box_volume")
    print(f"meshio_reads: {name}: {counts}, regions as written")
