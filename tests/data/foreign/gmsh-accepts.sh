#!/bin/bash
# The predicate Gmsh's acceptance of overlapping volumes was shrunk with (docs/generate.md, "Invalid devices
# against TetGen and Gmsh"):
#   metree shrink DEVICE.toml --invalid CLASS --invalid-seed N --format geo --until "tests/data/foreign/gmsh-accepts.sh {}"
# Exit 1 ("still fails") when `gmsh -3` meshes the .geo $1 with exit status 0; exit 0 otherwise.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$1" "$work/c.geo"
if gmsh "$work/c.geo" -3 -o "$work/c.msh" -v 1 >/dev/null 2>&1 && [ -s "$work/c.msh" ]; then
  exit 1
fi
exit 0
