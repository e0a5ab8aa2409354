"""What the tests of the Python module share: the metree executable to compare with, the examples, and
one mesh of examples/resistor.toml made once by the command line and once by the module.

ctest sets METREE_EXECUTABLE, METREE_SOURCE_DIR and PYTHONPATH (tests/python/CMakeLists.txt). numpy,
meshio and pytest are required: a missing one is an error, never a skip."""

import json
import os
import re
import subprocess
from pathlib import Path

import meshio  # noqa: F401  (required: scripts/setup.sh installs python3-meshio)
import numpy  # noqa: F401
import pytest

import metree

SOURCE = Path(os.environ.get("METREE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
EXECUTABLE = os.environ.get("METREE_EXECUTABLE", "metree")
RESISTOR = SOURCE / "examples" / "resistor.toml"


def run_cli(*args):
    """The metree executable on the arguments: (exit status, stdout, stderr)."""
    done = subprocess.run([EXECUTABLE, *map(str, args)], capture_output=True, text=True, timeout=120)
    return done.returncode, done.stdout, done.stderr


def error_code(message):
    """The first error[CODE] of a message, or None."""
    found = re.search(r"error\[(E\d+)\]", message)
    return found.group(1) if found else None


def cli_check(path, *options):
    """`metree check --json PATH`: (exit status, parsed JSON or None, stdout, stderr)."""
    status, out, err = run_cli("check", "--json", *options, path)
    return status, json.loads(out) if status in (0, 1) else None, out, err


@pytest.fixture(scope="session")
def resistor_cli(tmp_path_factory):
    """The directory `metree mesh examples/resistor.toml` writes."""
    directory = tmp_path_factory.mktemp("cli") / "resistor.metree"
    status, _, err = run_cli("mesh", "--quiet", RESISTOR, "-o", directory)
    assert status == 0, err
    return directory


@pytest.fixture(scope="session")
def resistor():
    """metree.mesh of examples/resistor.toml: bricks, prisms, pyramids and tetrahedra in two regions."""
    return metree.mesh(RESISTOR)
