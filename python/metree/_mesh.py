"""The result of metree.mesh: the checked mesh, its box data and per-point fields as numpy arrays."""

from ._metree import InputError
from ._report import Report


def _array(data, dtype, columns=None):
    import numpy

    values = numpy.frombuffer(data, dtype=dtype)  # a bytearray: writable, not copied
    return values if columns is None else values.reshape(-1, columns)


class Mesh:
    """A mesh made by metree.mesh (docs/python.md), as `metree mesh` makes it.

    points (N, 3) float64; points_exact() the exact coordinates as "p/q" strings. cells, cell_regions
    and cell_indices are dicts by meshio's cell type names ("tetra", "pyramid", "wedge", "hexahedron"),
    with vertices in meshio's order (Gmsh's). box_volumes and couplings are the box-method data
    (volumes.csv and edges.csv), point_data the fields of mesh.vtu (box_volume, net_doping).
    """

    def __init__(self, handle):
        self._handle = handle
        self.points = _array(handle.points(), "float64", 3)
        self.cells, self.cell_regions, self.cell_indices = {}, {}, {}
        for name, k, vertices, regions, indices in handle.cell_blocks():
            self.cells[name] = _array(vertices, "int64", k)
            self.cell_regions[name] = _array(regions, "int64")
            self.cell_indices[name] = _array(indices, "int64")
        self.region_names = handle.region_names()
        self.point_data = {name: _array(values, "float64") for name, values in handle.point_fields()}
        points, regions, volumes, _ = handle.box_volumes(False)
        #: Each point's Voronoi box per region: arrays "point", "region", "volume" (volumes.csv's rows).
        self.box_volumes = {"point": _array(points, "int64"), "region": _array(regions, "int64"),
                            "volume": _array(volumes, "float64")}
        i, j, regions, couplings, _ = handle.couplings(False)
        #: Each edge's coupling per region: arrays "i", "j", "region", "coupling" (edges.csv's rows).
        self.couplings = {"i": _array(i, "int64"), "j": _array(j, "int64"), "region": _array(regions, "int64"),
                          "coupling": _array(couplings, "float64")}
        #: The counts of summary.json: device, macro_elements, leaves, points, cells, ...
        self.summary = handle.summary()
        self._report = None

    def points_exact(self):
        """[(x, y, z)] as exact strings "p/q", in point order."""
        return self._handle.points_exact()

    def box_volumes_exact(self):
        """The exact box volumes, "p/q", in the order of box_volumes."""
        return self._handle.box_volumes(True)[3]

    def couplings_exact(self):
        """The exact couplings, "p/q", in the order of couplings."""
        return self._handle.couplings(True)[4]

    @property
    def report(self):
        """The checkers' report on the mesh (a metree.Report), or None when the check was skipped."""
        if self._report is None:
            raw = self._handle.report()
            self._report = None if raw is None else Report(raw)
        return self._report

    def to_meshio(self, regions="region"):
        """A meshio.Mesh of the same points and cells, with the point data and the regions as the file
        format to be written wants them:

        - "region": one block per cell type, cell data "region" (metree's numbers), as in mesh.vtu;
        - "gmsh": one block per cell type and region, cell data "gmsh:physical" (region + 1, named by
          field data) and "gmsh:geometrical" (one entity per block), point data "gmsh:dim_tags", as in
          mesh.msh: what meshio's MSH 4.1 writer needs for mixed cells;
        - "medit": one block per cell type, cell data "medit:ref" (region + 1).
        """
        import meshio
        import numpy

        point_data = dict(self.point_data)
        if regions in ("region", "medit"):
            key, shift = ("region", 0) if regions == "region" else ("medit:ref", 1)
            names = list(self.cells)
            return meshio.Mesh(self.points, [(n, self.cells[n]) for n in names], point_data=point_data,
                               cell_data={key: [self.cell_regions[n] + shift for n in names]})
        if regions != "gmsh":
            raise InputError(f"to_meshio: regions must be 'region', 'gmsh' or 'medit', not {regions!r}")
        blocks, physical, entity = [], [], []
        dim_tags = numpy.zeros((len(self.points), 2), dtype=numpy.int64)
        for name, vertices in self.cells.items():
            for region in numpy.unique(self.cell_regions[name]):
                rows = vertices[self.cell_regions[name] == region]
                blocks.append((name, rows))
                physical.append(numpy.full(len(rows), region + 1))
                entity.append(numpy.full(len(rows), len(blocks)))
                free = rows.ravel()[dim_tags[rows.ravel(), 0] == 0]
                dim_tags[free] = (3, len(blocks))
        point_data["gmsh:dim_tags"] = dim_tags
        return meshio.Mesh(self.points, blocks, point_data=point_data,
                           cell_data={"gmsh:physical": physical, "gmsh:geometrical": entity},
                           field_data={name: numpy.array([r + 1, 3]) for r, name in enumerate(self.region_names)})

    def write(self, directory, msh_version="4.1"):
        """Writes the six files of `metree mesh` (mesh.msh, mesh.vtu, points.csv, edges.csv, volumes.csv,
        summary.json) into `directory`, atomically, replacing it when it exists."""
        import os

        self._handle.write(os.fspath(directory), str(msh_version))

    def __repr__(self):
        counts = ", ".join(f"{len(v)} {k}" for k, v in self.cells.items())
        return f"<metree.Mesh of '{self.summary['device']}': {len(self.points)} points, {counts}>"
