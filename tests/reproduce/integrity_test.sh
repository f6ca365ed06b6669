#!/usr/bin/env bash
# Intermediate files that cannot be silently wrong (spec/algorithms.md O3-O8; issue 17): every
# damaged, mixed or relabelled chunk is refused by merge with one line naming it, and computed
# again by a resumed sweep; folders of two settings never mix; a second writer is refused; a
# command that writes several files writes all or none. Each case failed on the code before
# the seals (commit f45a59b). Usage: integrity_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR
set -u
BIN=$(realpath "$1")
SPEC=$(realpath "$2")
REPRO=$(realpath "$3")
DATA=$(realpath "$4")
PLAN=$DATA/plans/tiny.toml
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 1
SHORT=(--set epoch.count=30 --set maze.change_epoch=16)
OTHER=(--set epoch.count=30 --set maze.change_epoch=17)
C=S1/q_tmin0.05/chunks
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }
sweep() { "$BIN" sweep --spec "$SPEC" --plan "$PLAN" "$@"; }
merge() { "$BIN" merge --spec "$SPEC" --plan "$PLAN" "$@"; }
# Chunks and merged files; manifests record the command line, locks are empty.
same_tree() { diff -r -x manifest.json -x '*.tmp.*' -x '.twofacets-*' "$1" "$2" >/dev/null; }

# refused STATUS PATTERN WHAT CMD...: exit STATUS, one line on stderr matching PATTERN.
refused() {
  local want=$1 pattern=$2 what=$3
  shift 3
  "$@" >/dev/null 2>err.txt
  local rc=$?
  if [ "$rc" -ne "$want" ]; then fail "$what: exit status $rc, expected $want: $(cat err.txt)"; return 1; fi
  if [ "$(wc -l <err.txt)" -ne 1 ]; then fail "$what: not one line: $(cat err.txt)"; return 1; fi
  if ! grep -Eq -- "$pattern" err.txt; then fail "$what: '$(cat err.txt)' does not match '$pattern'"; return 1; fi
  ok "$what: $(cat err.txt)"
}
# edit_digit FILE LINE: one digit changed in place, the first of the line's steps (1 <-> 2).
edit_digit() {
  awk -F, -v OFS=, -v n="$2" 'NR == n { d = substr($6, 1, 1); $6 = (d == "1" ? "2" : "1") substr($6, 2) } 1' \
    "$1" >"$1.edit" && mv "$1.edit" "$1"
}
# A folder's state, to show that a refused command changed nothing.
state() { find "$1" -type f ! -name '.twofacets-*' -print0 | sort -z | xargs -0 sha256sum; }

sweep --out whole "${SHORT[@]}" 2>/dev/null && merge --out whole 2>/dev/null || fail "the reference sweep"

# --- edited, swapped, relabelled, truncated, duplicated chunks ------------------------------
# damaged NAME: a copy of the reference whose chunk 3-5 of S1/q_tmin0.05 the caller edits;
# merge must refuse it naming the chunk and leave epochs.csv as it was, and a resumed sweep
# must compute that chunk again and end equal to the reference.
f=0000003-0000005.csv
check_damaged() {
  local name=$1 pattern=$2
  local before
  before=$(state "$name")
  refused 2 "$name/$C/$f: $pattern" "merge refuses $name" merge --out "$name"
  [ "$(state "$name")" = "$before" ] || fail "$name: the refused merge changed files"
  sweep --out "$name" "${SHORT[@]}" 2>resume.txt || fail "$name: resume"
  grep -q "$f: .*computing it again" resume.txt || fail "$name: no notice of the damaged chunk: $(cat resume.txt)"
  grep -q "1 computed now" resume.txt || fail "$name: $(cat resume.txt)"
  merge --out "$name" 2>/dev/null || fail "$name: merge after the resume"
  same_tree whole "$name" && ok "$name: recomputed, equal to the reference" || fail "$name: differs after the resume"
}
edit_field() {  # NAME COLUMN: change one value of the chunk's 5th row in COLUMN (1-based)
  cp -r whole "$1"
  awk -F, -v OFS=, -v col="$2" 'NR == 5 { $col = ($col == "0" ? "1" : ($col == "1" ? "0" : $col "7")) } 1' \
    "whole/$C/$f" >"$1/$C/$f"
}
edit_field steps 6 && check_damaged steps "the content does not match its seal"
edit_field reached 7 && check_damaged reached "the content does not match its seal"
edit_field error 8 && check_damaged error "the content does not match its seal"
cp -r whole maze && sed '5s/,M1,/,M2,/' "whole/$C/$f" >"maze/$C/$f" && check_damaged maze "the content does not match its seal"
cp -r whole digit && edit_digit "digit/$C/$f" 7
[ "$(cmp -l "whole/$C/$f" "digit/$C/$f" | wc -l)" -eq 1 ] || fail "digit: the edit is not one digit"
check_damaged digit "the content does not match its seal"
# Two seeds' rows swapped: seed 3's block after seed 4's.
cp -r whole swapped
{ head -n 1 "whole/$C/$f"; grep '^S1,q_tmin0.05,4,' "whole/$C/$f"; grep '^S1,q_tmin0.05,3,' "whole/$C/$f"
  grep -e '^S1,q_tmin0.05,5,' -e '^#' "whole/$C/$f"; } >"swapped/$C/$f"
check_damaged swapped "the content does not match its seal"
cp -r whole duprow && sed '4p' "whole/$C/$f" >"duprow/$C/$f" && check_damaged duprow "[0-9]+ lines before the seal, the seal says"
cp -r whole truncated && head -c 2000 "whole/$C/$f" >"truncated/$C/$f" && check_damaged truncated "cut short"
cp -r whole atrow && head -n 40 "whole/$C/$f" >"atrow/$C/$f" && check_damaged atrow "[0-9]+ lines before the seal, the seal says"
# Another pair's chunk, relabelled to this pair (its rows then match the names) or as it is.
cp -r whole relabelled
sed 's/^S2,rbdae,/S1,q_tmin0.05,/' "whole/S2/rbdae/chunks/$f" >"relabelled/$C/$f"
check_damaged relabelled "the content does not match its seal"
cp -r whole foreign && cp "whole/S2/rbdae/chunks/$f" "whole/S2/rbdae/chunks/$f.seal" "foreign/$C/"
check_damaged foreign "made from other inputs than the sweep's parameters"

# --- chunks of another run's parameters ------------------------------------------------------
sweep --out other "${OTHER[@]}" 2>/dev/null || fail "the sweep with other settings"
cp -r whole mixed && cp "other/$C/$f" "other/$C/$f.seal" "mixed/$C/"
check_damaged mixed "made from other inputs than the sweep's parameters"
# Shards of two settings copied together: every foreign chunk is refused, never merged.
sweep --out sa --shard 0/2 "${SHORT[@]}" 2>/dev/null && sweep --out sb --shard 1/2 "${OTHER[@]}" 2>/dev/null \
  || fail "the two shards"
cp -n sb/$C/* sa/$C/ && cp -n sb/S2/rbdae/chunks/* sa/S2/rbdae/chunks/ || fail "copying the shards together"
refused 2 "made from other inputs than the sweep's parameters" "shards of two settings copied together" merge --out sa
# A folder whose manifests were lost: a sweep with other settings computes every chunk anew.
cp -r whole lost && find lost -name manifest.json -delete && rm lost/sweep.json
sweep --out lost "${OTHER[@]}" 2>lost.txt || fail "sweep into the folder with lost manifests"
grep -q "14 computed now" lost.txt && ok "lost manifests: every chunk of the other settings computed again" \
  || fail "lost manifests: $(tail -n 1 lost.txt)"
merge --out lost 2>/dev/null || fail "merge of the lost folder"
merge --out other 2>/dev/null || fail "merge of the other sweep"
same_tree other lost && ok "lost manifests: equal to a fresh sweep with its settings" || fail "lost manifests: mixed"

# --- two sweeps of other settings at once, and a second writer -------------------------------
# Each sweep stops after its first chunk (exit 3): the race is in claiming the folder, which
# both do first. Before the lock, both won about 4 times in 100.
both=0
for k in $(seq 1 200); do
  "$BIN" sweep --spec "$SPEC" --plan "$PLAN" --out race$k --stop-after-chunks 1 "${SHORT[@]}" 2>/dev/null & a=$!
  "$BIN" sweep --spec "$SPEC" --plan "$PLAN" --out race$k --stop-after-chunks 1 "${OTHER[@]}" 2>/dev/null & b=$!
  wait $a; ra=$?; wait $b; rb=$?
  { [ $ra -eq 3 ] || [ $ra -eq 0 ]; } && { [ $rb -eq 3 ] || [ $rb -eq 0 ]; } && both=$((both + 1))
  [ $ra -eq 2 ] && [ $rb -eq 2 ] && fail "race $k: both sweeps refused"
  rm -rf race$k
done
[ $both -eq 0 ] && ok "two sweeps of other settings at once: one refused, 200 of 200 times" \
  || fail "two sweeps of other settings at once both ran $both of 200 times"
# Shards that touch disjoint pairs still meet in OUT/sweep.json.
sweep --out disjoint --shard 0/14 "${SHORT[@]}" 2>/dev/null || fail "shard 0/14"
refused 2 "disjoint/(sweep|S1/q_tmin0\.05/manifest)\.json: this folder holds a sweep .*other" \
  "a shard of other settings touching another pair" sweep --out disjoint --shard 13/14 "${OTHER[@]}"
# The same sweep twice at once, and a merge during a sweep: refused, nothing changed. 1000 seeds,
# so that the sweep still runs when the merge starts (the plan's 20 took 0.3 s, 0.9 s under ASan,
# about the time the two checks take); it is killed after them.
"$BIN" sweep --spec "$SPEC" --plan "$PLAN" --out busy --threads 1 --seeds 0-999 2>/dev/null & pid=$!  # the binary, not a subshell
for _ in $(seq 1 2000); do [ -n "$(find busy -name '*.csv' 2>/dev/null | head -n 1)" ] && break; sleep 0.005; done
refused 1 "busy: shard 0/1 of a sweep is already running into this folder \(busy/\.twofacets-shard-0-of-1\.lock is held\)" \
  "a second sweep into a folder a sweep is writing" sweep --out busy --threads 1 --seeds 0-999
refused 1 "busy: a sweep is writing into this folder; merge after it has finished" "a merge during a sweep" merge --out busy
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
# Its lock died with it: the folder is free again.
sweep --out busy "${SHORT[@]}" --shard 0/1 2>/dev/null; rc=$?
[ $rc -eq 2 ] && ok "after the kill the folder is free (refused only for its other settings)" \
  || fail "after the kill: exit $rc"

# --- run: results are not overwritten silently, and both files or neither are written --------
R=(--scenario S1 --agent dae --spec "$SPEC" "${SHORT[@]}")
"$BIN" run "${R[@]}" --seeds 0-2 --out r 2>/dev/null || fail "run"
before=$(state r)
refused 2 "--out r: the folder already holds results \(epochs.csv and manifest.json\); pass --replace" \
  "run into a folder with results" "$BIN" run "${R[@]}" --seeds 0-3 --out r
[ "$(state r)" = "$before" ] || fail "the refused run changed r"
"$BIN" run "${R[@]}" --seeds 0-3 --out r --replace 2>/dev/null || fail "run --replace"
"$BIN" verify r 2>/dev/null && ok "run --replace: both files new and matching" || fail "run --replace left r inconsistent"
# A write that fails (a file size limit: EFBIG) leaves both old files.
before=$(state r)
( ulimit -f 8; trap '' XFSZ; exec "$BIN" run "${R[@]}" --seeds 0-9 --out r --replace ) >/dev/null 2>err.txt; rc=$?
[ $rc -eq 1 ] && [ "$(wc -l <err.txt)" -eq 1 ] && ok "a failed write: exit 1, $(cat err.txt)" \
  || fail "a failed write: exit $rc, $(cat err.txt)"
[ "$(state r)" = "$before" ] && ok "a failed write left both old files" || fail "a failed write changed r"
find r -name '.twofacets-staging.*' | grep -q . && fail "a failed write left its staging folder"
# The manifest of another run beside an epochs.csv is found by every reader.
"$BIN" run "${R[@]}" --seeds 0-4 --out r5 2>/dev/null || fail "run r5"
cp r5/manifest.json r/manifest.json
refused 2 "r/manifest.json: does not match r/epochs.csv" "a manifest that does not match its epochs.csv" \
  "$BIN" verify r

# --- merge and curves: every pair or none ---------------------------------------------------
cp -r whole partial
printf 'old\n' >partial/S1/q_tmin0.05/epochs.csv
edit_digit partial/S2/rbdae/chunks/0000018-0000019.csv 3
refused 2 "partial/S2/rbdae/chunks/0000018-0000019.csv: the content does not match its seal" \
  "merge with a damaged last pair" merge --out partial
[ "$(cat partial/S1/q_tmin0.05/epochs.csv)" = old ] && ok "merge wrote no pair" || fail "merge rewrote the first pair"
mkdir -p cv && "$BIN" curves "${SHORT[@]}" --results whole --out cv --replicates 20 --spec "$SPEC" 2>/dev/null || fail "curves"
printf 'old\n' >cv/S1/q_tmin0.05/curves.csv
cp -r whole cvbad && edit_digit cvbad/S2/rbdae/epochs.csv 2
refused 2 "cvbad/S2/rbdae/epochs.csv: the content does not match its seal" "curves with a damaged last pair" \
  "$BIN" curves "${SHORT[@]}" --results cvbad --out cv --replicates 20 --spec "$SPEC"
[ "$(cat cv/S1/q_tmin0.05/curves.csv)" = old ] && ok "curves wrote no pair" || fail "curves rewrote the first pair"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "all integrity tests passed"
