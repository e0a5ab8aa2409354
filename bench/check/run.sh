#!/usr/bin/env bash
# The check benchmark (bench/check/README.md): TetGen meshes of the bundled device examples/pyramid.poly at
# three densities (about 10^4, 10^5 and 10^6 cells) and metree's own meshes of the bundled TOML devices,
# each checked by metree and triangulated by CGAL in the same run. Prints a Markdown table.
#   bash bench/check/run.sh           # all densities; about five wall minutes here
#   bash bench/check/run.sh --quick   # the two smaller densities and one metree mesh
# METREE_BENCH_JOBS sets the build's parallelism (default 2); METREE_BENCH_THREADS the checkers' (default: all cores).
set -euo pipefail
cd "$(dirname "$0")/../.."
quick=0
[ "${1:-}" = "--quick" ] && quick=1

bash scripts/setup.sh
cmake -S . -B build/bench-check -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
      -DMETREE_BUILD_CHECK_BENCH=ON -DMETREE_BUILD_TESTS=OFF -DMETREE_BUILD_PROOFS=OFF >/dev/null
cmake --build build/bench-check --target metree_check_bench metree_cli -j"${METREE_BENCH_JOBS:-2}" >/dev/null
bench=build/bench-check/bench/check/metree_check_bench
metree=build/bench-check/metree
threads=${METREE_BENCH_THREADS:-0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(free -g | awk '/Mem:/ {print $2}') GiB; $(g++ --version | head -1); CGAL $(dpkg-query -W -f='${Version}' libcgal-dev); TetGen $(dpkg-query -W -f='${Version}' tetgen)"
echo
"$bench" --header x
# TetGen -pqA with a volume bound: pyramid.poly is 2 x 1 x 1.25 um^3.
volumes=(0.0004 0.00004 0.000004)
[ $quick = 1 ] && volumes=(0.0004 0.00004)
for a in "${volumes[@]}"; do
  dir="$work/tetgen-$a"
  mkdir -p "$dir" && cp examples/pyramid.poly "$dir/"
  (cd "$dir" && tetgen -pqAa"$a" -Q pyramid.poly >/dev/null)
  extra=()
  [ "$a" = 0.0004 ] && extra=(--reference)  # the reference takes minutes above 10^4 cells
  "$bench" "TetGen -pqAa$a pyramid" "$dir/pyramid.1.ele" --threads "$threads" "${extra[@]}"
done
devices=(examples/mosfet.toml examples/mct.toml)
[ $quick = 1 ] && devices=(examples/mosfet.toml)
for device in "${devices[@]}"; do
  name=$(basename "$device" .toml)
  "$metree" mesh "$device" -o "$work/$name" --quiet --no-check >/dev/null
  "$bench" "metree mesh $name" "$work/$name/mesh.msh" --threads "$threads" --reference
done
