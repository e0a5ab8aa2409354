#!/usr/bin/env bash
# The balance benchmark against p4est (bench/README.md): installs what it needs, configures a Release
# build in build/bench with -DMETREE_BUILD_BENCH=ON, builds only the benchmark, runs it and prints the
# figures. Arguments go to the benchmark: --quick (10^5 leaves), --leaves N, --seed S, ...
#   bash bench/run.sh            # 10^6 leaves: about 2 CPU minutes (bench/README.md)
#   bash bench/run.sh --quick
# METREE_BENCH_JOBS sets the build's parallelism (default 1: the machine is shared).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh  # the packages, p4est and OpenMPI's headers among them (idempotent, silent when all are there)

# Release at -O2 rather than CMake's -O3: the project builds warning-free (-Werror) at -O2, the level of
# its presets; at -O3 gcc 12 reports false -Wrestrict and -Wmaybe-uninitialized inside std::string in
# library code (e.g. src/element/split.cpp; src/kernel/lattice.cpp already works around one).
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
      -DMETREE_BUILD_BENCH=ON -DMETREE_BUILD_TESTS=OFF -DMETREE_BUILD_PROOFS=OFF >/dev/null
cmake --build build/bench --target metree_balance_bench -j"${METREE_BENCH_JOBS:-1}"

echo
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(free -g | awk '/Mem:/ {print $2}') GiB; $(g++ --version | head -1); p4est $(dpkg-query -W -f='${Version}' libp4est-dev)"
echo
exec ./build/bench/bench/metree_balance_bench "$@"
