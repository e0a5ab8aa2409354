#!/usr/bin/env bash
# A fuzz campaign (docs/fuzzing.md): every harness for its share of HOURS, two at a time on two cores;
# the new inputs that add coverage are merged (-merge=1) into the committed corpus fuzz/corpus/<stage>/,
# each harness' figures are recorded in fuzz/campaigns/<stage>.json as soon as it finishes, and
# docs/fuzzing.md gets the table of all records (between its campaign markers).
#
#   fuzz/campaign.sh HOURS [--stages a,b,...] [--no-docs]
#
# HOURS x JOBS is the CPU time of the campaign, shared equally by the harnesses run (all 11 unless
# --stages names some): each gets HOURS * JOBS / (their number) hours of its own CPU time. Each harness is
# one libFuzzer run that a watchdog stops when it has had its CPU time (fuzz_runs below): a campaign on a
# shared machine takes longer, never less fuzzing.
# A campaign can be run in parts (--stages), and killed: the harnesses already finished keep their
# records. Needs build/fuzz (the `fuzz` preset, libFuzzer binaries) and, for coverage, build/coverage
# (the `coverage` preset); both are configured and built here when missing. Findings are kept in the
# work directory printed at the end; the exit status is 1 when there are any.
set -u -o pipefail
usage() { echo "usage: $0 HOURS [--stages a,b,...] [--no-docs]" >&2; exit 2; }
[ $# -ge 1 ] || usage
hours=$1
shift
[[ $hours =~ ^[0-9]+(\.[0-9]+)?$ ]] || usage
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$source_dir/fuzz/harnesses.sh"
write_docs=yes
while [ $# -gt 0 ]; do
  case $1 in
    --no-docs) write_docs=no ;;
    --stages)
      [ $# -ge 2 ] || usage
      IFS=, read -r -a chosen <<<"$2"
      for stage in "${chosen[@]}"; do
        [ -n "${max_len[$stage]:-}" ] || { echo "$0: no harness '$stage' (harnesses: ${stages[*]})" >&2; exit 2; }
      done
      stages=("${chosen[@]}")
      shift ;;
    *) usage ;;
  esac
  shift
done

fuzz_build=$source_dir/build/fuzz
coverage_build=$source_dir/build/coverage
records=$source_dir/fuzz/campaigns
jobs=${METREE_FUZZ_JOBS:-2}
# An input that runs longer is a finding (a hang). The pipeline harnesses mesh up to 2,000 points exactly,
# about 1 s in an optimised build and 20 to 40 times that under the sanitizers on a shared core.
unit_timeout=${METREE_FUZZ_UNIT_TIMEOUT:-60}
cpu_seconds=$(python3 -c "print(max(1, int($hours * 3600 * $jobs / ${#stages[@]})))")
work=$(mktemp -d "${TMPDIR:-/tmp}/metree-campaign.XXXXXX") || exit 1
mkdir -p "$records"
echo "campaign: ${#stages[@]} harnesses, $cpu_seconds CPU s each, $jobs at a time; work in $work"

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

# One libFuzzer run of the harness on the work corpus, stopped with SIGINT by a watchdog once the fuzzer
# has used its CPU budget (its own user and system time, from /proc/PID/stat). Not -max_total_time: that
# counts wall time, so on a shared machine it gives less than the budget, and a rerun on the grown corpus
# spends its time replaying the corpus (libFuzzer runs every input first) and may be cut off there. The
# watchdog also stops a run that has had 4 x budget + 600 s of wall time (SIGTERM, then SIGKILL): only a
# fuzzer that ignores SIGINT gets there; an input that hangs is the unit timeout's business. Writes
# "wall user system status" to $dir/runs and the log to fuzz.0.log; status 0 when the watchdog stopped the
# run (libFuzzer's exit code for an interrupted run is 72), 124 when the wall-time limit did.
fuzz_runs() {
  local stage=$1 dir=$2
  /usr/bin/time -f "%e %U %S" -o "$dir/time" \
    "$fuzz_build/fuzz/${stage}_fuzzer" -max_len="${max_len[$stage]}" -timeout="$unit_timeout" -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="$dir/artifacts/" "$dir/corpus" >"$dir/fuzz.0.log" 2>&1 &
  local timer=$! fuzzer="" stopped=""
  while [ -z "$fuzzer" ] && kill -0 "$timer" 2>/dev/null; do fuzzer=$(pgrep -P "$timer"); sleep 1; done
  local ticks start=$SECONDS
  ticks=$(getconf CLK_TCK)
  while [ -n "$fuzzer" ] && kill -0 "$fuzzer" 2>/dev/null; do
    local cpu
    cpu=$(awk '{ print int(($14 + $15) / '"$ticks"') }' "/proc/$fuzzer/stat" 2>/dev/null) || break
    if [ -z "$stopped" ] && [ "${cpu:-0}" -ge "$cpu_seconds" ]; then
      kill -INT "$fuzzer" 2>/dev/null
      stopped=budget
    elif [ "$stopped" != wall ] && [ $((SECONDS - start)) -ge $((4 * cpu_seconds + 600)) ]; then
      kill -TERM "$fuzzer" 2>/dev/null
      (sleep 10 && kill -KILL "$fuzzer" 2>/dev/null) &
      stopped=wall
    fi
    sleep 2
  done
  wait "$timer"
  local status=$?
  if [ "$stopped" = budget ] && [ "$status" -eq 72 ]; then status=0; fi
  if [ "$stopped" = wall ]; then status=124; fi
  echo "$(tail -n 1 "$dir/time") $status" >"$dir/runs"
}

# One harness: fuzz a copy of the corpus, merge what adds coverage into the committed corpus, measure the
# stage's coverage by the merged corpus, record.
campaign_one() {
  local stage=$1 dir=$work/$1 committed=$source_dir/fuzz/corpus/$1
  mkdir -p "$dir/corpus" "$dir/artifacts"
  cp "$committed"/* "$dir/corpus"/
  local before; before=$(files_in "$committed")
  fuzz_runs "$stage" "$dir"
  "$fuzz_build/fuzz/${stage}_fuzzer" -merge=1 -max_len="${max_len[$stage]}" -timeout="$unit_timeout" -rss_limit_mb=4096 \
    "$committed" "$dir/corpus" >"$dir/merge.log" 2>&1
  echo "$before $(files_in "$committed")" >"$dir/corpus_sizes"
  coverage_one "$stage"
  python3 "$source_dir/fuzz/campaign_report.py" record "$work" "$stage" "$cpu_seconds" >"$records/$stage.json"
  echo "campaign: $stage done ($(date +%H:%M:%S))"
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
  campaign_one "$stage" &
done
wait

python3 "$source_dir/fuzz/campaign_report.py" table "$records" >"$work/report.md"
cat "$work/report.md"
if [ $write_docs = yes ]; then
  # The figures go between the campaign markers; the rest of docs/fuzzing.md (the findings and their
  # fixes) is written by hand.
  python3 "$source_dir/scripts/replace_marked.py" "$source_dir/docs/fuzzing.md" campaign "$work/report.md"
  echo "campaign: wrote the figures into docs/fuzzing.md"
fi
for stage in "${stages[@]}"; do
  if grep -q '"findings": \[[^]]' "$records/$stage.json" 2>/dev/null; then
    echo "campaign: FINDINGS, kept in $work"
    exit 1
  fi
done
echo "campaign: no findings (work in $work)"
