#!/usr/bin/env bash
# Fault injection into `metree mesh` and the readers (docs/testing.md, "Fault injection"): the process
# killed while writing, a full disk, a file-size limit, a memory limit, unreadable and wrong inputs.
#
#   fault_injection.sh METREE INJECT_SO EXAMPLES_DIR CASE
#
# INJECT_SO is tests/fault/inject.cpp built as a preload library. Each CASE is one CTest test; it prints
# what it did and exits 1 with "FAIL: ..." on the first broken promise.
set -u -o pipefail
[ $# -eq 4 ] || { echo "usage: $0 METREE INJECT_SO EXAMPLES_DIR CASE" >&2; exit 2; }
metree=$1 inject=$2 examples=$3 case=$4
work=$(mktemp -d "${TMPDIR:-/tmp}/metree-fault.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

fail() { echo "FAIL: $*"; exit 1; }

device=$examples/pyramid.toml
old_options=(--max-size 1)       # the output directory that exists before the run
new_options=(--max-size 0.25)    # the run that is interrupted

# The reference outputs, old and new, written without faults.
make_references() {
  "$metree" mesh "$device" "${old_options[@]}" -o old --quiet >/dev/null || fail "the old reference run failed"
  "$metree" mesh "$device" "${new_options[@]}" -o new --quiet >/dev/null || fail "the new reference run failed"
  diff -rq old new >/dev/null && fail "the old and new references are the same; the test could not tell them apart"
  reset_output
  METREE_INJECT_COUNT=$work/counts LD_PRELOAD=$inject "$metree" mesh "$device" "${new_options[@]}" -o out --quiet >/dev/null ||
    fail "the counting run failed"
  same_as new || fail "the counting run did not write the new output"
  read -r _ writes _ renames _ removes <counts
  echo "the run to interrupt makes $writes writes, $renames renames and $removes removals"
}

reset_output() { rm -rf out && cp -r old out; }
# out/ holds the same files as $1, byte for byte (summary.json too: no time is written).
same_as() {
  diff -rq "$1" out >/dev/null && [ -f out/summary.json ]
}
temporaries() { find . -maxdepth 1 -name '.out.*' | sort; }

# A run interrupted or failed with METREE_INJECT=$1; its output goes to ./stdout and ./stderr.
interrupted_run() {
  # In a subshell of its own, whose "Killed" report goes to /dev/null with its stderr.
  (METREE_INJECT=$1 LD_PRELOAD=$inject "$metree" mesh "$device" "${new_options[@]}" -o out --quiet >stdout 2>stderr; exit $?) 2>/dev/null
}

# Killed at every write, the rename and every removal: the old directory or the complete new one, never a
# mix; what the killed run left behind is removed by the next run.
case_killed_while_writing() {
  make_references
  local events=()
  for ((n = 1; n <= writes; ++n)); do events+=("write:$n"); done
  for ((n = 1; n <= renames; ++n)); do events+=("rename:$n"); done
  for ((n = 1; n <= removes; ++n)); do events+=("remove:$n"); done
  for event in "${events[@]}"; do
    reset_output
    interrupted_run "kill:$event"
    local status=$?
    [ $status -eq 137 ] || fail "kill at $event: exit status $status, expected 137 (killed)"
    local state
    if same_as old; then state=old; elif same_as new; then state=new; else fail "kill at $event: out/ is neither the old nor the new output"; fi
    local left; left=$(temporaries | wc -l)
    "$metree" mesh "$device" "${new_options[@]}" -o out --quiet >/dev/null || fail "kill at $event: the next run failed"
    same_as new || fail "kill at $event: the next run did not write the new output"
    [ -z "$(temporaries)" ] || fail "kill at $event: the next run left $(temporaries)"
    echo "kill at $event: out/ was the $state output, $left temporaries left, removed by the next run"
  done
}

# A write that fails (disk full, quota, I/O error) at each write: exit 5 naming the error, out/ untouched,
# nothing left behind.
case_write_fails() {
  make_references
  for error in ENOSPC EDQUOT EIO; do
    for ((n = 1; n <= writes; ++n)); do
      reset_output
      interrupted_run "fail:write:$n:$error"
      local status=$?
      [ $status -eq 5 ] || fail "$error at write $n: exit status $status, expected 5: $(cat stderr)"
      grep -q "cannot write .*: $(errno_text "$error")" stderr || fail "$error at write $n: the message does not name the error: $(cat stderr)"
      same_as old || fail "$error at write $n: out/ changed"
      [ -z "$(temporaries)" ] || fail "$error at write $n: left $(temporaries)"
    done
    echo "$error at each of $writes writes: exit 5, out/ untouched, nothing left: $(cat stderr)"
  done
}

errno_text() {
  case $1 in
    ENOSPC) echo "No space left on device" ;;
    EDQUOT) echo "Disk quota exceeded" ;;
    EIO) echo "Input/output error" ;;
  esac
}

# A file-size limit (ulimit -f, in KiB): the write fails with EFBIG instead of killing the process.
case_file_size_limit() {
  make_references
  reset_output
  (ulimit -f 4 && exec "$metree" mesh "$device" "${new_options[@]}" -o out --quiet) >stdout 2>stderr
  local status=$?
  [ $status -eq 5 ] || fail "ulimit -f 4: exit status $status, expected 5: $(cat stderr)"
  grep -q "File too large" stderr || fail "ulimit -f 4: the message does not say 'File too large': $(cat stderr)"
  same_as old || fail "ulimit -f 4: out/ changed"
  [ -z "$(temporaries)" ] || fail "ulimit -f 4: left $(temporaries)"
  echo "ulimit -f 4: exit 5, out/ untouched, nothing left: $(cat stderr)"
}

# A memory limit (ulimit -v, in KiB) small enough to fail the pipeline at different stages: exit 4 and
# a message that names memory, never an abort.
case_memory_limit() {
  local mosfet=$examples/mosfet.toml failed=0
  for limit in 60000 90000 110000; do
    for threads in 1 2; do
      (ulimit -v $limit && exec "$metree" mesh "$mosfet" --max-size 0.1 --threads $threads -o out --quiet) >stdout 2>stderr
      local status=$?
      if [ $status -eq 0 ]; then
        echo "ulimit -v $limit, $threads threads: enough memory"
        rm -rf out
        continue
      fi
      [ $status -eq 4 ] || fail "ulimit -v $limit, $threads threads: exit status $status, expected 4: $(tail -c 300 stderr)"
      grep -q "out of memory" stderr || fail "ulimit -v $limit: the message does not name memory: $(cat stderr)"
      [ ! -e out ] || fail "ulimit -v $limit: out/ was written"
      [ -z "$(temporaries)" ] || fail "ulimit -v $limit: left $(temporaries)"
      failed=$((failed + 1))
      echo "ulimit -v $limit, $threads threads: exit 4: $(cat stderr)"
    done
  done
  [ $failed -gt 0 ] || fail "no memory limit made the pipeline fail; the test tested nothing"
}

# Runs CMD... and asks for exit status $2 and a message matching $3 ($1 says what was given); out/ must
# not exist afterwards unless it existed before.
expect_refusal() {
  local what=$1 expected=$2 pattern=$3
  shift 3
  local existed=no
  [ -e out ] && existed=yes
  "$@" >stdout 2>stderr
  local status=$?
  [ $status -eq "$expected" ] || fail "$what: exit status $status, expected $expected: $(cat stderr)"
  grep -q -- "$pattern" stderr || fail "$what: the message does not match '$pattern': $(cat stderr)"
  [ $existed = yes ] || [ ! -e out ] || fail "$what: out/ was written"
  echo "$what: exit $status: $(head -1 stderr)"
}

# Inputs that cannot be read: exit 3 (a device) or 5 (a mesh) with the file and the reason.
case_unreadable_input() {
  cp "$device" device.toml
  expect_refusal "an unreadable device" 3 "device.toml: error\[E0110\]: cannot open 'device.toml': Permission denied" \
    env METREE_INJECT_DENY=device.toml LD_PRELOAD="$inject" "$metree" mesh device.toml -o out --quiet
  "$metree" mesh "$device" -o given.metree --quiet >/dev/null || fail "the mesh for check failed"
  expect_refusal "an unreadable mesh" 5 "cannot open 'given.metree/mesh.msh': Permission denied" \
    env METREE_INJECT_DENY=given.metree/mesh.msh LD_PRELOAD="$inject" "$metree" check given.metree/mesh.msh
  if [ "$(id -u)" -ne 0 ]; then  # root reads every file whatever its mode
    chmod 000 device.toml
    expect_refusal "a device of mode 000" 3 "cannot open 'device.toml': Permission denied" "$metree" mesh device.toml -o out --quiet
  fi
}

# A directory where a file is expected, and a file where the output directory should go.
case_wrong_kind_of_path() {
  mkdir device.toml mesh.msh
  expect_refusal "a directory as the device" 3 "device.toml: error\[E0110\]: cannot read 'device.toml': it is a directory" \
    "$metree" mesh device.toml -o out --quiet
  expect_refusal "a directory as the mesh" 5 "cannot read 'mesh.msh': it is a directory" "$metree" check mesh.msh
  echo "not a directory" >out
  expect_refusal "a file as the output directory" 5 "cannot write 'out': it exists and is not a directory" \
    "$metree" mesh "$device" -o out --quiet
  [ "$(cat out)" = "not a directory" ] || fail "the file 'out' was changed"
  expect_refusal "an output directory inside a file" 5 "cannot create a temporary directory for 'out/inside': Not a directory" \
    "$metree" mesh "$device" -o out/inside --quiet
}

declare -F "case_$case" >/dev/null || { echo "unknown case '$case'" >&2; exit 2; }
"case_$case"
