#!/usr/bin/env bash
# Half-written outputs (issue 23; spec/algorithms.md O8). `run`, `curves` and `merge` killed (SIGKILL,
# by strace's fault injection) at each rename they make: the folder is never one that `verify`
# calls intact while its reader refuses it or while it holds old and new files side by side,
# and the same command run again finishes the write (or refuses with one line) and leaves what
# an uninterrupted run leaves. Also: a write past `ulimit -f` is one line and exit 1, not
# SIGXFSZ; `run --replace` from an epochs run to a step-budget run and back leaves only the new
# run's files; `maze generate` never writes over triples.
# Usage: commit_kill_test.sh TWOFACETS SPEC_DIR
set -u
. "$(dirname "$0")/cli_script_lib.sh"
PLAN=$(cd "$(dirname "$0")/../data/plans" && pwd)/tiny.toml  # 2 pairs, for merge
cd "$tmp" || exit 1
export LC_ALL=C

SETS=(--set epoch.count=10 --set maze.change_epoch=5)  # curves reads the runs as made with them (O6a)
SMALL=(--threads 1 "${SETS[@]}")
RUN=(run --scenario S1 --agent dae --seeds 0-1 "${SMALL[@]}")
# one_line STATUS FILE WHAT: a refusal is one line.
one_line() {
  [ "$(wc -l <"$2")" -eq 1 ] || fail "$3: exit $1 with $(wc -l <"$2") lines: $(cat "$2")"
}
# same_files A B: the same files with the same bytes, the suite's own dot-files aside.
same_files() { diff -r --exclude='.twofacets-*' "$1" "$2" >/dev/null 2>&1; }

# --- a file size limit ---------------------------------------------------------------------------
# ulimit -f counts 1024-byte blocks: 10 seeds' epochs.csv is several, the one-line message fits.
(ulimit -f 1 && exec "$bin" run --scenario S1 --agent dae --seeds 0-9 "${SMALL[@]}" --out fsize) >/dev/null 2>fsize.err
status=$?
[ "$status" -eq 1 ] || fail "run past ulimit -f: exit $status, expected 1 (153 is SIGXFSZ): $(cat fsize.err)"
one_line "$status" fsize.err "run past ulimit -f"
grep -q 'File too large' fsize.err || fail "run past ulimit -f: the message does not say why: $(cat fsize.err)"
[ ! -e fsize/epochs.csv ] && [ ! -e fsize/manifest.json ] || fail "run past ulimit -f wrote results"
# What a command prints: a 63 x 63 maze (4 kB) past the limit, and onto a full disk.
"$bin" maze generate --size 63 --count 1 --seed 1 --out big 2>/dev/null || fail "maze generate --size 63 failed"
(ulimit -f 1 && exec "$bin" maze show big/0/M1.maze) >show.out 2>show.err
status=$?
[ "$status" -eq 1 ] || fail "maze show past ulimit -f: exit $status, expected 1: $(cat show.err)"
one_line "$status" show.err "maze show past ulimit -f"
"$bin" maze show big/0/M1.maze >/dev/full 2>full.err
status=$?
[ "$status" -eq 1 ] || fail "maze show onto a full disk: exit $status, expected 1: $(cat full.err)"
one_line "$status" full.err "maze show onto a full disk"

# --- run --replace across the two protocols (O9) --------------------------------------------------
"$bin" "${RUN[@]}" --out rep 2>/dev/null || fail "run S1 failed"
"$bin" run --scenario blocking --agent dynaq --seeds 0-1 --threads 1 --replace --out rep 2>/dev/null ||
  fail "run --replace with a step budget failed"
[ ! -e rep/epochs.csv ] && [ -e rep/steps.csv ] || fail "run --replace to a step budget: $(ls rep | tr '\n' ' ')"
"$bin" verify rep >/dev/null 2>&1 || fail "verify refuses the replaced run"
"$bin" "${RUN[@]}" --replace --out rep 2>/dev/null || fail "run --replace back to epochs failed"
[ -e rep/epochs.csv ] && [ ! -e rep/steps.csv ] || fail "run --replace back to epochs: $(ls rep | tr '\n' ' ')"

# --- maze generate never writes over triples --------------------------------------------------------
"$bin" maze generate --count 2 --seed 1 --out gen 2>/dev/null || fail "maze generate failed"
cp -r gen gen.before
"$bin" maze generate --count 1 --seed 2 --out gen >/dev/null 2>gen.err
status=$?
[ "$status" -eq 2 ] || fail "maze generate into a folder of triples: exit $status, expected 2"
one_line "$status" gen.err "maze generate into a folder of triples"
grep -q 'already holds' gen.err || fail "maze generate: $(cat gen.err)"
same_files gen gen.before || fail "maze generate changed the triples already there"
mkdir notes && echo "mine" >notes/README
"$bin" maze generate --count 1 --seed 2 --out notes >/dev/null 2>&1 && fail "maze generate wrote into a folder holding a file"
[ "$(ls notes)" = README ] || fail "maze generate wrote beside another file: $(ls notes | tr '\n' ' ')"

# --- kill -9 at each rename ------------------------------------------------------------------------
if ! command -v strace >/dev/null 2>&1; then
  fail "strace is not installed (scripts/install-deps.sh build installs it): the kill cases did not run"
  finish
fi
# killed N ARGS...: twofacets ARGS... with SIGKILL at its Nth rename; its exit status (137 if killed).
killed() {
  local n=$1
  shift
  # In a subshell that reaps it (not exec'd: a command follows), so that the shell's "Killed"
  # notice goes where the subshell's stderr goes. LeakSanitizer cannot run under ptrace: off for
  # the traced process in a sanitizer build (the later option wins); ASan and UBSan stay on.
  (ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 strace -f -o /dev/null -e trace=rename,renameat,renameat2 \
    -e inject=rename,renameat,renameat2:signal=KILL:when="$n" "$bin" "$@"; exit $?) >/dev/null 2>&1
}
"$bin" "${RUN[@]}" --out ref/S1/dae 2>/dev/null || fail "the reference run failed"
kills=0
for n in $(seq 1 20); do
  rm -rf k kc && mkdir -p k/S1
  killed "$n" "${RUN[@]}" --out k/S1/dae
  status=$?
  [ "$status" -eq 0 ] && break
  [ "$status" -eq 137 ] || { fail "run, rename $n: exit $status, expected the kill (137)"; continue; }
  kills=$((kills + 1))
  "$bin" verify k >/dev/null 2>&1
  verified=$?
  "$bin" curves "${SETS[@]}" --results k --out kc --replicates 10 --threads 1 >/dev/null 2>&1
  read=$?
  # (A folder with no epochs.csv yet holds no results for verify to pass or for curves to read.)
  [ -e k/S1/dae/epochs.csv ] && [ "$verified" -eq 0 ] && [ "$read" -ne 0 ] &&
    fail "run killed at rename $n: verify calls the folder intact, curves refuses it"
  # Run again: it finishes the commit, then (the folder holds this run's results) refuses in one line.
  "$bin" "${RUN[@]}" --out k/S1/dae >/dev/null 2>rerun.err
  status=$?
  if [ "$status" -ne 0 ]; then
    [ "$status" -eq 2 ] || fail "run killed at rename $n, run again: exit $status: $(cat rerun.err)"
    one_line "$status" rerun.err "run killed at rename $n, run again"
  fi
  "$bin" verify k >/dev/null 2>&1 || fail "run killed at rename $n, run again: verify refuses: $("$bin" verify k 2>&1)"
  "$bin" curves "${SETS[@]}" --results k --out kc --replicates 10 --threads 1 >/dev/null 2>&1 ||
    fail "run killed at rename $n, run again: curves refuses the results"
  cmp -s k/S1/dae/epochs.csv ref/S1/dae/epochs.csv || fail "run killed at rename $n, run again: epochs.csv differs"
done
[ "$kills" -ge 5 ] || fail "run was killed at $kills renames; it makes at least 5 (2 files, the list, 2 moves)"

# A replaced run killed at each rename: the old run or the new one, never parts of both.
"$bin" run --scenario blocking --agent dynaq --seeds 0-1 --threads 1 --out old 2>/dev/null || fail "run blocking failed"
for n in $(seq 1 20); do
  rm -rf kr && cp -r old kr
  killed "$n" "${RUN[@]}" --replace --out kr
  status=$?
  [ "$status" -eq 0 ] && break
  if "$bin" verify kr >/dev/null 2>&1; then
    same_files kr old || same_files kr ref/S1/dae || fail "run --replace killed at rename $n: verify passes a mixed folder"
  fi
  "$bin" "${RUN[@]}" --replace --out kr >/dev/null 2>&1 || fail "run --replace killed at rename $n, run again failed"
  [ ! -e kr/steps.csv ] || fail "run --replace killed at rename $n, run again: the old steps.csv is left"
  "$bin" verify kr >/dev/null 2>&1 || fail "run --replace killed at rename $n, run again: verify refuses"
done

# curves over two pairs, killed at each rename of a write over older curves.
"$bin" run --scenario S1 --agent rbe --seeds 0-1 "${SMALL[@]}" --out ref/S1/rbe 2>/dev/null || fail "run rbe failed"
"$bin" curves "${SETS[@]}" --results ref --out c_old --replicates 10 --threads 1 2>/dev/null || fail "curves (old) failed"
"$bin" curves "${SETS[@]}" --results ref --out c_new --replicates 20 --threads 1 2>/dev/null || fail "curves (new) failed"
kills=0
for n in $(seq 1 20); do
  rm -rf kc && cp -r c_old kc
  killed "$n" curves "${SETS[@]}" --results ref --out kc --replicates 20 --threads 1
  status=$?
  [ "$status" -eq 0 ] && break
  kills=$((kills + 1))
  if "$bin" verify kc >/dev/null 2>&1; then
    same_files kc c_old || same_files kc c_new || fail "curves killed at rename $n: verify passes old and new curves side by side"
  fi
  "$bin" curves "${SETS[@]}" --results ref --out kc --replicates 20 --threads 1 >/dev/null 2>&1 || fail "curves killed at rename $n, run again failed"
  same_files kc c_new || fail "curves killed at rename $n, run again: not the new curves"
  "$bin" verify kc >/dev/null 2>&1 || fail "curves killed at rename $n, run again: verify refuses"
done
[ "$kills" -ge 5 ] || fail "curves was killed at $kills renames; it makes at least 5"

# merge (which commits every pair into the results folder at once), killed at each rename.
"$bin" sweep --plan "$PLAN" --out swept --seeds test --threads 1 2>/dev/null || fail "sweep of the tiny plan failed"
cp -r swept merged
"$bin" merge --plan "$PLAN" --out merged --seeds test 2>/dev/null || fail "merge failed"
kills=0
for n in $(seq 1 30); do
  rm -rf km kmc && cp -r swept km
  killed "$n" merge --plan "$PLAN" --out km --seeds test
  status=$?
  [ "$status" -eq 0 ] && break
  kills=$((kills + 1))
  if "$bin" verify km >/dev/null 2>&1 && [ -n "$(find km -name '.twofacets-*' -prune -o -name epochs.csv -print)" ]; then
    "$bin" curves --results km --out kmc --replicates 10 --threads 1 >/dev/null 2>&1 ||
      fail "merge killed at rename $n: verify calls the folder intact, curves refuses it"
  fi
  "$bin" merge --plan "$PLAN" --out km --seeds test >/dev/null 2>&1 || fail "merge killed at rename $n, run again failed"
  "$bin" verify km >/dev/null 2>&1 || fail "merge killed at rename $n, run again: verify refuses"
  same_files km merged || fail "merge killed at rename $n, run again: not what one merge writes"
done
[ "$kills" -ge 9 ] || fail "merge was killed at $kills renames; it makes at least 9 (4 files, the list, 4 moves)"

finish
