"""The catalogue of broken binary and compressed mesh files: each is a good file of ../formats/ (written by
Gmsh, meshio or VTK) with one thing broken, named CODE-what.ext after the error metree must refuse it with
(docs/formats.md). tests/io/CMakeLists.txt runs `metree check` on every file here and wants exit status 3,
the code, and the place (file:line or file:offset N).

    python3 make.py        # rewrites the files beside this script from ../formats/

meshio (Debian's python3-meshio) writes the LZMA-compressed file; everything else is byte surgery.
"""
import base64
import os
import re
import struct
import zlib

here = os.path.dirname(os.path.abspath(__file__))
formats = os.path.join(here, "..", "formats")


def read(name):
    with open(os.path.join(formats, name), "rb") as f:
        return f.read()


def write(name, data):
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)


def replace_once(data, old, new):
    assert data.count(old) >= 1, old
    return data.replace(old, new, 1)


# --- MSH 4.1 binary: the layout of $Nodes and $Elements (int 4 bytes, size_t 8, little-endian) ---------
msh = read("gmsh-4.1-binary.msh")
nodes = msh.index(b"$Nodes\n") + len(b"$Nodes\n")
elements = msh.index(b"$Elements\n") + len(b"$Elements\n")


def first_coordinate(data, start):
    """Offset of the first node coordinate in a 4.1 binary $Nodes section starting at `start`."""
    blocks, count, _, _ = struct.unpack_from("<4Q", data, start)
    at = start + 32
    while True:
        dim, tag, parametric, n = struct.unpack_from("<iiiQ", data, at)
        at += 20
        if n:
            return at + 8 * n
        at += 0


def first_volume_node(data, start):
    """Offset of the first node tag of the first volume element in a 4.1 binary $Elements section."""
    blocks, count, _, _ = struct.unpack_from("<4Q", data, start)
    at = start + 32
    for _ in range(blocks):
        dim, tag, kind, n = struct.unpack_from("<iiiQ", data, at)
        at += 20
        nodes_per = {2: 3, 3: 4, 4: 4, 5: 8, 6: 6, 7: 5, 15: 1, 1: 2}[kind]
        if dim == 3:
            return at + 8
        at += n * 8 * (1 + nodes_per)
    raise AssertionError("no volume element")


write("E1041-msh41-binary-nodes-cut.msh", msh[:nodes + 60])
write("E1041-msh22-binary-elements-cut.msh", read("gmsh-2.2-binary.msh")[:read("gmsh-2.2-binary.msh").index(b"$Elements\n") + 40])
at = first_coordinate(msh, nodes)
write("E1045-msh41-binary-nan.msh", msh[:at] + struct.pack("<d", float("nan")) + msh[at + 8:])
at = first_volume_node(msh, elements)
write("E1006-msh41-binary-node-out-of-range.msh", msh[:at] + struct.pack("<Q", 999) + msh[at + 8:])
write("E1005-msh41-binary-byte-order.msh", replace_once(msh, struct.pack("<i", 1) + b"\n$EndMeshFormat", struct.pack("<i", 2) + b"\n$EndMeshFormat"))

# --- VTU, appended raw (UInt32 headers, little-endian) -------------------------------------------------
raw = read("vtk-appended-raw.vtu")
payload = raw.index(b"_", raw.index(b"<AppendedData")) + 1
end = raw.rindex(b"</AppendedData>")


def array_offset(data, name):
    tag = re.search(rb'<DataArray[^>]*Name="' + name + rb'"[^>]*>', data) if name else re.search(rb"<Points>\s*<DataArray[^>]*>", data)
    return int(re.search(rb'offset="(\d+)"', tag.group(0)).group(1))


points = payload + array_offset(raw, None)
write("E1041-vtu-appended-raw-cut.vtu", raw[:end - 120] + raw[end:])
at = points + 4 + 8 * 7  # the third point's z
write("E1045-vtu-appended-raw-infinity.vtu", raw[:at] + struct.pack("<d", float("inf")) + raw[at + 8:])
size = struct.unpack_from("<I", raw, points)[0]
write("E1042-vtu-appended-raw-byte-count.vtu", raw[:points] + struct.pack("<I", size - 8) + raw[points + 4:])
connectivity = payload + array_offset(raw, b"connectivity")
write("E1006-vtu-appended-raw-connectivity.vtu", raw[:connectivity + 4] + struct.pack("<q", 999) + raw[connectivity + 12:])
write("E1046-vtu-float-connectivity.vtu", re.sub(rb'(<DataArray type=")Int64(" Name="connectivity")', rb"\1Float64\2", raw, count=1))
write("E1046-vtu-string-points.vtu", re.sub(rb'(<Points>\s*<DataArray type=")Float64', rb"\1String", raw, count=1))

# --- VTU, appended raw with zlib: corrupt a block, and a header that claims too much -------------------
zraw = read("vtk-appended-raw-zlib.vtu")
zpayload = zraw.index(b"_", zraw.index(b"<AppendedData")) + 1
zpoints = zpayload + array_offset(zraw, None)
blocks = struct.unpack_from("<I", zraw, zpoints)[0]
first_block = zpoints + 4 * (3 + blocks)
corrupt = bytes(b ^ 0xFF for b in zraw[first_block + 4:first_block + 12])
write("E1044-vtu-appended-zlib-corrupt.vtu", zraw[:first_block + 4] + corrupt + zraw[first_block + 12:])
write("E1042-vtu-appended-zlib-block-size.vtu", zraw[:zpoints + 4] + struct.pack("<I", 1 << 30) + zraw[zpoints + 8:])
# Kept as the io fuzzer found it (not written here): E1044-vtu-appended-zlib-block-beyond-its-data.vtu,
# 3.4 KB whose block of 4 GB inflated from no bytes once allocated those 4 GB before inflating.


# --- VTU, inline base64 --------------------------------------------------------------------------------
def points_text(data):
    m = re.search(rb"(<Points>\s*<DataArray[^>]*>)\s*([A-Za-z0-9+/=]+)", data)
    return m.start(2), m.end(2)


b64 = read("vtk-base64.vtu")
begin, stop = points_text(b64)
write("E1043-vtu-base64-bad-character.vtu", b64[:begin + 10] + b"!" + b64[begin + 11:])
write("E1043-vtu-base64-cut-group.vtu", b64[:stop - 1] + b64[stop:])
decoded = base64.b64decode(b64[begin:stop])
size = struct.unpack_from("<I", decoded)[0]
lying = base64.b64encode(struct.pack("<I", size + 800) + decoded[4:])
write("E1041-vtu-base64-header-too-large.vtu", b64[:begin] + lying + b64[stop:])

mz = read("meshio-zlib.vtu")
begin, stop = points_text(mz)
text = mz[begin:stop]
# meshio encodes the header (UInt64 fields here) and the compressed blocks apart.
header = re.search(rb'header_type="(\w+)"', mz)
header_type = header.group(1) if header else b"UInt32"
width = 8 if header_type == b"UInt64" else 4
fmt = "<Q" if width == 8 else "<I"
count = struct.unpack(fmt, base64.b64decode(text[:((width + 2) // 3) * 4])[:width])[0]
header_chars = ((width * (3 + count) + 2) // 3) * 4
blocks = bytearray(base64.b64decode(text[header_chars:]))
for i in range(4, 12):
    blocks[i] ^= 0xFF
write("E1044-vtu-base64-zlib-corrupt.vtu", mz[:begin] + text[:header_chars] + base64.b64encode(bytes(blocks)) + mz[stop:])

# --- legacy VTK, binary (big-endian) and ASCII ---------------------------------------------------------
vtk = read("vtk-5.1-binary.vtk")
at = vtk.index(b"POINTS")
line_end = vtk.index(b"\n", at) + 1
write("E1041-vtk-binary-points-cut.vtk", vtk[:line_end + 50])
write("E1045-vtk-binary-nan.vtk", vtk[:line_end + 16] + struct.pack(">d", float("nan")) + vtk[line_end + 24:])
at = vtk.index(b"CONNECTIVITY")
line_end = vtk.index(b"\n", at) + 1
write("E1006-vtk-binary-connectivity.vtk", vtk[:line_end] + struct.pack(">q", 999) + vtk[line_end + 8:])
write("E1046-vtk-bit-points.vtk", re.sub(rb"POINTS (\d+) double", rb"POINTS \1 bit", read("vtk-5.1-ascii.vtk"), count=1))

# --- meshio's LZMA compression, which metree does not read ----------------------------------------------
import meshio  # noqa: E402

mesh = meshio.read(os.path.join(formats, "meshio-ascii.vtu"))
meshio.write(os.path.join(here, "E1005-vtu-lzma.vtu"), mesh, binary=True, compression="lzma")
print(f"make.py: {len([f for f in os.listdir(here) if f.startswith('E')])} broken files in {here}")
