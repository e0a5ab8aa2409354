#!/usr/bin/env bash
# Table 1 of the paper, reproduced (bench/table1/README.md): builds metree (Release) and runs
# bench/table1/table1.py, which meshes the four devices of examples/paper/; the table goes into docs/table1.md
# between its table1 markers.
#   bash bench/table1/run.sh             # the full devices (tens of minutes on this machine)
#   bash bench/table1/run.sh --coarse    # much larger sizes, a minute: a check that it runs, not Table 1
# METREE_BENCH_JOBS sets the build's parallelism (default 2).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash scripts/setup.sh
cmake -S . -B build/bench-table1 -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
      -DMETREE_BUILD_TESTS=OFF -DMETREE_BUILD_PROOFS=OFF >/dev/null
cmake --build build/bench-table1 --target metree_cli -j"${METREE_BENCH_JOBS:-2}" >/dev/null
if [ "${1:-}" = --coarse ]; then
  python3 bench/table1/table1.py --metree build/bench-table1/metree --coarse
else
  table=$(mktemp)
  python3 bench/table1/table1.py --metree build/bench-table1/metree --out "$table" "$@"
  python3 scripts/replace_marked.py docs/table1.md table1 "$table"
  rm -f "$table"
fi
