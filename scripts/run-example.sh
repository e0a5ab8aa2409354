#!/usr/bin/env bash
# Sets up, builds metree and runs the main job on the bundled example. Until the mesher exists the
# main job is printing the refinement table of the three macro-element types.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset dev >/dev/null
cmake --build --preset dev
./build/dev/metree --version
./build/dev/metree explain refinement
