#!/bin/bash
# The predicate the TetGen aborts on invalid input were shrunk with (docs/generate.md, "Invalid devices
# against TetGen"):
#   metree shrink DEVICE.toml --invalid CLASS --invalid-seed N --format poly --until "tests/data/foreign/tetgen-aborts.sh {}"
# Exit 1 ("still fails") when `tetgen -pAQ` on the .poly $1 ends by a signal or an abort (exit status 128
# or above: "terminate called after throwing an instance of 'int'"); exit 0 otherwise.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$1" "$work/c.poly"
(tetgen -pAQ "$work/c.poly" >/dev/null 2>&1) 2>/dev/null
test $? -lt 128
