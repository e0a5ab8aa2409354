#!/usr/bin/env bash
# Runs every libFuzzer harness for a bounded time on a temporary copy of its seed corpus.
#
#   fuzz/run.sh BUILD_DIR [SECONDS]       (SECONDS per harness, default 30; METREE_FUZZ_JOBS at a time, default 2)
#
# BUILD_DIR is a tree configured with -DMETREE_BUILD_FUZZERS=ON (clang), e.g. build/fuzz-clang. At most
# METREE_FUZZ_SEEDS (default 40) files of the committed corpus fuzz/corpus/<stage>/ are copied, an even
# spread of its sorted names: libFuzzer runs every seed before it fuzzes, and the pipeline harnesses run
# 2 to 10 inputs a second under the sanitizers, so a campaign's corpus of hundreds (fuzz/campaign.sh)
# would use up a short run. The replays (fuzz.<stage>.replay) run every seed. The copy never grows the
# committed corpus; new inputs and crash artifacts
# stay in a temporary directory, which is kept and printed when something is found and removed
# otherwise. Exit status: 0 when no harness found anything, 1 on a finding (crash, failed oracle,
# timeout, out-of-memory, or a fuzzer that did not stop in time), 2 on a usage error.
set -u -o pipefail

usage() { echo "usage: $0 BUILD_DIR [SECONDS]" >&2; exit 2; }
[ $# -ge 1 ] && [ $# -le 2 ] || usage
build_dir=$1
seconds=${2:-30}
case $seconds in '' | *[!0-9]*) usage ;; esac
[ "$seconds" -ge 1 ] || usage

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/metree-fuzz.XXXXXX") || exit 1

source "$source_dir/harnesses.sh"

# UBSan reports become crashes. ASan's leak checker stays off (GMP keeps its allocations); a small
# quarantine and short allocation stacks make the GMP-heavy element harness about 2.5 times faster.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:abort_on_error=1:print_stacktrace=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1:quarantine_size_mb=32:malloc_context_size=2}

# An even spread of at most $max_seeds files of the corpus $1, copied into $2.
max_seeds=${METREE_FUZZ_SEEDS:-40}
case $max_seeds in '' | *[!0-9]* | 0) usage ;; esac
copy_seeds() {
  local files=() f
  for f in "$1"/*; do [ -f "$f" ] && files+=("$f"); done
  [ ${#files[@]} -gt 0 ] || return 1
  local step=$(((${#files[@]} + max_seeds - 1) / max_seeds)) i
  for ((i = 0; i < ${#files[@]}; i += step)); do cp "${files[$i]}" "$2/" || return 1; done
}

# One harness: its report goes to $work/<stage>/report, "finding" to $work/<stage>/found.
run_one() {
  local stage=$1 binary=$build_dir/fuzz/${1}_fuzzer
  local corpus=$work/$stage/corpus artifacts=$work/$stage/artifacts
  mkdir -p "$corpus" "$artifacts"
  exec >"$work/$stage/report" 2>&1
  if [ ! -x "$binary" ]; then
    echo "error: $binary not found: configure $build_dir with -DMETREE_BUILD_FUZZERS=ON and build it"
    touch "$work/$stage/found"
    return
  fi
  if ! copy_seeds "$source_dir/corpus/$stage" "$corpus" || [ -z "$(ls -A "$corpus")" ]; then
    echo "error: seed corpus $source_dir/corpus/$stage is empty or missing"
    touch "$work/$stage/found"
    return
  fi
  local log=$work/$stage/fuzz.log
  echo "== $stage: ${seconds}s, seeds $(ls "$corpus" | wc -l), log $log"
  # libFuzzer stops itself after -max_total_time; the outer timeout is the backstop (a hang in a
  # single input is caught by -timeout before that).
  timeout --kill-after=10 $((seconds + 60)) "$binary" \
    -max_total_time="$seconds" -max_len="${max_len[$stage]}" -timeout=20 -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" >"$log" 2>&1
  local status=$?
  local runs speed coverage slow
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  coverage=$(grep -E '^#[0-9]+' "$log" | tail -1 | grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9]+[a-zA-Z]*')
  echo "   exit $status, ${runs:-?} runs, ${speed:-?} execs/s, ${coverage:-no coverage line}, corpus now $(ls "$corpus" | wc -l) files"
  # A slow unit (libFuzzer's -report_slow_units, 10 s) is reported, not a finding: the exact pipeline
  # under ASan is slow on some inputs; a hang is still caught by -timeout.
  slow=$(ls "$artifacts" | grep -c '^slow-unit-')
  [ "$slow" -gt 0 ] && echo "   note: $slow slow unit(s) kept in $artifacts (not a finding)"
  if [ "$status" -ne 0 ] || [ -n "$(ls -A "$artifacts" | grep -v '^slow-unit-')" ]; then
    touch "$work/$stage/found"
    [ "$status" -ge 124 ] && [ "$status" -le 137 ] && echo "   the fuzzer did not stop in time (timeout status $status)"
    echo "   FINDING: artifacts in $artifacts:"
    ls -l "$artifacts" | sed 's/^/     /'
    echo "   --- the report in $log ---"
    # The harness's own message (a failed oracle) or the sanitizer's, then libFuzzer's summary.
    sed -n '/metree fuzz: oracle failed\|ERROR: AddressSanitizer\|runtime error:\|ERROR: libFuzzer/,$p' "$log" |
      grep -v '^ *#[0-9]\+ 0x' | head -45 | sed 's/^/   | /'
    echo "   replay: $build_dir/fuzz/${stage}_fuzzer_replay $artifacts/<file>"
  fi
}

# Two harnesses at a time (METREE_FUZZ_JOBS), one per core; the reports are printed in stage order.
jobs=${METREE_FUZZ_JOBS:-2}
case $jobs in '' | *[!0-9]* | 0) usage ;; esac
for stage in "${stages[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
  mkdir -p "$work/$stage"
  run_one "$stage" &
done
wait
found=0
for stage in "${stages[@]}"; do
  cat "$work/$stage/report"
  [ -e "$work/$stage/found" ] && found=1
done

if [ "$found" -ne 0 ]; then
  echo "fuzz/run.sh: FINDINGS (kept in $work)"
  exit 1
fi
rm -rf "$work"
echo "fuzz/run.sh: no findings"
