#!/usr/bin/env bash
# Runs libFuzzer targets for SECONDS each: fuzz/run.sh BUILD SECONDS [TARGET...] (all of
# BUILD/fuzz/targets.txt by default; BUILD configured with -DTWOFACETS_FUZZ=ON). Each target
# starts from a copy of its seed corpus and of its regression inputs (tests/data/fuzz/<target>/)
# in a temporary folder, so nothing in the tree changes. A crash, hang (-timeout), leak, memory
# blow-up (-rss_limit_mb) or contract violation fails the run after every target has had its
# turn; the input is kept as BUILD/fuzz/findings/<target>/crash-* (or timeout-, leak-, oom-).
set -uo pipefail
if [ $# -lt 2 ]; then echo "usage: fuzz/run.sh BUILD SECONDS [TARGET...]" >&2; exit 2; fi
build=$(cd "$1" && pwd) || exit 2
seconds=$2
shift 2
# A fixed seed by default, so that a CI round mutates the same way each time (the inputs it
# reaches still depend on the machine's speed); FUZZ_SEED=0 lets libFuzzer pick one.
seed=${FUZZ_SEED:-1}
src=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -gt 0 ]; then targets=("$@"); else mapfile -t targets < "$build/fuzz/targets.txt"; fi
work=$(mktemp -d "${TMPDIR:-/tmp}/twofacets-fuzz-run.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
symbolizer=/usr/lib/llvm-14/bin/llvm-symbolizer
[ -x "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH=$symbolizer
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=()
for t in "${targets[@]}"; do
  corpus=$work/corpus/$t
  findings=$build/fuzz/findings/$t
  mkdir -p "$corpus" "$findings" "$work/tmp/$t"
  cp "$build/fuzz/corpus/$t/"* "$corpus/" 2>/dev/null
  cp "$src/tests/data/fuzz/$t/"* "$corpus/" 2>/dev/null
  case $t in
    maze) dict=$src/fuzz/dicts/maze.dict ;;
    set) dict=$build/fuzz/corpus/set.dict ;;
    agent|scenario|plan|claims|sensitivity|robustness|mechanism|textbook|cross) dict=$src/fuzz/dicts/toml.dict ;;
    csv|csv_table|epochs|chunk|seal) dict=$src/fuzz/dicts/csv.dict ;;
    manifest) dict=$src/fuzz/dicts/manifest.dict ;;
    *) dict= ;;
  esac
  # The targets' scratch files go to TMPDIR, inside the temporary folder. -max_len: above the
  # largest spec file (claims.toml, 27 kB); without it the 400 kB regression input of seal
  # would make every mutation that long.
  TMPDIR=$work/tmp/$t "$build/fuzz/fuzz_$t" "$corpus" -max_total_time="$seconds" -timeout=10 -seed="$seed" \
    -rss_limit_mb=2048 -max_len=32768 -print_final_stats=1 -artifact_prefix="$findings/" ${dict:+-dict="$dict"} \
    > "$work/$t.log" 2>&1
  status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$t.log")
  if [ $status -ne 0 ]; then
    failed+=("$t")
    echo "fuzz $t: FAILED (status $status after ${runs:-?} runs); the report, then the log's end:" >&2
    grep -m1 -A40 -E '==ERROR|runtime error|ERROR: libFuzzer|fuzz contract violated' "$work/$t.log" >&2
    echo "..." >&2
    tail -n 12 "$work/$t.log" >&2
    ls "$findings"/* 2>/dev/null | sed 's/^/  input: /' >&2
  else
    echo "fuzz $t: ${runs:-?} runs in ${seconds} s, corpus $(ls "$corpus" | wc -l) inputs, no finding"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]} (inputs under $build/fuzz/findings/)" >&2
  exit 1
fi
