#!/usr/bin/env bash
# A fuzz campaign (docs/fuzzing.md): every harness for its share of HOURS, two at a time on two cores;
# the new inputs that add coverage are merged (-merge=1) into the committed corpus fuzz/corpus/<stage>/,
# and docs/fuzzing.md gets the figures (between its campaign markers): CPU time, executions, corpus before and after, findings, and the
# line and branch coverage of the harness' stage reached by its corpus.
#
#   fuzz/campaign.sh HOURS [--no-docs]
#
# HOURS is wall time in all (a decimal, e.g. 0.5); each of the 11 harnesses runs HOURS * JOBS / 11 hours.
# Needs build/fuzz (the `fuzz` preset, libFuzzer binaries) and, for coverage, build/coverage (the
# `coverage` preset); both are configured and built here when missing. Findings are kept in the work
# directory printed at the end; the exit status is 1 when there are any.
set -u -o pipefail
usage() { echo "usage: $0 HOURS [--no-docs]" >&2; exit 2; }
[ $# -ge 1 ] || usage
hours=$1
[[ $hours =~ ^[0-9]+(\.[0-9]+)?$ ]] || usage
write_docs=yes
[ "${2:-}" = --no-docs ] && write_docs=no

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
fuzz_build=$source_dir/build/fuzz
coverage_build=$source_dir/build/coverage
jobs=${METREE_FUZZ_JOBS:-2}
source "$source_dir/fuzz/harnesses.sh"
seconds=$(python3 -c "print(max(1, int($hours * 3600 * $jobs / ${#stages[@]})))")
work=$(mktemp -d "${TMPDIR:-/tmp}/metree-campaign.XXXXXX") || exit 1
echo "campaign: ${#stages[@]} harnesses, $seconds s each, $jobs at a time; work in $work"

export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:abort_on_error=1:print_stacktrace=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1:quarantine_size_mb=32:malloc_context_size=2}

build_trees() {
  [ -f "$fuzz_build/CMakeCache.txt" ] || cmake --preset fuzz -S "$source_dir" >/dev/null
  cmake --build "$fuzz_build" -j"$jobs" --target metree_fuzzers >/dev/null || { echo "campaign: the fuzz build failed"; exit 1; }
  [ -f "$coverage_build/CMakeCache.txt" ] || cmake --preset coverage -S "$source_dir" >/dev/null
  local replays=()
  for stage in "${stages[@]}"; do replays+=("${stage}_fuzzer_replay"); done
  cmake --build "$coverage_build" -j"$jobs" --target "${replays[@]}" >/dev/null || { echo "campaign: the coverage build failed"; exit 1; }
}

files_in() { find "$1" -maxdepth 1 -type f ! -name '.*' | wc -l; }

# One harness: fuzz a copy of the corpus, merge what adds coverage into the committed corpus, record.
fuzz_one() {
  local stage=$1 dir=$work/$1
  local corpus=$dir/corpus artifacts=$dir/artifacts committed=$source_dir/fuzz/corpus/$1
  mkdir -p "$corpus" "$artifacts"
  cp "$committed"/* "$corpus"/
  local before; before=$(files_in "$committed")
  /usr/bin/time -f "%e %U %S" -o "$dir/time" timeout --kill-after=10 $((seconds + 120)) "$fuzz_build/fuzz/${stage}_fuzzer" \
    -max_total_time="$seconds" -max_len="${max_len[$stage]}" -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$corpus" >"$dir/fuzz.log" 2>&1
  echo $? >"$dir/status"
  "$fuzz_build/fuzz/${stage}_fuzzer" -merge=1 -max_len="${max_len[$stage]}" -timeout=20 -rss_limit_mb=4096 \
    "$committed" "$corpus" >"$dir/merge.log" 2>&1
  echo "$before $(files_in "$committed")" >"$dir/corpus_sizes"
}

# The stage's line and branch coverage reached by its committed corpus, replayed in the coverage build.
coverage_one() {
  local stage=$1 dir=$work/$1
  local replay=$coverage_build/fuzz/${stage}_fuzzer_replay
  LLVM_PROFILE_FILE=$dir/replay.profraw "$replay" "$source_dir/fuzz/corpus/$stage" >"$dir/replay.log" 2>&1 ||
    echo "replay failed" >>"$dir/replay.log"
  llvm-profdata-14 merge -sparse "$dir/replay.profraw" -o "$dir/replay.profdata"
  python3 "$source_dir/scripts/coverage_report.py" --json --profdata "$dir/replay.profdata" --source "$source_dir" \
    --stage "$stage" "$replay" >"$dir/coverage.json" 2>>"$dir/replay.log" || echo "{}" >"$dir/coverage.json"
}

build_trees
for stage in "${stages[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
  echo "campaign: $stage ($(date +%H:%M:%S))"
  fuzz_one "$stage" &
done
wait
for stage in "${stages[@]}"; do coverage_one "$stage"; done

python3 "$source_dir/fuzz/campaign_report.py" "$work" "$hours" "$seconds" "$jobs" "${stages[@]}" >"$work/report.md"
cat "$work/report.md"
if [ $write_docs = yes ]; then
  # The figures go between the campaign markers; the rest of docs/fuzzing.md (the findings and their
  # fixes) is written by hand.
  python3 "$source_dir/scripts/replace_marked.py" "$source_dir/docs/fuzzing.md" campaign "$work/report.md"
  echo "campaign: wrote the figures into docs/fuzzing.md"
fi
if grep -q "^FINDINGS" "$work/report.md"; then
  echo "campaign: FINDINGS, kept in $work"
  exit 1
fi
echo "campaign: no findings (work in $work)"
