#!/usr/bin/env bash
# The pipeline benchmark (bench/pipeline/README.md): `metree mesh` (its check and box data included) on the
# bundled box devices at several densities and, in the same run, TetGen -pqA with a matching volume bound on
# the same device as a .poly; then the octree baselines (--isotropic) of mosfet and of the paper's CMOS.
# Prints a Markdown table of points, cells, seconds per stage, peak MB and the points-per-second ratio
# metree / TetGen. A benchmark, not a test.
#   bash bench/pipeline/run.sh            # mosfet at three densities (to about 10^5 points), mct at two, the octrees,
#                                         # and the p4est balance comparison (bench/run.sh --balance-only)
#   bash bench/pipeline/run.sh --quick    # the two smallest densities of mosfet
#   bash bench/pipeline/run.sh --huge     # also mosfet at --max-size 0.03, 0.02 and 0.02,0.01,0.02 (10^6 points)
#   bash bench/pipeline/run.sh --million  # only the last of those
# METREE_BENCH_JOBS sets the build's parallelism (default 2), METREE_BENCH_THREADS metree's threads (default 0: all cores).
set -euo pipefail
cd "$(dirname "$0")/../.."
mode=${1:-}

bash scripts/setup.sh
cmake -S . -B build/bench-pipeline -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
      -DMETREE_BUILD_TESTS=OFF -DMETREE_BUILD_PROOFS=OFF >/dev/null
cmake --build build/bench-pipeline --target metree_cli -j"${METREE_BENCH_JOBS:-2}" >/dev/null
metree=$PWD/build/bench-pipeline/metree
threads=${METREE_BENCH_THREADS:-0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(free -g | awk '/Mem:/ {print $2}') GiB; $(g++ --version | head -1); TetGen $(dpkg-query -W -f='${Version}' tetgen)"
echo
echo "| run | points | cells | refine s | balance s | smoothing s | tessellate s | check s | voronoi s | fields s | files s | total s | peak MB | B/point after refine / smoothing / check / voronoi | points/s | TetGen points | TetGen s | TetGen MB | TetGen points/s | metree/TetGen |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"

# metree mesh DEVICE ARGS..., then TetGen with the volume bound that gives about as many points.
run() {
  local device=$1 label=$2
  shift 2
  local name
  name=$(basename "$device" .toml)
  local out="$work/$name-$RANDOM"
  local start end
  start=$(date +%s.%N)
  "$metree" mesh "$device" -o "$out" --quiet --json --threads "$threads" "$@" >"$out.json"
  end=$(date +%s.%N)
  local volume
  volume=$(python3 bench/pipeline/toml_to_poly.py "$device" "$work/$name.poly")
  python3 - "$out.json" "$label" "$(echo "$end - $start" | bc)" "$volume" "$work" "$name" <<'PY'
import json, re, subprocess, sys, time
summary, label, wall, volume, work, name = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5], sys.argv[6]
d = json.load(open(summary))
s, c = d["run"]["seconds"], d["counts"]
points, cells, peak = c["points"], c["elements"]["total"], d["run"]["peak_memory_bytes"] / 1e6
after = d["run"]["peak_memory_bytes_after"]
per_point = " / ".join(f"{after[k] / points:.0f}" for k in ("refine", "smoothing", "check", "voronoi"))
# TetGen puts about 2.4 V / a points in a box device with volume bound a (measured on mosfet at its
# bundled size; finer meshes get fewer). The bound is rescaled by the point ratio until TetGen's points
# are within 10 % of metree's (at most four runs); the last run is the one timed.
def tetgen(bound):
    start = time.perf_counter()
    r = subprocess.run(["/usr/bin/time", "-f", "%M", "tetgen", f"-pqAa{bound:.3g}", "-Q", f"{name}.poly"], cwd=work,
                       capture_output=True, text=True, check=True)
    seconds = time.perf_counter() - start
    return seconds, int(r.stderr.strip().splitlines()[-1]) / 1e3, int(open(f"{work}/{name}.1.node").readline().split()[0])
bound = 2.4 * volume / points
for attempt in range(4):
    tetgen_s, tetgen_mb, tetgen_points = tetgen(bound)
    if abs(tetgen_points - points) <= 0.1 * points: break
    bound *= tetgen_points / points
rate, tetgen_rate = points / wall, tetgen_points / tetgen_s
print(f"| {label} | {points:,} | {cells:,} | {s['refine']:.2f} | {s['balance']:.2f} | {s['smoothing']:.2f} | "
      f"{s['tessellate']:.2f} | {s['check']:.2f} | {s['voronoi']:.2f} | {s.get('fields', 0):.2f} | {s['files']:.2f} | {wall:.2f} | {peak:.0f} | "
      f"{per_point} | {rate:,.0f} | {tetgen_points:,} | {tetgen_s:.2f} | {tetgen_mb:.0f} | {tetgen_rate:,.0f} | "
      f"{rate / tetgen_rate:.3f} |")
PY
}

sizes=(0.25 0.1 0.05)
[ "$mode" = --quick ] && sizes=(0.25 0.1)
# 0.02,0.01,0.02: about 1.25 million points before smoothing (0.02 gives 0.63 and 0.015 3.9 million).
[ "$mode" = --huge ] && sizes+=(0.03 0.02 0.02,0.01,0.02)
[ "$mode" = --million ] && sizes=(0.02,0.01,0.02)
for h in "${sizes[@]}"; do
  if [ "$h" = 0.25 ]; then run examples/mosfet.toml "mosfet"; else run examples/mosfet.toml "mosfet --max-size $h" --max-size "$h"; fi
done
if [ "$mode" != --quick ] && [ "$mode" != --million ]; then
  run examples/mct.toml "mct"
  run examples/mct.toml "mct --max-size 1,2,20" --max-size 1,2,20
  run examples/mosfet.toml "mosfet --isotropic (the octree)" --isotropic
  run examples/paper/cmos.toml "paper/cmos --isotropic (Table 1's octree baseline)" --isotropic
fi

# The balance row: 10^6 random octree leaves through metree::balance and p4est's p8est_balance in one
# process (bench/run.sh --balance-only, bench/README.md), with the ratio of their CPU seconds.
if [ "$mode" != --quick ] && [ "$mode" != --million ]; then
  echo
  echo "| balance (bench/run.sh --balance-only) | leaves before -> after | leaf checks | metree CPU s | metree B/leaf | p4est leaves after | p4est CPU s | p4est B/leaf | metree/p4est CPU s |"
  echo "|---|---|---|---|---|---|---|---|---|"
  bash bench/run.sh --balance-only | python3 -c '
import re, sys
text = sys.stdin.read()
before, after, checks = re.search(r"leaves before (\d+), after (\d+) .*leaf checks (\d+)", text).groups()
cpu = re.findall(r"^  cpu ([\d.]+) s", text, re.M)
together = re.search(r"together ([\d.]+); points", text).group(1)
p4est_after = re.findall(r"leaves before \d+, after (\d+)", text)[1]
p4est_bytes = re.search(r"bytes/leaf ([\d.]+) \(p8est_memory_used\)", text).group(1)
ratio = re.search(r"ratio metree seconds / p4est seconds: ([\d.]+) \(cpu\)", text).group(1)
print(f"| 10^6 random octree leaves | {int(before):,} -> {int(after):,} | {int(checks):,} | {cpu[0]} | {together} | "
      f"{int(p4est_after):,} | {cpu[1]} | {p4est_bytes} | {ratio} |")
'
fi

