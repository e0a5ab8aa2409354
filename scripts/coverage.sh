#!/usr/bin/env bash
# Line and branch coverage of the test suite per pipeline stage (docs/testing.md, "Coverage").
#
#   scripts/coverage.sh [--write-docs] [CTEST_ARGS...]
#
# Builds the `coverage` preset (clang-14, source-based coverage) in build/coverage, runs ctest there
# (every test, or those CTEST_ARGS select) with all processes writing into one profile pool, and prints
# the coverage of each stage (scripts/coverage_report.py). With --write-docs the table replaces the one
# between the coverage markers of docs/testing.md.
set -eu -o pipefail
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$source_dir/build/coverage
write_docs=no
if [ "${1:-}" = --write-docs ]; then write_docs=yes; shift; fi

[ -f "$build/CMakeCache.txt" ] || cmake --preset coverage -S "$source_dir" >/dev/null
cmake --build "$build" -j"$(nproc)"

profiles=$build/profiles/tests
rm -rf "$profiles" && mkdir -p "$profiles"
# %4m: a pool of four files per binary, merged into as processes exit, so a thousand test processes do
# not write a thousand profiles.
LLVM_PROFILE_FILE="$profiles/%4m.profraw" ctest --test-dir "$build" -j"$(nproc)" --timeout 1800 "$@" | tail -5 || true
llvm-profdata-14 merge -sparse "$profiles"/*.profraw -o "$profiles/all.profdata"

mapfile -t binaries < <(find "$build" -type f -executable \( -name 'metree_*_tests' -o -name metree -o -name '*_fuzzer_replay' \) | sort)
table=$(python3 "$source_dir/scripts/coverage_report.py" --profdata "$profiles/all.profdata" --source "$source_dir" "${binaries[@]}")
echo "$table"

if [ $write_docs = yes ]; then
  echo "$table" >"$profiles/table.md"
  python3 "$source_dir/scripts/replace_marked.py" "$source_dir/docs/testing.md" coverage "$profiles/table.md"
  echo "wrote the table into docs/testing.md"
fi
