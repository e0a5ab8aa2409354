#!/usr/bin/env bash
# Installs what metree needs to build and test, from Debian 12's packages only. Idempotent: it asks
# apt only for what is missing and prints nothing when everything is there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config  # the toolchain
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev  # exact kernel: CGAL over GMP rationals
  libtomlplusplus-dev libcli11-dev                 # device files (TOML), the command line
  librapidcheck-dev libgtest-dev                   # property and unit tests
  clang-14 libclang-rt-14-dev                      # libFuzzer harnesses
  libz3-dev                                        # proofs/well_shaped (Z3, nonlinear real arithmetic)
  nlohmann-json3-dev                               # metree check --json, summary.json
  libssl-dev                                       # libcrypto's SHA-256 of the input (summary.json)
  libeigen3-dev                                    # the box-method solver (src/solve): sparse LDLT
  python3-meshio gmsh tetgen                       # real clients of the io tests (tests/io)
  pybind11-dev python3-dev                         # the Python module (python/, docs/python.md)
  python3-numpy python3-pytest                     # its arrays and its tests (tests/python)
  python3-matplotlib                               # docs/figures (scripts/figures.py, its test)
  libp4est-dev libopenmpi-dev                      # bench/: p4est's balance, built and cross-checked in ctest
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then sudo=sudo; else sudo=; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
