"""scripts/figures.py regenerates one small figure from metree's own output (mosfet, coarser; or
algorithm3, from `metree explain leaf`): the file must be a PNG (signature, IHDR chunk with its CRC) of the
size the script asks for (mosfet 10 x 8 in, algorithm3 10 x 10 in, at 100 dpi).
  figures_test.py METREE SOURCE_DIR WORK_DIR [FIGURE WIDTH HEIGHT]   (default: mosfet 1000 800)"""
import struct
import subprocess
import sys
import zlib
from pathlib import Path

metree, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
figure, expected = (sys.argv[4], (int(sys.argv[5]), int(sys.argv[6]))) if len(sys.argv) > 4 else ("mosfet", (1000, 800))
work.mkdir(parents=True, exist_ok=True)
png = work / f"{figure}.png"
png.unlink(missing_ok=True)
subprocess.run([sys.executable, source / "scripts" / "figures.py", "--metree", metree, "--only", figure,
                "--out", work, "--size", "0.25"], check=True)
data = png.read_bytes()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG signature"
length, kind = struct.unpack(">I4s", data[8:16])
assert kind == b"IHDR" and length == 13, (kind, length)
width, height = struct.unpack(">II", data[16:24])
assert (width, height) == expected, (width, height)
assert struct.unpack(">I", data[29:33])[0] == zlib.crc32(data[12:29]), "the IHDR chunk's CRC does not match"
assert data[-12:-8] == b"\x00\x00\x00\x00" and data[-8:-4] == b"IEND", "no IEND chunk at the end"
assert len(data) > 20000, f"{len(data)} bytes: too small for a mesh picture"
print(f"figures: {png}, {width} x {height}, {len(data)} bytes")
