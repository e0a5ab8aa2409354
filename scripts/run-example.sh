#!/usr/bin/env bash
# Sets up, builds metree and runs the main job on the bundled examples: fitting each example device with
# macro-elements (Section 4.2), refining and balancing its forest (Sections 4.3, 4.4.1), making every
# leaf splittable (Algorithm 3), tessellating it and judging the mesh with the exact checkers, after the
# split table of Section 3.3. Last, metree mesh writes the MOSFET's mesh and box-method data into
# build/mosfet.metree, metree check judges what it wrote, and the Python module (docs/python.md),
# installed into the python3 on PATH, judges it again.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset dev >/dev/null
# Only what the main job runs: the metree executable, the Python module and the stage libraries they
# link (the tests and proofs are scripts/test.sh's).
cmake --build --preset dev --target metree_cli metree_python
cmake --install build/dev --component python
./build/dev/metree --version
./build/dev/metree explain refinement
for example in examples/*.toml; do
  echo
  echo "\$ metree fit $example"
  ./build/dev/metree fit "$example"
  echo "\$ metree refine $example"
  ./build/dev/metree refine --quiet "$example"
done
echo
echo "\$ metree mesh examples/mosfet.toml -o build/mosfet.metree"
./build/dev/metree mesh --quiet examples/mosfet.toml -o build/mosfet.metree
echo "\$ metree check build/mosfet.metree/mesh.msh --edges build/mosfet.metree/edges.csv --volumes build/mosfet.metree/volumes.csv --quiet"
./build/dev/metree check build/mosfet.metree/mesh.msh --edges build/mosfet.metree/edges.csv --volumes build/mosfet.metree/volumes.csv --quiet
echo "\$ python3 -c \"import metree; print(metree.check_file('build/mosfet.metree/mesh.vtu').admissible)\""
python3 -c "import metree; print(metree.check_file('build/mosfet.metree/mesh.vtu').admissible)"
