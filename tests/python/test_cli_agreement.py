"""metree.check_file and `metree check` agree on every file: the same JSON, the same verdict, or the same
error. The meshes are examples/resistor.toml's (mixed cells, two regions) as it is, with one interior
point moved (not Delaunay) and with one tetrahedron turned inside out (not conforming), each written by
meshio in every format meshio writes that metree may read. READABLE_FORMATS are those metree reads: there
the unbroken mesh must be admissible and each broken one not; elsewhere both must refuse the file with one
error code."""

import copy
from fractions import Fraction

import meshio
import numpy as np
import pytest

import metree
from conftest import SOURCE, cli_check, error_code

# id: (file name, to_meshio's regions, meshio.write's keywords)
FORMATS = {
    "msh22-ascii": ("m.msh", "gmsh", {"file_format": "gmsh22", "binary": False}),
    "msh22-binary": ("m.msh", "gmsh", {"file_format": "gmsh22", "binary": True}),
    "msh41-ascii": ("m.msh", "gmsh", {"file_format": "gmsh", "binary": False}),
    "msh41-binary": ("m.msh", "gmsh", {"file_format": "gmsh", "binary": True}),
    "vtu-ascii": ("m.vtu", "region", {"binary": False}),
    "vtu-binary": ("m.vtu", "region", {"binary": True, "compression": None}),
    "vtu-zlib": ("m.vtu", "region", {"binary": True, "compression": "zlib"}),
    "vtu-lzma": ("m.vtu", "region", {"binary": True, "compression": "lzma"}),
    "vtk-ascii": ("m.vtk", "region", {"binary": False}),
    "vtk-binary": ("m.vtk", "region", {"binary": True}),
    "medit": ("m.mesh", "medit", {}),
}
# All but LZMA-compressed VTU, which metree refuses (E1005, docs/formats.md).
READABLE_FORMATS = [f for f in FORMATS if f != "vtu-lzma"]


def interior_point(mesh):
    low, high = mesh.points.min(axis=0), mesh.points.max(axis=0)
    inside = np.all((mesh.points > low) & (mesh.points < high), axis=1)
    return int(np.flatnonzero(inside)[0])


def variant(mesh, kind):
    """The mesh, or a broken copy of it."""
    if kind == "admissible":
        return mesh
    broken = copy.copy(mesh)
    if kind == "moved-point":  # by 1/64 along x: exact in every format; its cells lose their spheres
        broken.points = mesh.points.copy()
        broken.points[interior_point(mesh), 0] += 1 / 64
    else:  # "flipped-tetrahedron": two vertices of the first tetrahedron swapped
        broken.cells = dict(mesh.cells)
        broken.cells["tetra"] = mesh.cells["tetra"].copy()
        broken.cells["tetra"][0, [1, 2]] = broken.cells["tetra"][0, [2, 1]]
    return broken


@pytest.fixture(scope="module", params=["admissible", "moved-point", "flipped-tetrahedron"])
def mesh_variant(request, resistor):
    return request.param, variant(resistor, request.param)


@pytest.mark.parametrize("format_id", FORMATS)
def test_module_and_cli_agree(format_id, mesh_variant, tmp_path):
    kind, mesh = mesh_variant
    name, regions, options = FORMATS[format_id]
    path = tmp_path / name
    meshio.write(path, mesh.to_meshio(regions), **options)

    status, cli_json, out, err = cli_check(path)
    if status == 3:
        with pytest.raises(metree.InputError) as raised:
            metree.check_file(path)
        assert str(raised.value) == err.strip()
        assert error_code(str(raised.value)) is not None
        assert format_id not in READABLE_FORMATS, err
        return
    assert status in (0, 1), err
    report = metree.check_file(path)
    assert report.to_json() == out.rstrip("\n")
    assert report.admissible == (status == 0) == cli_json["admissible"]
    if format_id in READABLE_FORMATS:
        assert report.admissible == (kind == "admissible"), report
    if kind == "moved-point":
        assert report.delaunay.count > 0
    if kind == "flipped-tetrahedron":
        assert "conformity: inverted cell" in [f.kind for f in report.conformity]


@pytest.mark.parametrize("format_id", FORMATS)
def test_check_of_meshio_mesh(format_id, mesh_variant, tmp_path):
    """metree.check(meshio.read(file)): the module's own reading of what meshio read, whatever metree
    reads; the coordinates are dyadic, so the file's decimals are the doubles exactly."""
    kind, mesh = mesh_variant
    name, regions, options = FORMATS[format_id]
    path = tmp_path / name
    meshio.write(path, mesh.to_meshio(regions), **options)
    report = metree.check(meshio.read(path))
    assert report.admissible == (kind == "admissible"), report
    assert report.points == len(mesh.points)
    assert report.cells == sum(len(c) for c in mesh.cells.values())
    assert len(report.regions) == 2 and report.interface_faces > 0
    if format_id in READABLE_FORMATS:
        assert report.checker_violations == metree.check_file(path).checker_violations


def test_check_of_metree_vtu_read_by_meshio(resistor_cli):
    """metree's own mesh.vtu read by meshio: regions and their names (field data region_names) as the
    VTU reader takes them, and dyadic coordinates, so the very JSON of `metree check`."""
    path = resistor_cli / "mesh.vtu"
    report = metree.check(meshio.read(path), name=str(path))
    assert [r.name for r in report.regions] == ["bar_left", "bar_right"]
    assert report.to_json() == metree.check_file(path).to_json()


def test_options_agree(resistor_cli):
    """--tolerance, --edges, --volumes, --threads and --reference give the same JSON both ways."""
    mesh = resistor_cli / "mesh.msh"
    edges, volumes = resistor_cli / "edges.csv", resistor_cli / "volumes.csv"
    status, _, out, err = cli_check(mesh, "--tolerance", "1/1000", "--edges", edges, "--volumes", volumes,
                                    "--threads", "2", "--reference")
    assert status == 0, err
    report = metree.check_file(mesh, tolerance="1/1000", edges=edges, volumes=volumes, threads=2, reference=True)
    assert report.to_json() == out.rstrip("\n")
    assert report.box_data_compared and report.tolerance == "1/1000"
    assert all(r.largest_volume_difference is None for r in report.regions)


def test_box_data_differences_agree(resistor_cli, tmp_path):
    """A volumes.csv with its first row's volume doubled: not admissible, the difference found both ways."""
    lines = (resistor_cli / "volumes.csv").read_text().splitlines()
    i, region, volume, exact = lines[1].split(",")
    lines[1] = ",".join([i, region, repr(2 * float(volume)), str(2 * Fraction(exact))])
    volumes = tmp_path / "volumes.csv"
    volumes.write_text("\n".join(lines) + "\n")
    status, _, out, err = cli_check(resistor_cli / "mesh.msh", "--volumes", volumes)
    assert status == 1, err
    report = metree.check_file(resistor_cli / "mesh.msh", volumes=volumes)
    assert report.to_json() == out.rstrip("\n")
    assert not report.admissible
    kinds = {f.kind for f in report.box_data}
    assert "box data: box volume differs from the mesh's own" in kinds
    assert report.regions[int(region == "bar_right")].largest_volume_difference == "1"


def test_errors_agree(tmp_path):
    """A missing file is an IoError (exit 5), a foreign extension an InputError with the CLI's message."""
    status, _, _, err = cli_check(tmp_path / "none.vtu")
    assert status == 5
    with pytest.raises(metree.IoError) as raised:
        metree.check_file(tmp_path / "none.vtu")
    assert isinstance(raised.value, OSError) and str(raised.value) in err
    (tmp_path / "m.stl").write_text("solid\n")
    status, _, _, err = cli_check(tmp_path / "m.stl")
    assert status == 3
    with pytest.raises(metree.InputError) as raised:
        metree.check_file(tmp_path / "m.stl")
    assert str(raised.value) == err.strip() and error_code(err) == "E1001"


KEPT = sorted((SOURCE / "tests" / "io" / "data" / "formats").glob("*.*[!y]")) + sorted((SOURCE / "tests" / "io" / "data" / "bad").glob("E*"))


@pytest.mark.parametrize("path", KEPT, ids=lambda p: p.name)
def test_kept_files_agree(path):
    """Every variant kept in tests/io/data/formats/ (the sample written by Gmsh, meshio and VTK) and every
    broken file of tests/io/data/bad/: the same JSON both ways (admissible), or the same error, whose code
    is the one the broken file is named after."""
    status, cli_json, out, err = cli_check(path)
    if path.parent.name == "bad":
        assert status == 3, out
        with pytest.raises(metree.InputError) as raised:
            metree.check_file(path)
        assert str(raised.value) == err.strip()
        assert error_code(err) == path.name[:5]
        return
    assert status == 0, err
    report = metree.check_file(path)
    assert report.admissible and cli_json["admissible"]
    assert report.to_json() == out.rstrip("\n")
