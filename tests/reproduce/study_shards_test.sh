#!/usr/bin/env bash
# Study shards on one machine (spec/algorithms.md O11, ctest label "reproduce"): for the
# sensitivity, robustness, mechanism, stochastic and scale studies, N shards side by side into one folder and the
# finishing pass (the same command without --shard) leave every file byte for byte as one
# unsharded run does (the empty lock files apart), for N = 1, 2 and 3; a shard writes no table;
# the locks: the finishing pass is refused while a shard runs, the same shard twice is refused, a
# point whose lock is held is left to its holder; a bad --shard is one line and exit 2.
# Usage: study_shards_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR (tests/data)
set -u
# shellcheck source=study_script_lib.sh
source "$(dirname "$0")/study_script_lib.sh"

COMMON=(--figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" --spec "$SPEC" --seeds 0-4 --power-replicates 50
        --threads 1)
sens() { "$BIN" sensitivity run --plan "$DATA/plans/tiny_sensitivity.toml" "${COMMON[@]}" "$@"; }
robust() { "$BIN" robustness run --plan "$REPRO/robustness.toml" "${COMMON[@]}" --triples 2 "$@"; }
mech() { "$BIN" mechanism run --plan "$DATA/plans/tiny_mechanism.toml" "${COMMON[@]}" "$@"; }
# The stochastic study (Y5) with stochastic_test.sh's small plan.
printf '%s\n' 'slips = [0, 0.2]' 'bootstrap = 200' 'power_replicates = 10' 'quiet = "20-80"' '[[alarm]]' 'agent = "dae"' \
  'twin = "q_tmin0.05"' '[figure]' 'agents = ["rbe", "rbdae"]' >"$WORK/stochastic.toml"
stoch() { "$BIN" stochastic run --plan "$WORK/stochastic.toml" "${COMMON[@]}" "$@"; }
# The scale study (Y6) on its test's small plan (its seeds are the plan's).
scl() {
  "$BIN" scale run --plan "$DATA/plans/tiny_scale.toml" --figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" \
    --spec "$SPEC" --power-replicates 50 --threads 1 "$@"
}
same() {  # A B WHAT: every file equal but the lock files
  local d
  d=$(diff -r --exclude='.twofacets-*.lock' "$1" "$2" 2>&1)
  [ -z "$d" ] && ok "$3" || fail "$3: $(echo "$d" | head -3)"
}
# The commands record their --out, so every run writes into ./out from a folder of its own.
in_dir() { mkdir -p "$1" && (cd "$1" && shift && "$@"); }

# Shard counts per study (the sensitivity study, a search after its grid, 1 and 3).
declare -A counts=([sens]="1 3" [robust]="2" [mech]="3" [stoch]="2" [scl]="2")
for study in sens robust mech stoch scl; do
  in_dir "$study-whole" "$study" --out out >/dev/null 2>&1 || fail "$study: the unsharded run failed"
  for n in ${counts[$study]}; do
    d=$study-$n
    pids=()
    for ((i = 0; i < n; i++)); do
      in_dir "$d" "$study" --out out --shard "$i/$n" >/dev/null 2>"$d-err$i.txt" &
      pids+=($!)
    done
    for ((i = 0; i < n; i++)); do
      wait "${pids[i]}" || fail "$study shard $i/$n: exit $? ($(tail -1 "$d-err$i.txt"))"
      grep -q "^[a-z]* --shard $i/$n: points: " "$d-err$i.txt" || fail "$study shard $i/$n: no closing line"
    done
    ls "$d/out"/*.csv >/dev/null 2>&1 && fail "$study: a shard wrote the study's tables ($(ls "$d/out"/*.csv))"
    in_dir "$d" "$study" --out out >/dev/null 2>"$d-finish.txt" || fail "$study: finishing pass after $n shards failed"
    same "$study-whole" "$d" "$study: $n shard(s) and the finishing pass equal the unsharded run ($(find "$d/out" -type f ! -name '.twofacets-*.lock' | wc -l) files)"
  done
done
# The shards did the work: with 3 shards the sensitivity's finishing pass found every one-at-a-time point.
[ "$(grep -c 'found in' sens-3-finish.txt)" -ge 4 ] && ok "sensitivity: the finishing pass reused the shards' points" ||
  fail "sensitivity finishing pass: $(grep -c 'found in' sens-3-finish.txt) points found"

# Locks (O11 with O8): a shard holds the study lock shared.
mkdir -p locks/out
flock -s locks/out/.twofacets-study.lock sleep 30 &
holder=$!
sleep 0.2
in_dir locks sens --out out >/dev/null 2>locks-err.txt
rc=$?
[ $rc -eq 1 ] && grep -q 'twofacets-study.lock is held' locks-err.txt && ok "the finishing pass is refused while a shard runs (exit 1)" ||
  fail "finishing pass beside a shard: exit $rc, $(cat locks-err.txt)"
in_dir locks sens --out out --shard 1/2 >/dev/null 2>&1 && ok "a shard runs beside another shard" || fail "a shard beside a shard was refused"
kill $holder
flock -x locks/out/.twofacets-study-shard-0-of-2.lock sleep 30 &
holder=$!
sleep 0.2
in_dir locks sens --out out --shard 0/2 >/dev/null 2>locks-err.txt
rc=$?
[ $rc -eq 1 ] && grep -q 'shard 0/2 of this study is already running' locks-err.txt && ok "the same shard twice is refused (exit 1)" ||
  fail "the same shard twice: exit $rc, $(cat locks-err.txt)"
kill $holder
# A point whose lock is held (a shard of another N computing it) is left, and nothing is written into it.
mkdir -p point/out/default
flock -x point/out/default/.twofacets-point.lock sleep 30 &
holder=$!
sleep 0.2
in_dir point sens --out out --shard 0/1 >/dev/null 2>point-err.txt || fail "shard 0/1 beside a held point: $(tail -1 point-err.txt)"
grep -q 'default: left to another shard' point-err.txt && [ ! -e point/out/default/claims.csv ] &&
  grep -q ' 3 computed, 0 found complete, 1 left' point-err.txt && ok "a point whose lock is held is left to its holder" ||
  fail "held point: $(cat point-err.txt)"
kill $holder
wait 2>/dev/null
in_dir point sens --out out >/dev/null 2>&1 || fail "finishing pass after the held point"
same sens-whole point "after a left point the finishing pass equals the unsharded run"

# A point that may be a copy of another (the confirmation's best of the reading it equals) waits
# for that one: copied or computed, its claims.json differs, and the unsharded run copies it.
mkdir -p copy/out/confirm/A4-w0.1
flock -x copy/out/confirm/A4-w0.1/.twofacets-point.lock sleep 30 &
holder=$!
sleep 0.2
in_dir copy sens --out out --shard 0/1 >/dev/null 2>copy-err.txt || fail "shard 0/1 beside a held confirmation point"
grep -q 'confirm/best: left to another shard' copy-err.txt && ok "a point that may be copied from an incomplete one is left" ||
  fail "confirm/best beside an incomplete confirm/A4-w0.1: $(grep 'confirm/best' copy-err.txt)"
kill $holder
wait 2>/dev/null
in_dir copy sens --out out >/dev/null 2>&1 || fail "finishing pass after the held confirmation point"
same sens-whole copy "after it the finishing pass equals the unsharded run"

for bad in 2/2 x/3 1/0 -1/2; do
  expect_error "shard $bad: " "--shard $bad is refused" sens --out bad --shard "$bad"
done
[ "$failures" -eq 0 ] && echo "study_shards_test: all passed"
[ "$failures" -eq 0 ]
