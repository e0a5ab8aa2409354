#!/bin/bash
# The predicate the finding was shrunk with (docs/generate.md, "Campaign"):
#   metree shrink device.toml --format poly --until "tests/data/foreign/tetgen-pqAD2-seed37/still_fails.sh {}"
# Exit 1 ("still fails") when TetGen -pqAD2's mesh of the .poly $1 has a Delaunay violation beyond
# round-off (metree check --tolerance 1e-9); exit 0 otherwise, and when TetGen refuses the file.
# METREE: the metree executable (default build/dev/metree).
metree=${METREE:-build/dev/metree}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$1" "$work/c.poly"
tetgen -pqAD2Q "$work/c.poly" >/dev/null 2>&1 || exit 0
if "$metree" check --tolerance 1e-9 "$work/c.1.ele" 2>&1 | grep -v round-off | grep -q "^  delaunay: point inside circumsphere"; then
  exit 1
fi
exit 0
