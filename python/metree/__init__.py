"""metree: exact checks of meshes for the box method, and the mixed element tree mesher (docs/python.md).

    import metree
    report = metree.check_file("mesh.vtu")   # the verdict of `metree check mesh.vtu`
    print(report.admissible, report.delaunay.count, report.to_json())

metree.check(points, cells) judges numpy arrays or a meshio.Mesh; metree.mesh(device_file) runs the
mesher and returns numpy arrays and to_meshio(); metree.read_device(device_file) gives the validated
device. Every decision is exact on the C++ side: a float64 coordinate is taken as the exact rational it
is, decimal and "p/q" strings as the exact numbers they write; results are doubles, exact "p/q" strings
on request. Errors: InputError (bad input, a ValueError), LimitError, IoError (an OSError), InternalError.
numpy is needed for arrays only and meshio for meshio meshes only: importing metree needs neither.
"""

import os

from . import _metree
from ._mesh import Mesh
from ._metree import Error, InputError, InternalError, IoError, LimitError
from ._report import Finding, Region_summary, Report, Violations

__version__ = _metree.version
__all__ = ["check", "check_file", "mesh", "read_device", "Report", "Finding", "Violations", "Region_summary", "Mesh",
           "Error", "InputError", "LimitError", "IoError", "InternalError"]

#: meshio's names of the cell types metree judges, with their vertex counts.
CELL_TYPES = dict(_metree.cell_types)
# meshio's blocks below three dimensions, skipped as metree's MSH reader skips Gmsh's lower elements.
_LOWER_DIMENSIONAL = ("vertex", "line", "triangle", "quad", "polygon")


def _exact_text(value, what):
    """A number of an option as the exact text the C++ side parses: str(x), so 0.1 is 1/10, as in a
    device file; a string ("1/3", "0.1") as it is."""
    if isinstance(value, bool):
        raise InputError(f"{what}: expected a number, not {value!r}")
    return value if isinstance(value, str) else str(value)


def _optional_text(value, what):
    return None if value is None else _exact_text(value, what)


def _lengths(value, what):
    if value is None:
        return None
    if isinstance(value, str):
        return [part.strip() for part in value.split(",")]
    if isinstance(value, (list, tuple)):
        return [_exact_text(v, what) for v in value]
    return [_exact_text(value, what)]


def _path(value):
    return None if value is None else os.fspath(value)


def check_file(path, tolerance=None, edges=None, volumes=None, threads=0, reference=False):
    """The verdict of `metree check PATH` (docs/cli.md) as a Report: any mesh file metree reads (.msh,
    .vtu, TetGen .node/.ele; a points.csv beside it gives the exact coordinates), with edges.csv and
    volumes.csv to judge when given. tolerance: sphere violations of exact relative size at most this are
    round-off (a number or "p/q"). threads: of the checkers, 0 one per core. reference: the all-rational
    reference checkers."""
    return Report(_metree.check_file(os.fspath(path), _optional_text(tolerance, "tolerance"), _path(edges),
                                     _path(volumes), threads, reference))


def _is_meshio_mesh(value):
    return hasattr(value, "points") and hasattr(value, "cells") and hasattr(value, "cell_data")


def _block_list(cells):
    """[(type, vertices)] from a dict {type: array}, pairs, or meshio CellBlocks."""
    if isinstance(cells, dict):
        return list(cells.items())
    return [(c.type, c.data) if hasattr(c, "type") else tuple(c) for c in cells]


def _int_array(values, what):
    import numpy

    array = numpy.asarray(values)
    if array.size == 0:
        array = array.astype(numpy.int64)
    if array.dtype.kind not in "iu":
        raise InputError(f"{what}: expected integers, not an array of {array.dtype}")
    return numpy.ascontiguousarray(array, dtype=numpy.int64)


def _string_array(values):
    """A VTK String array as meshio reads it: its bytes, each string ended by a NUL."""
    import numpy

    values = numpy.asarray(values)
    if values.dtype == numpy.uint8:
        return [part.decode() for part in bytes(values).split(b"\0")[:-1]]
    return [str(v) for v in values]


def _meshio_regions(mesh, blocks):
    """Regions and their names the way metree's readers take them from the file meshio read: cell data
    "region" (a .vtu of metree's, names from field data "region_names"), else the Gmsh physical tags or
    Medit references, numbered in increasing order and named by the field data ("region <tag>" when
    unnamed)."""
    for key in ("region", "gmsh:physical", "medit:ref"):
        if key in mesh.cell_data:
            data = [d for d, keep in zip(mesh.cell_data[key], blocks) if keep]
            break
    else:
        return None, []
    if key == "region":
        return data, _string_array(mesh.field_data.get("region_names", []))
    import numpy

    tags = sorted(set(numpy.concatenate([numpy.asarray(d).ravel() for d in data]).tolist())) if data else []
    number = {tag: i for i, tag in enumerate(tags)}
    named = {int(v[0]): name for name, v in mesh.field_data.items() if len(v) >= 2 and int(v[1]) == 3}
    regions = [numpy.array([number[t] for t in numpy.asarray(d).ravel().tolist()], dtype=numpy.int64) for d in data]
    return regions, [named.get(tag, f"region {tag}") for tag in tags]


def check(points, cells=None, *, cell_regions=None, region_names=None, tolerance=None, edges=None, volumes=None,
          threads=0, reference=False, order="meshio", name="<arrays>"):
    """The verdict of metree's exact checkers on a mesh in memory, as a Report (as check_file's).

    points: an (N, 3) array of float64, each taken as the exact rational it is, or N rows of three
    exact strings ("0.1" is 1/10, "1/3"). cells: {meshio type: (M, k) integer array} (or pairs, or
    meshio CellBlocks), types "tetra", "pyramid", "wedge", "hexahedron", vertices in meshio's order
    (Gmsh's), or VTK's with order="vtk" (VTK's wedge turns the other way). Cells are numbered in the
    reports block after block. cell_regions: region numbers per cell, in the same form as cells;
    region_names: their names. Or check(meshio_mesh): its points, its 3-D cells, its regions from cell
    data "region", "gmsh:physical" or "medit:ref". tolerance, edges, volumes, threads, reference: as
    for check_file.
    """
    if cells is None and _is_meshio_mesh(points):
        mesh = points
        keep = [not c.type.startswith(_LOWER_DIMENSIONAL) for c in mesh.cells]
        blocks = [(c.type, c.data) for c, k in zip(mesh.cells, keep) if k]
        regions, names = _meshio_regions(mesh, keep)
        if cell_regions is None:
            cell_regions = regions
        if region_names is None:
            region_names = names
        points = mesh.points
    elif cells is None:
        raise InputError("check: give points and cells, or a meshio.Mesh")
    else:
        blocks = _block_list(cells)
    if order not in ("meshio", "vtk"):
        raise InputError(f"order must be 'meshio' or 'vtk', not {order!r}")
    if isinstance(cell_regions, dict):
        cell_regions = [cell_regions.get(t) for t, _ in blocks]
    if cell_regions is not None and len(cell_regions) != len(blocks):
        raise InputError(f"cell_regions: {len(cell_regions)} arrays for {len(blocks)} cell blocks")
    rows = []
    for index, (cell_type, vertices) in enumerate(blocks):
        regions = None if cell_regions is None or cell_regions[index] is None else cell_regions[index]
        rows.append((str(cell_type), _int_array(vertices, f"cells['{cell_type}']"),
                     None if regions is None else _int_array(regions, f"cell_regions['{cell_type}']").ravel(),
                     order == "vtk"))
    exact = None
    if isinstance(points, (list, tuple)) and points and isinstance(points[0], (list, tuple)) \
            and points[0] and isinstance(points[0][0], str):
        exact, points = [list(map(str, row)) for row in points], None
    else:
        import numpy

        points = numpy.ascontiguousarray(points, dtype=numpy.float64)
        if points.ndim != 2 or points.shape[1] != 3:
            raise InputError(f"points: expected an array of shape (n, 3), not {points.shape}")
    return Report(_metree.check_arrays(points, exact, rows, [str(n) for n in region_names or []],
                                       _optional_text(tolerance, "tolerance"), _path(edges), _path(volumes), threads,
                                       reference, name))


def mesh(device_file, *, max_size=None, min_size=None, max_depth=None, max_points=None, max_asinh_difference=None,
         isotropic=False, balance="synchronous", max_smoothing_loops=None, max_grid_lines=None, check=None, threads=0,
         tets_only=False):
    """Runs the mesher on a device file (.toml or TetGen .poly) as `metree mesh` does (docs/cli.md):
    fit, refine, balance, Algorithm 3, tessellation, the exact checks, the box data. Returns a
    metree.Mesh. The options are `metree mesh`'s: max_size and min_size one length or three (hx, hy, hz);
    lengths and max_asinh_difference as numbers (str(x) is read exactly: 0.1 is 1/10) or strings
    ("1/3"); check None (automatic), True or False; threads 0 (one per core). A mesh that fails the
    checkers is InternalError, as the command line's exit status 6."""
    handle = _metree.mesh(
        os.fspath(device_file), _lengths(max_size, "max_size"), _lengths(min_size, "min_size"), max_depth, max_points,
        _optional_text(max_asinh_difference, "max_asinh_difference"), isotropic, balance, max_smoothing_loops,
        max_grid_lines, check, threads, tets_only)
    return Mesh(handle)


def read_device(device_file, max_grid_lines=2048):
    """The device file (.toml or .poly) read and validated as `metree fit` reads it, as a dict: name,
    file, sha256, regions (name, material, shape as written, and the boundary polyhedron: vertices,
    vertices_exact, faces outward), contacts, refinement ([refinement] and its boxes, interfaces and
    fields) and doping ([[doping]] profiles). Every number x comes as its nearest double under its key
    and as its exact text under key + "_exact"."""
    return _metree.read_device(os.fspath(device_file), max_grid_lines)
