#!/usr/bin/env bash
# A differential campaign against TetGen or Gmsh (docs/generate.md, "Campaign"): N random valid devices
# from `metree generate`, each meshed by TOOL with SWITCHES under a time limit and judged by `metree check`
# against what TOOL promises for them. Writes build/fuzz-generator/TOOL_SWITCHES/report.md and report.json.
#
#   scripts/fuzz-generator.sh tetgen 500 -pqA      # METREE=path/to/metree (default build/dev/metree)
#   scripts/fuzz-generator.sh gmsh 500 "-3"
#
# More options (--first-seed, --timeout, --regions, --tolerance, --out): scripts/fuzz_generator.py --help.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: scripts/fuzz-generator.sh tetgen|gmsh N [SWITCHES] [options]" >&2; exit 2; }
tool=$1 count=$2
shift 2
# The switches start with '-': hand them over as the value of --switches.
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then
  switches=$1
  shift
  exec python3 scripts/fuzz_generator.py "$tool" "$count" "--switches=$switches" "$@"
fi
exec python3 scripts/fuzz_generator.py "$tool" "$count" "$@"
