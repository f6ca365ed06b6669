#!/usr/bin/env bash
# The sweep and merge commands end to end (ctest label "reproduce"): a whole sweep, the same
# sweep in 3 shards, one stopped after 4 chunks and one killed with SIGKILL, each resumed,
# must leave byte-identical chunk files and merged epochs.csv, equal to what `twofacets run`
# writes; merge must refuse (exit 2, one line naming the pair and the seed, or the chunk whose
# seal is broken) a missing, duplicated, extra or short seed. tests/integrity_test.sh has the
# cases of damaged and mixed files, locks and interrupted writes.
# Usage: sweep_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR (tests/data)
set -u
BIN=$(realpath "$1")
SPEC=$(realpath "$2")
REPRO=$(realpath "$3")
DATA=$(realpath "$4")
PLAN=$DATA/plans/tiny.toml
FIGURES=$REPRO/figures.toml
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 1
# 30 epochs with the change at 16 keep the test fast and still cross the maze change.
SHORT=(--set epoch.count=30 --set maze.change_epoch=16)
PAIRS=(S1/q_tmin0.05 S2/rbdae)
failures=0

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
ok() { echo "ok: $*"; }

sweep() { "$BIN" sweep --spec "$SPEC" "$@"; }
merge() { "$BIN" merge --spec "$SPEC" "$@"; }

# Same chunk files and merged files; manifests differ (they record the command line).
same_tree() {
  diff -r -x manifest.json -x '*.tmp.*' -x '.twofacets-*' "$1" "$2" >/dev/null
}

# expect_merge_error DIR PATTERN WHAT [merge args...]: exit status 2 and one line matching PATTERN.
expect_merge_error() {
  local dir=$1 pattern=$2 what=$3
  shift 3
  merge --plan "$PLAN" --out "$dir" "$@" 2>err.txt
  local rc=$?
  if [ "$rc" -ne 2 ]; then fail "$what: merge exit status $rc, expected 2"; return; fi
  if [ "$(wc -l <err.txt)" -ne 1 ]; then fail "$what: message is not one line: $(cat err.txt)"; return; fi
  if ! grep -Eq -- "$pattern" err.txt; then fail "$what: message '$(cat err.txt)' does not match '$pattern'"; return; fi
  ok "$what: $(cat err.txt)"
}

# --- the reference: one uninterrupted sweep, merged, and `twofacets run` for each pair ----
sweep --plan "$PLAN" --out whole --threads 2 "${SHORT[@]}" 2>/dev/null || fail "whole sweep"
merge --plan "$PLAN" --out whole 2>/dev/null || fail "merge of the whole sweep"
for pair in "${PAIRS[@]}"; do
  "$BIN" run --spec "$SPEC" --scenario "${pair%/*}" --agent "${pair#*/}" --seeds 0-19 --threads 2 \
    "${SHORT[@]}" --out "run/$pair" || fail "run $pair"
  if cmp -s "run/$pair/epochs.csv" "whole/$pair/epochs.csv"; then ok "merged $pair == twofacets run"
  else fail "merged $pair differs from twofacets run"; fi
  n=$(ls "whole/$pair/chunks" | grep -c '\.csv$')
  [ "$n" -eq 7 ] || fail "$pair: $n chunk files, expected 7"
  [ "$(ls "whole/$pair/chunks" | grep -c '\.csv\.seal$')" -eq 7 ] || fail "$pair: not one seal file a chunk (O5a)"
done

# --- one thread gives the same bytes as two ----------------------------------------------
sweep --plan "$PLAN" --out one --threads 1 "${SHORT[@]}" 2>/dev/null && merge --plan "$PLAN" --out one 2>/dev/null \
  || fail "one-thread sweep"
if same_tree whole one; then ok "threads 1 == threads 2"; else fail "threads 1 differs from threads 2"; fi

# --- 3 shards, one after another, give the same files -------------------------------------
for i in 0 1 2; do
  sweep --plan "$PLAN" --out shards --shard "$i/3" --threads 2 "${SHORT[@]}" 2>/dev/null || fail "shard $i/3"
done
n=$(find shards -name '*.csv' | wc -l)
[ "$n" -eq 14 ] || fail "3 shards wrote $n chunk files, expected 14"
merge --plan "$PLAN" --out shards 2>/dev/null || fail "merge of the shards"
if same_tree whole shards; then ok "3 shards == whole sweep"; else fail "3 shards differ from the whole sweep"; fi
# A shard alone leaves seeds missing; merge says which.
sweep --plan "$PLAN" --out oneshard --shard 1/3 "${SHORT[@]}" 2>/dev/null || fail "shard 1/3 alone"
expect_merge_error oneshard 'S1/q_tmin0\.05: seed 0 is missing' "merge of one shard of three"

# --- stopped after 4 chunks (deterministic interruption), then resumed ---------------------
sweep --plan "$PLAN" --out stopped --threads 2 --stop-after-chunks 4 "${SHORT[@]}" 2>/dev/null
rc=$?
[ "$rc" -eq 3 ] || fail "--stop-after-chunks 4: exit status $rc, expected 3"
n=$(find stopped -name '*.csv' | wc -l)
[ "$n" -eq 4 ] || fail "--stop-after-chunks 4 left $n chunk files"
sweep --plan "$PLAN" --out stopped --threads 2 "${SHORT[@]}" 2>resume.txt || fail "resume after stop"
grep -q "10 computed now" resume.txt || fail "resume recomputed more than the 10 missing chunks: $(cat resume.txt)"
merge --plan "$PLAN" --out stopped 2>/dev/null || fail "merge after stop and resume"
if same_tree whole stopped; then ok "stopped + resumed == whole sweep"; else fail "stopped + resumed differs"; fi
# Nothing left to do: a third run computes nothing and changes no file.
sweep --plan "$PLAN" --out stopped "${SHORT[@]}" 2>again.txt || fail "sweep of a finished folder"
grep -q "0 computed now" again.txt || fail "a finished sweep recomputed chunks: $(cat again.txt)"

# --- a damaged chunk is computed again ----------------------------------------------------
cp -r whole damaged
chunk=damaged/S2/rbdae/chunks/0000006-0000008.csv
head -n 40 "$chunk" >cut.csv && mv cut.csv "$chunk"
sweep --plan "$PLAN" --out damaged "${SHORT[@]}" 2>damaged.txt || fail "sweep over a damaged chunk"
grep -q "0000006-0000008.csv: .*computing it again" damaged.txt || fail "no notice of the damaged chunk"
grep -q "1 computed now" damaged.txt || fail "damaged chunk: $(cat damaged.txt)"
merge --plan "$PLAN" --out damaged 2>/dev/null || fail "merge after repair"
if same_tree whole damaged; then ok "damaged chunk recomputed == whole sweep"; else fail "repaired sweep differs"; fi

# --- killed with SIGKILL after its first chunk, then resumed (full 200 epochs, 1 thread,
# so the sweep is still running when the first file appears) -------------------------------
# The binary itself in the background: `sweep ... &` would fork a subshell for the function,
# and kill -9 would kill that subshell and leave the sweep running.
"$BIN" sweep --spec "$SPEC" --plan "$PLAN" --out killed --threads 1 2>/dev/null &
pid=$!
for _ in $(seq 1 2000); do
  [ -n "$(find killed -name '*.csv' 2>/dev/null | head -n 1)" ] && break
  sleep 0.005
done
kill -9 "$pid" 2>/dev/null && interrupted=yes || interrupted=no
wait "$pid" 2>/dev/null
n=$(find killed -name '*.csv' | wc -l)
echo "killed: interrupted=$interrupted with $n of 14 chunk files"
sweep --plan "$PLAN" --out killed --threads 2 2>killed.txt || fail "resume after kill -9: $(cat killed.txt)"
merge --plan "$PLAN" --out killed 2>/dev/null || fail "merge after kill -9 and resume"
for pair in "${PAIRS[@]}"; do
  "$BIN" run --spec "$SPEC" --scenario "${pair%/*}" --agent "${pair#*/}" --seeds 0-19 --threads 2 \
    --out "run200/$pair" || fail "run $pair (200 epochs)"
  if cmp -s "run200/$pair/epochs.csv" "killed/$pair/epochs.csv"; then ok "killed + resumed $pair == twofacets run"
  else fail "killed + resumed $pair differs from twofacets run"; fi
done

# --- merge refuses what is not exactly the seeds ------------------------------------------
C=S1/q_tmin0.05/chunks
cp -r whole missing && rm "missing/$C/0000006-0000008.csv"
expect_merge_error missing 'merge S1/q_tmin0\.05: seed 6 is missing' "a deleted chunk"

# A chunk made by `run` is sealed with the same parameters, so merge reaches its seed checks.
cp -r whole duplicated
"$BIN" run --spec "$SPEC" --scenario S1 --agent q_tmin0.05 --seeds 4-4 "${SHORT[@]}" --out seed4 || fail "run seed 4"
cp seed4/epochs.csv "duplicated/$C/0000004-0000004.csv" && cp seed4/epochs.csv.seal "duplicated/$C/0000004-0000004.csv.seal"
expect_merge_error duplicated 'merge S1/q_tmin0\.05: seed 4 appears twice' "an overlapping chunk"

# Rows edited by hand break the chunk's seal (spec/algorithms.md O5): merge names the file.
cp -r whole appended
grep '^S1,q_tmin0.05,4,' "whole/$C/0000003-0000005.csv" >>"appended/$C/0000003-0000005.csv"
expect_merge_error appended "merge S1/q_tmin0\.05: appended/$C/0000003-0000005.csv: [0-9]+ lines before the seal, the seal says" \
  "a seed appended twice to its chunk"

cp -r whole extra
"$BIN" run --spec "$SPEC" --scenario S1 --agent q_tmin0.05 --seeds 20-20 "${SHORT[@]}" --out seed20 || fail "run seed 20"
cp seed20/epochs.csv "extra/$C/0000020-0000020.csv" && cp seed20/epochs.csv.seal "extra/$C/0000020-0000020.csv.seal"
expect_merge_error extra 'merge S1/q_tmin0\.05: seed 20 is outside the seed range 0-19' "an extra seed"
expect_merge_error whole 'merge S1/q_tmin0\.05: seed 10 is outside the seed range 0-9' "a narrower --seeds" --seeds 0-9
expect_merge_error whole 'merge S1/q_tmin0\.05: seed 20 is missing' "a wider --seeds" --seeds 0-20

cp -r whole short
head -n 85 "whole/$C/0000006-0000008.csv" >"short/$C/0000006-0000008.csv"
expect_merge_error short "merge S1/q_tmin0\.05: short/$C/0000006-0000008.csv: [0-9]+ lines before the seal, the seal says" "a chunk cut at a row"

cp -r whole cut
truncate -s -3 "cut/$C/0000006-0000008.csv.seal"
expect_merge_error cut "merge S1/q_tmin0\.05: cut/$C/0000006-0000008.csv: cut short" "a chunk cut inside its seal"

cp -r whole swapped
f="swapped/$C/0000009-0000011.csv"
{ head -n 3 "$f"; sed -n 5p "$f"; sed -n 4p "$f"; tail -n +6 "$f"; } >swap.csv && mv swap.csv "$f"
expect_merge_error swapped "merge S1/q_tmin0\.05: $f: the content does not match its seal" "epochs out of order"

cp -r whole stray && touch "stray/$C/notes.txt"
expect_merge_error stray 'merge S1/q_tmin0\.05: .*notes\.txt is not a chunk file' "a stray file"
cp -r whole tmpfile && echo partial >"tmpfile/$C/0000000-0000002.csv.tmp.12345"
merge --plan "$PLAN" --out tmpfile 2>/dev/null && ok "a left-over temporary file is ignored" \
  || fail "merge fails on a left-over temporary file"

expect_merge_error nothing 'merge S1/q_tmin0\.05: no .*manifest\.json' "a folder the sweep never ran"
mkdir -p empty && expect_merge_error empty 'merge S1/q_tmin0\.05: no .*manifest\.json' "an empty folder"

# --- a folder swept with other settings is not reused -------------------------------------
sweep --plan "$PLAN" --out whole --set epoch.count=30 --set maze.change_epoch=17 2>err.txt
rc=$?
if [ "$rc" -eq 2 ] && grep -q "maze.change_epoch" err.txt; then ok "other --set refused: $(cat err.txt)"
else fail "a sweep with other settings into a used folder: status $rc, $(cat err.txt)"; fi

# --- bad input: one line, exit 2 ----------------------------------------------------------
expect_input_error() {
  local pattern=$1 what=$2
  shift 2
  "$@" >/dev/null 2>err.txt
  local rc=$?
  if [ "$rc" -eq 2 ] && [ "$(wc -l <err.txt)" -eq 1 ] && grep -Eq -- "$pattern" err.txt; then ok "$what: $(cat err.txt)"
  else fail "$what: status $rc, '$(cat err.txt)'"; fi
}
sed 's/^agents = \["rbdae"\]/agents = ["rbdae", "rbx"]/' "$PLAN" >badpreset.toml
expect_input_error "badpreset\.toml:[0-9]+:[0-9]+: unknown agent preset 'rbx'" "unknown preset" \
  sweep --plan badpreset.toml --out bad
sed 's/^chunk_seeds = 3/chunk_size = 3/' "$PLAN" >badkey.toml
expect_input_error "badkey\.toml:[0-9]+:[0-9]+: unknown key 'chunk_size'" "unknown plan key" \
  sweep --plan badkey.toml --out bad
expect_input_error "badkey\.toml:[0-9]+:[0-9]+: unknown key 'chunk_size'" "unknown plan key (merge)" \
  merge --plan badkey.toml --out bad
expect_input_error "--shard 3/3: " "shard index too large" sweep --plan "$PLAN" --out bad --shard 3/3
expect_input_error "--shard x: " "malformed shard" sweep --plan "$PLAN" --out bad --shard x
expect_input_error "--seeds 9-2: " "bad seeds" sweep --plan "$PLAN" --out bad --seeds 9-2
expect_input_error "--seeds 9-2: " "bad seeds (merge)" merge --plan "$PLAN" --out bad --seeds 9-2
expect_input_error "--seeds 0-9999999: 10000000 seeds x 1000000 epochs is more than" \
  "a sweep whose merged epochs.csv could not be read back" \
  sweep --plan "$PLAN" --out bad --seeds 0-9999999 --set epoch.count=1000000
[ -e bad ] && fail "bad input created the output folder"

# --- the figures' plan itself: every pair runs and merges (test_seeds, 20 epochs) ----------
sweep --plan "$FIGURES" --out figures --seeds test --set epoch.count=20 --set maze.change_epoch=11 2>/dev/null \
  || fail "sweep of reproduce/figures.toml"
merge --plan "$FIGURES" --out figures --seeds test 2>/dev/null || fail "merge of reproduce/figures.toml"
n=$(find figures -name epochs.csv | wc -l)
[ "$n" -eq 10 ] && ok "figures.toml: 10 pairs merged" || fail "figures.toml: $n merged pairs, expected 10"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "all sweep tests passed"
