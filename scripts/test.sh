#!/usr/bin/env bash
# Sets up, builds and runs every test: unit and property tests of each stage, the proofs in proofs/,
# the fuzz corpora replayed, and - where clang's libFuzzer is present - each fuzz harness for a bounded
# time on a copy of its seed corpus (METREE_FUZZ_SECONDS, default 20 s per harness; 0 skips it).
# ctest runs last, so that its summary closes the output.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

preset=${METREE_PRESET:-ci}
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
# The Python module into the python3 on PATH, as scripts/run-example.sh installs it (docs/python.md).
cmake --install "build/$preset" --component python >/dev/null

seconds=${METREE_FUZZ_SECONDS:-20}
if [ "$seconds" != 0 ] && command -v clang++-14 >/dev/null; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz --target metree_fuzzers
  bash fuzz/run.sh build/fuzz "$seconds"
fi

ctest --preset "$preset"
