"""metree.check on hand-built meshes whose verdicts follow from elementary geometry (worked out in the
comments, not taken from a run), and on bad input, which must raise metree.InputError, never crash."""

import itertools
from fractions import Fraction

import numpy as np
import pytest

import metree

CUBE = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], dtype=float)  # corner i = x + 2y + 4z


def volume_sign(points, tet):
    """The sign of det(b - a, c - a, d - a): positive for a tetrahedron in Gmsh's order
    (mesh.hpp: the reference tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1) has det 1)."""
    a, b, c, d = (np.array(points[i], dtype=object) for i in tet)
    return np.sign(np.linalg.det(np.array([b - a, c - a, d - a], dtype=float)))


def positive(points, tet):
    """The tetrahedron with its last two vertices swapped when it is negative."""
    return list(tet) if volume_sign(points, tet) > 0 else [tet[0], tet[1], tet[3], tet[2]]


# The regular tetrahedron on the even corners of the unit cube, positively ordered:
# det((1,0,1), (1,1,0), (0,1,1)) = 1*(0-1) - 0 + 1*(1-0) ... = 2 > 0.
REGULAR = np.array([[0, 0, 0], [1, 0, 1], [1, 1, 0], [0, 1, 1]], dtype=float)


def test_regular_tetrahedron_is_admissible():
    # Each face is equilateral with side sqrt(2): its diametral sphere has r^2 = 2/3, and the opposite
    # vertex is a height h = sqrt(2) sqrt(2/3) from the face's centre, h^2 = 4/3 > 2/3: outside. The
    # circumcentre (1/2, 1/2, 1/2) is the centroid, inside the cell. Four boundary faces.
    report = metree.check(REGULAR, {"tetra": [[0, 1, 2, 3]]})
    assert report.admissible, report
    assert (report.points, report.cells, report.boundary_faces, report.interface_faces) == (4, 1, 4, 0)
    assert report.violations == 0 and report.findings == []
    assert report.regions[0].volume_exact == "1/3"  # the cube minus four corners of 1/6 each


def test_corner_tetrahedron_violates_theorem_4_and_voronoi():
    # The reference tetrahedron: the slanted face (1,0,0), (0,1,0), (0,0,1) has its diametral sphere
    # centred at (1/3, 1/3, 1/3) with r^2 = 2/3, and the origin at distance^2 1/3 < 2/3 lies inside.
    # The three right-angled faces have r^2 = 1/2 about the hypotenuse's midpoint and the opposite
    # vertex at distance^2 3/2: outside. The circumcentre (1/2, 1/2, 1/2) has x + y + z = 3/2 > 1:
    # outside the cell, the only one of its region.
    report = metree.check(CUBE[[0, 1, 2, 4]], {"tetra": [[0, 1, 2, 3]]})
    assert not report.admissible
    assert report.theorem_4.count == 1 and report.voronoi.count == 1
    assert report.conformity.count == 0 and report.delaunay.count == 0
    assert report.theorem_4[0].kind == "theorem 4 (boundary): point inside diametral sphere"
    assert Fraction(report.theorem_4[0].relative_size) == Fraction(1, 2)  # |1/3 - 2/3| / (2/3)


def kuhn_tetrahedra():
    """The six tetrahedra of the unit cube around its diagonal 0-7, one per order of the axes."""
    tets = []
    for axes in itertools.permutations((1, 2, 4)):
        tets.append(positive(CUBE, [0, axes[0], axes[0] + axes[1], 7]))
    return tets


def five_tetrahedra():
    """The regular tetrahedron on the even corners 0, 3, 5, 6 and the four corner tetrahedra at the odd
    corners 1, 2, 4, 7, each with its three neighbours (the corners that differ in one coordinate)."""
    tets = [positive(CUBE, [0, 3, 5, 6])]
    for odd in (1, 2, 4, 7):
        tets.append(positive(CUBE, [odd, odd ^ 1, odd ^ 2, odd ^ 4]))
    return tets


@pytest.mark.parametrize("tets", [kuhn_tetrahedra(), five_tetrahedra()], ids=["six", "five"])
def test_cube_of_tetrahedra_is_admissible(tets):
    # All eight corners lie on one sphere about (1/2, 1/2, 1/2) and no point is strictly inside it, so
    # every cell is Delaunay (cospherical is allowed). Each square face is cut into two right
    # triangles whose diametral sphere has the face's diagonal as diameter: the face's other corners lie
    # on it, the opposite face's corners at distance^2 1/2 + 1 outside. Every circumcentre is the
    # cube's centre, in a closed cell of the one region. 2 triangles on each of the 6 faces.
    report = metree.check(CUBE, {"tetra": np.array(tets)})
    assert report.admissible, [f.text for f in report.findings]
    assert (report.cells, report.boundary_faces, report.interface_faces) == (len(tets), 12, 0)
    assert report.regions[0].volume_exact == "1"


def test_cube_as_one_hexahedron_and_exact_strings():
    hexahedron = [[0, 1, 3, 2, 4, 5, 7, 6]]  # Gmsh order: the bottom counter-clockwise, then the top
    exact = [[str(Fraction(int(x), 3)) for x in row] for row in CUBE]  # a cube of side 1/3, exactly
    report = metree.check(exact, {"hexahedron": hexahedron})
    assert report.admissible and report.boundary_faces == 6
    assert report.regions[0].volume_exact == "1/27"
    # The cube of side 0.1: from decimal strings exactly 1/1000; from float64, a cube of side the double
    # nearest 0.1, taken exactly, whose volume is that double cubed.
    tenth = [[("0.1" if x else "0") for x in row] for row in CUBE]
    assert metree.check(tenth, {"hexahedron": hexahedron}).regions[0].volume_exact == "1/1000"
    doubles = metree.check(CUBE * 0.1, {"hexahedron": hexahedron})
    assert doubles.admissible and Fraction(doubles.regions[0].volume_exact) == Fraction(0.1) ** 3


def test_inverted_tetrahedron_is_a_conformity_violation():
    swapped = [[0, 2, 1, 3]]  # REGULAR's order with two vertices swapped: negative volume
    report = metree.check(REGULAR, {"tetra": swapped})
    assert not report.admissible
    kinds = [f.kind for f in report.conformity]
    assert "conformity: inverted cell" in kinds


def test_point_inside_a_neighbours_circumsphere():
    # A second tetrahedron on the face of REGULAR opposite the origin (the plane x + y + z = 2), with its
    # apex (3/4, 3/4, 3/4) just beyond that face: at distance^2 3/16 from the circumcentre (1/2, 1/2, 1/2)
    # of the first, whose r^2 is 3/4. Strictly inside: a Delaunay violation of cell 0, relative size
    # |3/16 - 3/4| / (3/4) = 3/4. (The second cell's sphere, through the flat apex, holds the origin too.)
    points = np.vstack([REGULAR, [0.75, 0.75, 0.75]])
    report = metree.check(points, {"tetra": [[0, 1, 2, 3], positive(points, [1, 3, 2, 4])]})
    assert not report.admissible
    inside = [f for f in report.delaunay if f.kind == "delaunay: point inside circumsphere"]
    assert inside[0].text.startswith("tetrahedron 0 ") and "point 4 (3/4, 3/4, 3/4)" in inside[0].text
    assert Fraction(inside[0].relative_size) == Fraction(3, 4)


def test_regions_and_interfaces():
    # The six Kuhn tetrahedra in two regions, the first three against the last three: the faces between
    # the two halves are interface faces, and the region volumes are 1/2 each.
    tets = kuhn_tetrahedra()
    report = metree.check(CUBE, {"tetra": tets}, cell_regions={"tetra": [0, 0, 0, 1, 1, 1]},
                          region_names=["left", "right"])
    assert [r.name for r in report.regions] == ["left", "right"]
    assert [r.volume_exact for r in report.regions] == ["1/2", "1/2"]
    assert report.interface_faces > 0


def test_vtk_order_of_a_wedge():
    # The prism (0,0,0), (1,0,0), (0,1,0) below (0,0,1), (1,0,1), (0,1,1) in Gmsh's order (meshio's);
    # VTK numbers each triangle the other way round, 0 2 1 and 3 5 4.
    points = CUBE[[0, 1, 2, 4, 5, 6]]
    gmsh = [[0, 1, 2, 3, 4, 5]]
    vtk = [[0, 2, 1, 3, 5, 4]]
    assert metree.check(points, {"wedge": gmsh}).admissible
    assert metree.check(points, {"wedge": vtk}, order="vtk").admissible
    assert not metree.check(points, {"wedge": vtk}).admissible  # VTK's order read as meshio's: inverted


@pytest.mark.parametrize("points, cells, message", [
    (REGULAR, {"tetra": [[0, 1, 2, 9]]}, "vertex 9 is not one of the 4 points"),
    (REGULAR, {"tetra": [[0, 1, 2, -1]]}, "vertex -1 is not one of the 4 points"),
    (REGULAR[:, :2], {"tetra": [[0, 1, 2, 3]]}, "points: expected an array of shape (n, 3)"),
    (REGULAR, {"tetra": [[0, 1, 2]]}, "cells['tetra']: expected an array of shape (n, 4)"),
    (REGULAR, {"tetra": [0, 1, 2, 3]}, "cells['tetra']: expected an array of shape (n, 4)"),
    (REGULAR, {"tetra": [[0.0, 1.0, 2.0, 3.0]]}, "cells['tetra']: expected integers"),
    (REGULAR, {"triangle": [[0, 1, 2]]}, "'triangle' is not a cell type metree judges"),
    (np.array([[0, 0, np.nan], [1, 0, 1], [1, 1, 0], [0, 1, 1]]), {"tetra": [[0, 1, 2, 3]]}, "points[0][2] is not finite"),
    ([["0", "0", "0"], ["1", "0", "1"], ["1", "1", "0"], ["0", "1", "x"]], {"tetra": [[0, 1, 2, 3]]}, "points[3][2]"),
])
def test_bad_input_is_an_input_error(points, cells, message):
    with pytest.raises(metree.InputError) as raised:
        metree.check(points, cells)
    assert message in str(raised.value)


def test_bad_regions_and_options():
    with pytest.raises(metree.InputError, match="not a region number"):
        metree.check(REGULAR, {"tetra": [[0, 1, 2, 3]]}, cell_regions={"tetra": [-2]})
    with pytest.raises(metree.InputError, match="1 regions for 2 cells"):
        metree.check(CUBE, {"tetra": kuhn_tetrahedra()[:2]}, cell_regions={"tetra": [0]})
    with pytest.raises(metree.InputError, match="region"):  # region 1 without a name (validate_mesh)
        metree.check(REGULAR, {"tetra": [[0, 1, 2, 3]]}, cell_regions={"tetra": [1]}, region_names=["only"])
    with pytest.raises(metree.InputError, match="tolerance must not be negative"):
        metree.check(REGULAR, {"tetra": [[0, 1, 2, 3]]}, tolerance=-1)
    with pytest.raises(ValueError):  # InputError is a ValueError
        metree.check(REGULAR, {"tetra": [[0, 1, 2, 3]]}, order="gmsh")
