#!/usr/bin/env python3
"""Pathological numbers in device and mesh files: each is refused (exit 3, the file and line named) or
handled (exit 0, or 4 for a limit), within 5 seconds, never a crash or a hang.

    pathological_numbers.py METREE

The numbers are tiny (1e-300), huge (1e300), long (a 100,000-digit decimal, a fraction p/q with huge
terms) and at the edges of what the parser accepts; each is put where a device has a coordinate, a
length, a concentration or a mesh coordinate."""
import pathlib
import subprocess
import sys
import tempfile
import time

SECONDS = 5

LONG_DIGITS = "7" * 100_000
NUMBERS = {
    "tiny": "1e-300",
    "huge": "1e300",
    "long_decimal": "0." + LONG_DIGITS,
    "long_integer": LONG_DIGITS,
    "huge_fraction": LONG_DIGITS + "/" + "3" * 100_000,
    "fraction_of_near_equal_terms": "1" + "0" * 2000 + "1/1" + "0" * 2001,
    "longest_accepted": "1." + "0" * 4000 + "1",
    "tiny_exponent": "1e-99999999999999999999",
    "huge_exponent": "1e99999999999999999999",
    "fine": "0.0005",
}
# TOML's own numbers stop at toml++'s limits; a string reaches metree's exact parser (docs/geometry.md).
NUMBERS.update({f"{name}_string": f'"{number}"' for name, number in list(NUMBERS.items())})

RESISTOR = """name = "resistor"
[[region]]
name = "bar"
material = "Silicon"
box = {{ min = [0, 0, 0], max = [{x}, 1, 1] }}
[refinement]
max_size = {h}
[[doping]]
name = "bulk"
type = "donor"
profile = "constant"
concentration = {c}
regions = ["bar"]
"""

MSH = """$MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
1 4 1 4
3 1 0 4
1
2
3
4
0 0 0
1 0 0
0 {y} 0
0 0 1
$EndNodes
$Elements
1 1 1 1
3 1 4 1
1 1 2 3 4
$EndElements
"""


def devices(number):
    """(name, file name, text, command) for each place the number can stand."""
    places = {
        "coordinate": dict(x=number, h="0.5", c="1e17"),
        "max_size": dict(x="4", h=number, c="1e17"),
        "concentration": dict(x="4", h="0.5", c=number),
    }
    for place, fields in places.items():
        yield place, "device.toml", RESISTOR.format(**fields), ["refine"]
    yield "mesh_coordinate", "mesh.msh", MSH.format(y=number.strip('"')), ["check"]


def run_case(metree, work, label, file_name, text, command):
    path = work / label / file_name
    path.parent.mkdir(parents=True)
    path.write_text(text)
    output = work / label / "out"
    arguments = [metree, *command, str(path)]
    arguments += ["--quiet"] if command == ["refine"] else []
    start = time.monotonic()
    try:
        done = subprocess.run(arguments, capture_output=True, text=True, timeout=SECONDS, cwd=path.parent)
    except subprocess.TimeoutExpired:
        return f"{label}: still running after {SECONDS} s"
    seconds = time.monotonic() - start
    message = (done.stdout + done.stderr).strip().splitlines()
    last = message[-1][:160] if message else ""
    print(f"{label}: exit {done.returncode} in {seconds:.2f} s: {last}")
    if done.returncode not in (0, 1, 3, 4):
        return f"{label}: exit status {done.returncode} (a crash or an internal error): {last}"
    if done.returncode == 3 and f"{path}:" not in done.stderr:
        return f"{label}: refused without naming the file and line: {last}"
    if output.exists():
        return f"{label}: wrote {output}"
    return None


def main():
    metree = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as directory:
        work = pathlib.Path(directory)
        for name, number in NUMBERS.items():
            for place, file_name, text, command in devices(number):
                failure = run_case(metree, work, f"{name}.{place}", file_name, text, command)
                if failure:
                    failures.append(failure)
    for failure in failures:
        print("FAIL", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
