"""Gmsh and meshio, real clients, write the sample mesh that metree wrote in every variant they have
(tests/io/data/formats/make.py, afresh with the installed tools); metree check must read each and find it
admissible, as the sample is. Exit status 1 with a message otherwise.

    python3 formats_clients.py METREE SAMPLES OUT
"""
import os
import shutil
import subprocess
import sys

metree, samples, out = sys.argv[1:4]
here = os.path.dirname(os.path.abspath(__file__))
shutil.rmtree(out, ignore_errors=True)  # what an earlier run wrote must not count
subprocess.run([sys.executable, os.path.join(here, "data", "formats", "make.py"), samples, out, "--tools", "gmsh,meshio"], check=True)
expected = {name for name in os.listdir(os.path.join(here, "data", "formats")) if name.startswith(("gmsh", "meshio"))}
written = set(os.listdir(out))
if written != expected:
    sys.exit(f"formats_clients: the tools wrote {sorted(written)}, expected {sorted(expected)}")
for name in sorted(written):
    run = subprocess.run([metree, "check", "--quiet", os.path.join(out, name)], capture_output=True, text=True)
    if run.returncode != 0 or ": admissible (0 violations" not in run.stdout:
        sys.exit(f"formats_clients: metree check {name}: exit {run.returncode}\n{run.stdout}{run.stderr}")
    print(f"formats_clients: {name}: admissible")
