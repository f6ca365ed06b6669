#!/usr/bin/env bash
# Command-line tests of `twofacets run` under the time-step budget (ctest label unit; issue 14,
# spec/algorithms.md P5 and O9): steps.csv's header, rows, seal and manifest record for
# `--scenario blocking --agent dynaq --seeds 0-4`; verify accepting it and refusing an edited
# copy; the same file on one or two threads and for a sub-range of seeds; refusals with exit
# status 2 and one line on stderr (a change point past the budget, an unknown explore.rule from
# --set and from a preset file, a folder that holds steps.csv).
# Usage: tests/cli/textbook_cli_test.sh PATH_TO_TWOFACETS SPEC_DIR
set -u

. "$(dirname "$0")/cli_script_lib.sh"

# input_error NAME PATTERN ARGS...: `twofacets run ARGS... --out $tmp/NAME` must exit with 2,
# print exactly one line on stderr matching PATTERN and write neither steps.csv nor a manifest.
input_error() {
  local name=$1 pattern=$2
  shift 2
  timeout 60 "$bin" run "$@" --out "$tmp/$name" >"$tmp/$name.stdout" 2>"$tmp/$name.stderr"
  local status=$?
  [ "$status" -eq 2 ] || fail "$name: exit status $status, expected 2"
  local lines
  lines=$(wc -l <"$tmp/$name.stderr")
  [ "$lines" -eq 1 ] || fail "$name: $lines lines on stderr, expected 1: $(cat "$tmp/$name.stderr")"
  grep -q -- "$pattern" "$tmp/$name.stderr" || fail "$name: stderr does not match '$pattern': $(cat "$tmp/$name.stderr")"
  [ ! -e "$tmp/$name/steps.csv" ] || fail "$name: steps.csv was written"
  [ ! -e "$tmp/$name/manifest.json" ] || fail "$name: manifest.json was written"
}

# --- The run and its steps.csv ----------------------------------------------------------------
D=$tmp/D
if ! "$bin" run --scenario blocking --agent dynaq --seeds 0-4 --out "$D" >"$tmp/D.stdout" 2>"$tmp/D.stderr"; then
  fail "run blocking dynaq 0-4 failed: $(cat "$tmp/D.stderr")"
fi
csv=$D/steps.csv
[ -f "$csv" ] || { echo "FAIL: no steps.csv" >&2; exit 1; }
[ ! -e "$D/epochs.csv" ] || fail "epochs.csv written under the time-step budget"
[ -z "$(ls "$D" | grep -v -x -e steps.csv -e steps.csv.seal -e manifest.json)" ] || fail "stray files in the out folder: $(ls "$D")"
[ "$(head -n 1 "$csv")" = "scenario,agent,seed,step,cumulative_reward" ] || fail "header: $(head -n 1 "$csv")"
[ "$(wc -l <"$csv")" -eq 15001 ] || fail "$(wc -l <"$csv") lines, expected 1 + 5 x 3000"
# Every row: the scenario and agent, seeds 0-4 ascending, steps 1..3000 in order per seed, the
# cumulative reward from 0 or 1 at step 1 rising by 0 or 1 a step (at most one goal a step).
rows=$(awk -F, 'NR == 1 || /^#/ { next }
  { n++
    if (NF != 5 || $1 != "blocking" || $2 != "dynaq") { print "row " NR ": " $0; exit }
    if ($4 == 1) { if ($3 != expect_seed) { print "row " NR ": seed " $3 ", expected " expect_seed; exit }
                   expect_seed++; prev = 0 }
    else if ($4 != last_step + 1) { print "row " NR ": step " $4 " after " last_step; exit }
    d = $5 - prev
    if (d != 0 && d != 1) { print "row " NR ": cumulative_reward " $5 " after " prev; exit }
    last_step = $4; prev = $5; if ($4 == 3000) goals[$3] = $5 }
  END { if (n != 15000) print n " rows"; if (expect_seed != 5) print expect_seed " seeds"
        for (s = 0; s < 5; s++) if (goals[s] < 1) print "seed " s " never reached the goal" }' expect_seed=0 "$csv")
[ -z "$rows" ] || fail "steps.csv rows: $rows"
# The seal (O5, O5a): steps.csv is plain CSV, its seal the one line of steps.csv.seal, counting
# the CSV's lines, the SHA-256 of every byte before " sha256=" recomputed here.
grep -q '^#' "$csv" && fail "steps.csv holds a comment line (the seal belongs in steps.csv.seal)"
seal=$(cat "$csv.seal")
[[ $seal =~ ^#\ twofacets-seal\ v1\ lines=15001\ inputs=([0-9a-f]{64})\ sha256=([0-9a-f]{64})$ ]] ||
  fail "seal line: $seal"
inputs=${BASH_REMATCH[1]:-}
sha=${BASH_REMATCH[2]:-}
size=$(($(stat -c %s "$csv") + $(stat -c %s "$csv.seal")))
[ "$(cat "$csv" "$csv.seal" | head -c $((size - 73)) | sha256sum | cut -d' ' -f1)" = "$sha" ] || fail "the seal's sha256 is not that of the file"
# The manifest's record of steps.csv (O9): lines, inputs, sha256 as in the seal, seeds, budget.
m=$D/manifest.json
record=$(sed -n '/"outputs": {/,/^  }/p' "$m")
for want in '"steps.csv": {' '"lines": 15001,' "\"inputs\": \"$inputs\"," "\"sha256\": \"$sha\"," '"first": 0,' \
            '"last": 4' '"steps": 3000'; do
  grep -qF -- "$want" <<<"$record" || fail "manifest outputs lack $want: $record"
done
grep -q '"epochs.csv"' "$m" && fail "the manifest records an epochs.csv"
grep -q '"budget.steps": 3000' "$m" || fail "the manifest lacks budget.steps"
"$bin" verify "$D" >/dev/null 2>"$tmp/verify.stderr" || fail "verify refuses the run: $(cat "$tmp/verify.stderr")"

# A row edited after the run: verify refuses it (O5), exit 2, naming the file.
mkdir -p "$tmp/damaged" && cp "$csv" "$csv.seal" "$m" "$tmp/damaged/"
sed -i '3s/,0$/,1/' "$tmp/damaged/steps.csv"
"$bin" verify "$tmp/damaged" >/dev/null 2>"$tmp/damaged.stderr"
status=$?
[ "$status" -eq 2 ] || fail "verify of an edited steps.csv: exit status $status, expected 2"
grep -q "$tmp/damaged/steps.csv: the content does not match its seal" "$tmp/damaged.stderr" ||
  fail "verify of an edited steps.csv: $(cat "$tmp/damaged.stderr")"

# A sealed steps.csv of other seeds beside this run's manifest: verify checks it against the
# manifest (O9) and refuses it, exit 2, naming the file.
"$bin" run --scenario blocking --agent dynaq --seeds 5-6 --out "$tmp/other" >/dev/null 2>&1 || fail "run 5-6 failed"
mkdir -p "$tmp/mixed" && cp "$m" "$tmp/mixed/" && cp "$tmp/other/steps.csv" "$tmp/other/steps.csv.seal" "$tmp/mixed/"
"$bin" verify "$tmp/mixed" >/dev/null 2>"$tmp/mixed.stderr"
status=$?
[ "$status" -eq 2 ] || fail "verify of another run's steps.csv: exit status $status, expected 2"
grep -q "$tmp/mixed/" "$tmp/mixed.stderr" || fail "verify of another run's steps.csv: $(cat "$tmp/mixed.stderr")"
grep -q "results files (epochs.csv, steps.csv) with their manifests: intact" "$tmp/verify.stderr" &&
  grep -q " 1 results files" "$tmp/verify.stderr" || fail "verify did not count the run's steps.csv: $(cat "$tmp/verify.stderr")"

# The same file again, and on one thread (P4).
"$bin" run --scenario blocking --agent dynaq --seeds 0-4 --threads 1 --out "$tmp/D1" >/dev/null 2>&1 || fail "run --threads 1 failed"
cmp -s "$csv" "$tmp/D1/steps.csv" || fail "steps.csv differs on one thread"
# A sub-range is the same rows (each seed its own stream).
"$bin" run --scenario blocking --agent dynaq --seeds 3-4 --out "$tmp/D34" >/dev/null 2>&1 || fail "run 3-4 failed"
cmp -s <(grep -E '^blocking,dynaq,[34],' "$csv") <(grep -E '^blocking,dynaq,[34],' "$tmp/D34/steps.csv") ||
  fail "seeds 3-4 alone differ from seeds 3-4 of 0-4"

# --- Refusals ------------------------------------------------------------------------------------
input_error change_after 'budget.change_after.*must be at most budget.steps (3000)' \
  --scenario blocking --agent dynaq --seeds 0-4 --set budget.change_after=4000
grep -q -- '--set budget.change_after=4000' "$tmp/change_after.stderr" || fail "change_after: the flag is not named"
# P5: a key the protocol does not use is refused, not filed under another parameter hash (issue 23).
input_error change_after_no_budget '--set budget.change_after=5: budget.change_after = 5: stands for nothing without a time-step budget' \
  --scenario S1 --agent dae --seeds 0-1 --set budget.change_after=5
input_error epochs_under_budget '--set epoch.count=5: epoch.count = 5: stands for nothing under a time-step budget' \
  --scenario blocking --agent dynaq --seeds 0-1 --set epoch.count=5
input_error rule_set '--set explore.rule=softmax: explore.rule = softmax: expected boltzmann or epsilon_greedy' \
  --scenario blocking --agent dynaq --seeds 0-4 --set explore.rule=softmax
printf '# a preset with a selection rule that does not exist\n[explore]\nrule = "softmax"\n' >"$tmp/softmax.toml"
input_error rule_file "$tmp/softmax.toml:3:8: explore.rule = softmax: expected boltzmann or epsilon_greedy" \
  --scenario blocking --agent "$tmp/softmax.toml" --seeds 0-4
# A folder that holds steps.csv: refused, the files untouched; --replace replaces them.
before=$(sha256sum "$csv" "$m")
timeout 60 "$bin" run --scenario blocking --agent dynaq_plus --seeds 0-1 --out "$D" >"$tmp/again.stdout" 2>"$tmp/again.stderr"
status=$?
[ "$status" -eq 2 ] || fail "a run into a folder holding steps.csv: exit status $status, expected 2"
[ "$(wc -l <"$tmp/again.stderr")" -eq 1 ] || fail "refused folder: not one line: $(cat "$tmp/again.stderr")"
grep -q -- "--out $D: the folder already holds results (steps.csv and manifest.json); pass --replace" "$tmp/again.stderr" ||
  fail "refused folder: $(cat "$tmp/again.stderr")"
[ "$(sha256sum "$csv" "$m")" = "$before" ] || fail "the refused run changed the folder"
rm "$m"  # steps.csv alone is enough to refuse
timeout 60 "$bin" run --scenario blocking --agent dynaq_plus --seeds 0-1 --out "$D" >/dev/null 2>"$tmp/alone.stderr"
[ $? -eq 2 ] && grep -q '(steps.csv)' "$tmp/alone.stderr" || fail "steps.csv alone: $(cat "$tmp/alone.stderr")"
"$bin" run --scenario blocking --agent dynaq_plus --seeds 0-1 --out "$D" --replace >/dev/null 2>&1 || fail "--replace failed"
[ "$(grep -c '^blocking,dynaq_plus,' "$csv")" -eq 6000 ] || fail "--replace did not replace steps.csv"
grep -q '"agent": "dynaq_plus"' "$D/manifest.json" || fail "--replace did not write the new manifest"

finish
