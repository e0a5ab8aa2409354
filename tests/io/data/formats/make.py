"""Writes the sample mesh (testing/include/metree/testing/sample_mesh.hpp: every cell type, three regions,
integer coordinates) in every variant of every format metree reads, each file written by a real tool:
Gmsh (MSH 4.1 and 2.2, ASCII and binary, partitioned, Medit, legacy VTK 2.0), meshio (MSH, VTU, VTK 5.1,
Medit) and VTK 9 (XML in every encoding, either byte order and header type; legacy 4.2 and 5.1).

    python3 make.py SAMPLES OUT [--tools gmsh,meshio,vtk]

SAMPLES is the directory metree_io_write_samples writes (mesh-4.1.msh, mesh.vtu). The files in this
directory were made with Gmsh 4.8.4, meshio 5.0.0 and VTK 9.1.0 (Debian 12); tests/io/formats_test.cpp
reads each and compares it with the sample. CTest runs the gmsh and meshio part afresh
(io.clients.formats), VTK is not a dependency of the build, so its files are kept here.
"""
import argparse
import os
import subprocess
import sys

parser = argparse.ArgumentParser()
parser.add_argument("samples")
parser.add_argument("out")
parser.add_argument("--tools", default="gmsh,meshio,vtk")
args = parser.parse_args()
tools = args.tools.split(",")
os.makedirs(args.out, exist_ok=True)
msh = os.path.join(args.samples, "mesh-4.1.msh")
vtu = os.path.join(args.samples, "mesh.vtu")


def out(name):
    return os.path.join(args.out, name)


if "gmsh" in tools:
    for name, switches in [("gmsh-4.1-binary.msh", ["-format", "msh41", "-bin"]), ("gmsh-2.2-ascii.msh", ["-format", "msh22"]),
                           ("gmsh-2.2-binary.msh", ["-format", "msh22", "-bin"]), ("gmsh.mesh", ["-format", "mesh"]),
                           ("gmsh-2.0.vtk", ["-format", "vtk"])]:
        subprocess.run(["gmsh", msh, "-save", "-o", out(name), "-v", "0"] + switches, check=True)
    # gmsh -part does not partition a mesh read from a file; a script's PartitionMesh does.
    for name, binary in [("gmsh-4.1-partitioned.msh", 0), ("gmsh-4.1-partitioned-binary.msh", 1)]:
        script = out("partition.geo")
        with open(script, "w") as f:
            f.write(f'Merge "{os.path.abspath(msh)}";\nMesh.MshFileVersion = 4.1;\nMesh.Binary = {binary};\nPartitionMesh 2;\n'
                    f'Save "{os.path.abspath(out(name))}";\n')
        # Gmsh reports "No mesh elements were found" (of the discrete model's geometry) and exits 1,
        # but writes the partitioned mesh.
        subprocess.run(["gmsh", script, "-0", "-v", "0"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.remove(script)
        if os.path.exists(script + "_unrolled"):
            os.remove(script + "_unrolled")
        if not os.path.exists(out(name)):
            sys.exit(f"make.py: gmsh did not write {name}")

if "meshio" in tools:
    import meshio

    mesh = meshio.read(msh)
    volume = {"tetra", "hexahedron", "wedge", "pyramid"}
    # meshio keeps the lower-dimensional cells of the MSH file; the region is gmsh:physical - 1.
    cells = [(block.type, block.data) for block in mesh.cells if block.type in volume]
    physical = [data for block, data in zip(mesh.cells, mesh.cell_data["gmsh:physical"]) if block.type in volume]
    regions = meshio.Mesh(mesh.points, cells, cell_data={"region": [p - 1 for p in physical]})
    meshio.write(out("meshio-4.1-binary.msh"), mesh, file_format="gmsh", binary=True)
    meshio.write(out("meshio-2.2-binary.msh"), mesh, file_format="gmsh22", binary=True)
    meshio.write(out("meshio-2.2-ascii.msh"), mesh, file_format="gmsh22", binary=False)
    meshio.write(out("meshio-ascii.vtu"), regions, binary=False)
    meshio.write(out("meshio-base64.vtu"), regions, binary=True, compression=None)
    meshio.write(out("meshio-zlib.vtu"), regions)  # meshio's default: base64, zlib
    meshio.write(out("meshio-ascii.vtk"), regions, binary=False)
    meshio.write(out("meshio-binary.vtk"), regions, binary=True)
    # meshio's own wedge order is Gmsh's (it converts only for VTK), and so is its Medit output.
    meshio.write(out("meshio.mesh"), meshio.Mesh(mesh.points, cells, cell_data={"medit:ref": physical}))

if "vtk" in tools:
    import vtk

    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(vtu)
    reader.Update()
    grid = reader.GetOutput()
    for name, mode, compressor, header, order in [
        ("vtk-ascii.vtu", "ascii", None, 32, "little"), ("vtk-base64.vtu", "binary", None, 32, "little"),
        ("vtk-base64-zlib-uint64.vtu", "binary", "zlib", 64, "little"), ("vtk-appended-raw.vtu", "raw", None, 32, "little"),
        ("vtk-appended-raw-zlib.vtu", "raw", "zlib", 32, "little"), ("vtk-appended-raw-uint64.vtu", "raw", None, 64, "little"),
        ("vtk-appended-base64.vtu", "base64", None, 32, "little"), ("vtk-appended-base64-zlib-uint64.vtu", "base64", "zlib", 64, "little"),
        ("vtk-appended-raw-big-endian.vtu", "raw", None, 32, "big"), ("vtk-base64-zlib-big-endian-uint64.vtu", "binary", "zlib", 64, "big")]:
        writer = vtk.vtkXMLUnstructuredGridWriter()
        writer.SetInputData(grid)
        writer.SetFileName(out(name))
        if mode == "ascii":
            writer.SetDataModeToAscii()
        elif mode == "binary":
            writer.SetDataModeToBinary()
        else:
            writer.SetDataModeToAppended()
            writer.SetEncodeAppendedData(mode == "base64")
        if compressor:
            writer.SetCompressorTypeToZLib()
            writer.SetBlockSize(64)  # several blocks, the last one partial
        else:
            writer.SetCompressorTypeToNone()
        writer.SetHeaderTypeToUInt64() if header == 64 else writer.SetHeaderTypeToUInt32()
        writer.SetByteOrderToBigEndian() if order == "big" else writer.SetByteOrderToLittleEndian()
        if not writer.Write():
            sys.exit(f"make.py: VTK failed to write {name}")
    for name, binary, version in [("vtk-5.1-ascii.vtk", False, 51), ("vtk-5.1-binary.vtk", True, 51), ("vtk-4.2-ascii.vtk", False, 42),
                                  ("vtk-4.2-binary.vtk", True, 42)]:
        writer = vtk.vtkUnstructuredGridWriter()
        writer.SetInputData(grid)
        writer.SetFileName(out(name))
        writer.SetFileVersion(version)
        writer.SetFileTypeToBinary() if binary else writer.SetFileTypeToASCII()
        if not writer.Write():
            sys.exit(f"make.py: VTK failed to write {name}")
print(f"make.py: wrote {len(os.listdir(args.out))} files into {args.out}")
