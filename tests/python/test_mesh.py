"""metree.mesh against `metree mesh` on examples/resistor.toml: the same points, cells, regions, box
data and fields as the files the command line writes; to_meshio() round trips; read_device gives the
file's device; bad options and bad files raise metree's exceptions."""

import csv
import json
import subprocess
import sys
from fractions import Fraction

import meshio
import numpy as np
import pytest

import metree
from conftest import RESISTOR, SOURCE


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_counts_are_the_cli_summary(resistor, resistor_cli):
    summary = json.loads((resistor_cli / "summary.json").read_text())
    counts = summary["counts"]
    assert resistor.points.shape == (counts["points"], 3)
    meshio_name = {"tetrahedron": "tetra", "pyramid": "pyramid", "prism": "wedge", "hexahedron": "hexahedron"}
    expected = {meshio_name[t]: n for t, n in counts["elements"].items() if t != "total" and n > 0}
    assert {t: len(c) for t, c in resistor.cells.items()} == expected
    assert len(expected) == 4  # the resistor has every cell type
    assert resistor.region_names == [r["name"] for r in summary["regions"]]
    for r, region in enumerate(summary["regions"]):
        assert sum(int(np.count_nonzero(regions == r)) for regions in resistor.cell_regions.values()) == region["cells"]
    assert resistor.summary["leaves"] == counts["leaves"]
    assert resistor.summary["macro_elements"] == counts["macro_elements"]["total"]
    for key in ("smoothing_loops", "points_before_smoothing", "added_points", "inserted_points", "smoothing_refinements"):
        assert resistor.summary[key] == counts[key], key
    assert counts["points"] == counts["points_before_smoothing"] + counts["added_points"]
    assert resistor.report.admissible and summary["check"]["admissible"]


def test_exact_values_are_the_cli_files(resistor, resistor_cli):
    points = rows(resistor_cli / "points.csv")
    assert resistor.points_exact() == [(p["x_exact"], p["y_exact"], p["z_exact"]) for p in points]
    assert np.array_equal(resistor.points, np.array([[float(p[k]) for k in "xyz"] for p in points]))
    volumes = rows(resistor_cli / "volumes.csv")
    names = resistor.region_names
    assert resistor.box_volumes_exact() == [v["volume_exact"] for v in volumes]
    assert resistor.box_volumes["point"].tolist() == [int(v["i"]) for v in volumes]
    assert [names[r] for r in resistor.box_volumes["region"]] == [v["region"] for v in volumes]
    edges = rows(resistor_cli / "edges.csv")
    assert resistor.couplings_exact() == [e["coupling_exact"] for e in edges]
    assert resistor.couplings["i"].tolist() == [int(e["i"]) for e in edges]
    assert resistor.couplings["j"].tolist() == [int(e["j"]) for e in edges]
    # The boxes fill the bar of 4 x 1 x 1 exactly.
    assert sum(Fraction(v) for v in resistor.box_volumes_exact()) == 4


def test_point_data_and_cells_are_the_cli_vtu(resistor, resistor_cli):
    vtu = meshio.read(resistor_cli / "mesh.vtu")
    assert sorted(resistor.point_data) == sorted(vtu.point_data) == ["box_volume"]
    assert np.array_equal(resistor.point_data["box_volume"], vtu.point_data["box_volume"])
    # mesh.vtu lists the cells in metree's order, which meshio cuts into runs of one type; cell_indices
    # puts the module's blocks back into that order.
    theirs = [(block.type, tuple(row), int(region))
              for block, regions in zip(vtu.cells, vtu.cell_data["region"]) for row, region in zip(block.data, regions)]
    ours = [None] * len(theirs)
    for name, indices in resistor.cell_indices.items():
        for row, index in enumerate(indices):
            ours[index] = (name, tuple(resistor.cells[name][row]), int(resistor.cell_regions[name][row]))
    assert ours == theirs


def test_write_gives_the_cli_files(resistor, resistor_cli, tmp_path):
    resistor.write(tmp_path / "out")
    for name in ["mesh.msh", "mesh.vtu", "points.csv", "edges.csv", "volumes.csv", "summary.json"]:
        assert (tmp_path / "out" / name).read_bytes() == (resistor_cli / name).read_bytes(), name


@pytest.mark.parametrize("regions, name, options", [
    ("region", "rt.vtu", {"binary": False}),
    ("gmsh", "rt.msh", {"file_format": "gmsh22", "binary": False}),
])
def test_to_meshio_round_trip(resistor, tmp_path, regions, name, options):
    meshio.write(tmp_path / name, resistor.to_meshio(regions), **options)
    report = metree.check_file(tmp_path / name)
    assert report.admissible, report
    assert report.points == len(resistor.points)
    assert [r.cells for r in report.regions] == [r.cells for r in resistor.report.regions]


def test_options():
    tets = metree.mesh(RESISTOR, tets_only=True, max_size="1/2", threads=1, check=True)
    assert list(tets.cells) == ["tetra"] and tets.report.admissible
    coarse = metree.mesh(RESISTOR, max_size=(1, "1", 2.0), min_size=0.5, check=False)
    assert coarse.report is None and len(coarse.points) < len(tets.points)
    octree = metree.mesh(SOURCE / "examples" / "pyramid.toml", isotropic=True, balance="algorithm2")
    assert octree.summary["isotropic"] and octree.summary["balance"] == "algorithm2"


def test_bad_options_and_files(tmp_path):
    with pytest.raises(metree.InputError, match="max_size must be positive"):
        metree.mesh(RESISTOR, max_size=-1)
    with pytest.raises(metree.InputError, match="one length or three"):
        metree.mesh(RESISTOR, max_size=(1, 1))
    with pytest.raises(metree.InputError, match="balance must be"):
        metree.mesh(RESISTOR, balance="fast")
    with pytest.raises(metree.LimitError, match="max_points|points"):
        metree.mesh(RESISTOR, max_points=20)
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "bad"\n[[region]]\nname = "a"\nmaterial = "Silicon"\nbox = { min = [0, 0, 0], max = [0, 1, 1] }\n')
    with pytest.raises(metree.InputError) as raised:
        metree.mesh(bad)
    assert "bad.toml:" in str(raised.value) and "error[E0" in str(raised.value)
    with pytest.raises(metree.InputError, match="E0110"):
        metree.read_device(tmp_path / "missing.toml")


def test_read_device():
    device = metree.read_device(RESISTOR)
    assert device["name"] == "resistor"
    left, right = device["regions"]
    assert (left["name"], left["material"], left["shape"]["kind"]) == ("bar_left", "Silicon", "box")
    assert right["shape"]["min_exact"] == ("2", "0", "0") and right["shape"]["max"] == (4.0, 1.0, 1.0)
    assert len(right["vertices_exact"]) == 8 and ("4", "1", "1") in right["vertices_exact"]
    assert len(right["faces"]) == 6
    assert [c["name"] for c in device["contacts"]] == ["anode", "cathode"]
    refinement = device["refinement"]
    assert refinement["max_size"]["lengths_exact"] == ["1/2"] * 3
    assert refinement["boxes"][0]["max_size"]["lengths_exact"] == ["1/8"] * 3
    assert refinement["boxes"][0]["min_exact"] == ("3/2", "0", "1/2")
    assert device["doping"] == []
    mosfet = metree.read_device(SOURCE / "examples" / "mosfet.toml")
    assert mosfet["doping"] and {d["type"] for d in mosfet["doping"]} <= {"donor", "acceptor"}


def test_import_needs_no_numpy(resistor_cli):
    """check_file and read_device work where numpy is missing (pyenv's python3 here, say)."""
    code = ("import sys; sys.modules['numpy'] = None; import metree; "
            f"print(metree.check_file({str(resistor_cli / 'mesh.vtu')!r}).admissible)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.stdout == "True\n", done.stderr
