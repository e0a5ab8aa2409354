#!/bin/bash
# The predicate the finding was shrunk with (docs/generate.md, "Campaign"):
#   metree shrink device.toml --format geo --until "tests/data/foreign/gmsh-orphan-node-seed2/still_fails.sh {}"
# Exit 1 ("still fails") when the mesh that Gmsh -3 -clmax 0.1 makes of the .geo $1 holds a node that no
# element uses (metree check: "hanging point ..., which no cell uses"); exit 0 otherwise, and when Gmsh
# refuses the file. METREE: the metree executable (default build/dev/metree).
metree=${METREE:-build/dev/metree}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$1" "$work/c.geo"
gmsh "$work/c.geo" -3 -clmax 0.1 -o "$work/c.msh" -v 1 >/dev/null 2>&1 || exit 0
if "$metree" check "$work/c.msh" 2>&1 | grep -q "which no cell uses"; then
  exit 1
fi
exit 0
