#!/usr/bin/env bash
# `twofacets sensitivity`, `robustness` and `maze generate` end to end (ctest label "reproduce"),
# at 5 seeds and 2 triples: the tables' formats, the default reading equal to `twofacets claims`
# on a sweep, resumption (nothing recomputed, same bytes), --threads invariance, and one-line
# errors with exit status 2 for bad flags and plan entries.
# Usage: studies_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR (tests/data)
set -u
# shellcheck source=study_script_lib.sh
source "$(dirname "$0")/study_script_lib.sh"

COMMON=(--figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" --spec "$SPEC" --seeds 0-4 --power-replicates 100)
sens() { "$BIN" sensitivity run --plan "$DATA/plans/tiny_sensitivity.toml" "${COMMON[@]}" "$@"; }
robust() { "$BIN" robustness run --plan "$REPRO/robustness.toml" "${COMMON[@]}" --triples 2 "$@"; }
# Two claims tables equal but for each row's family and role (a study labels its claims with its
# own family, exploratory: issue 21 item 9) and the seal's hash, which covers those labels; the
# seals' line counts and inputs (NAME.csv.seal, O5a) must agree.
unlabelled() { sed -E 's/,(paper|sensitivity|robustness),(confirmatory|exploratory),/,FAMILY,ROLE,/' "$1"; }
same_claims() {
  cmp -s <(unlabelled "$1") <(unlabelled "$2") && cmp -s <(sed 's/ sha256=.*//' "$1.seal") <(sed 's/ sha256=.*//' "$2.seal")
}



# --- sensitivity -------------------------------------------------------------------------
sens --out s1 --threads 2 >out.txt 2>err.txt || fail "sensitivity failed: $(tail -1 err.txt)"
[ "$(head -1 s1/readings.csv)" = "reading,ambiguity,label,settings,reproduced,not_reproduced,inconclusive" ] ||
  fail "readings.csv header"
ids=$(rows s1/readings.csv | cut -d, -f1 | paste -sd' ')
[ "$ids" = "default A2-zero A4-w0.1 A6-printed best" ] && ok "readings.csv rows: $ids" || fail "readings.csv rows: $ids"
grep -q '^A6-printed,A6,"detector test as printed in Figure 7, with a comma, and ""quotes""",detector.test=as-printed,' \
  s1/readings.csv && ok "labels are RFC 4180 quoted" || fail "label quoting: $(grep A6 s1/readings.csv)"
[ "$(head -1 s1/table.csv)" = "claim,default,A2-zero,A4-w0.1,A6-printed,best" ] && ok "table.csv columns" ||
  fail "table.csv header: $(head -1 s1/table.csv)"
# The studies evaluate the paper's family only (the textbook's claims carry family = "textbook").
claims=$(($(grep -c '^\[\[claim\]\]' "$SPEC/claims.toml") - $(grep -c '^family = "textbook"' "$SPEC/claims.toml")))
[ "$(($(rows s1/verdicts.csv | wc -l)))" -eq $((claims * 5)) ] && ok "verdicts.csv: $claims claims x 5 readings" ||
  fail "verdicts.csv has $(wc -l <s1/verdicts.csv) lines"
[ "$(head -1 s1/verdicts.csv)" = "claim,reading,verdict,effect,ci_low,ci_high,p_adjusted" ] || fail "verdicts.csv header"
# The counts in readings.csv are the verdicts of table.csv (table column k, readings.csv line k).
for col in 2 6; do
  n=$(rows s1/table.csv | cut -d, -f$col | grep -c '^reproduced$')
  r=$(sed -n "${col}p" s1/readings.csv | awk -F, '{print $(NF-2)}')
  [ "$n" = "$r" ] || fail "column $col: table.csv has $n reproduced, readings.csv $r"
done
grep -q "post hoc" out.txt && ok "the output says the best combination is post hoc" || fail "no post hoc note"
for d in default A2-zero best; do
  [ -f "s1/$d/claims.csv" ] && [ -f "s1/$d/manifest.json" ] || fail "s1/$d lacks claims.csv or manifest.json"
done
find s1 -name epochs.csv | grep -q . && fail "a study wrote epochs.csv" || ok "no epochs.csv written"

# Y1a: the defaults, the candidates and best again on the plan's [confirm] seeds 5-9.
[ "$(head -1 s1/confirm.csv)" = "reading,settings,seeds,exploratory_reproduced,reproduced,not_reproduced,inconclusive" ] ||
  fail "confirm.csv header: $(head -1 s1/confirm.csv)"
first=$(rows s1/confirm.csv | head -1 | cut -d, -f1) last=$(rows s1/confirm.csv | tail -1 | cut -d, -f1)
[ "$first" = default ] && [ "$last" = best ] && ok "confirm.csv: default first, best last" ||
  fail "confirm.csv rows: $(rows s1/confirm.csv | cut -d, -f1 | paste -sd' ')"
rows s1/confirm.csv | awk -F, '$3 != "5-9" {bad=1} END {exit bad}' && ok "confirmed on seeds 5-9" ||
  fail "confirm.csv seeds column: $(rows s1/confirm.csv | cut -d, -f3 | sort -u | paste -sd' ')"
# Its exploratory count is readings.csv's, reading by reading.
while IFS=, read -r id rest; do
  e=$(rows s1/readings.csv | grep "^$id," | awk -F, '{print $(NF-2)}')
  c=$(rows s1/confirm.csv | grep "^$id," | cut -d, -f4)
  [ "$e" = "$c" ] || fail "confirm.csv exploratory count of $id: $c, readings.csv $e"
done < <(rows s1/confirm.csv | cut -d, -f1 | sed 's/$/,/')
n=$(rows s1/confirm.csv | wc -l)
[ "$(rows s1/confirm-verdicts.csv | wc -l)" -eq $((claims * n)) ] && ok "confirm-verdicts.csv: $claims claims x $n" ||
  fail "confirm-verdicts.csv has $(rows s1/confirm-verdicts.csv | wc -l) rows"
grep -q 'confirmation on seeds 5-9' out.txt && ok "the output reports the confirmation" || fail "no confirmation in the output"
# The confirmed defaults are `twofacets claims` on a sweep of seeds 5-9.
"$BIN" sweep --plan "$REPRO/figures.toml" --spec "$SPEC" --out swc --seeds 5-9 2>/dev/null &&
  "$BIN" merge --plan "$REPRO/figures.toml" --spec "$SPEC" --out swc --seeds 5-9 2>/dev/null &&
  "$BIN" claims --results swc --claims "$SPEC/claims.toml" --family paper --spec "$SPEC" --out swc.csv --power-replicates 100 --no-mde ||
  fail "sweep/merge/claims of seeds 5-9 failed"
same_claims swc.csv s1/confirm/default/claims.csv && ok "confirmed defaults = twofacets claims on seeds 5-9" ||
  fail "confirmed defaults differ from twofacets claims on seeds 5-9"

# The default reading is `twofacets claims` on a sweep of the same seeds (without the MDE search,
# which the studies skip).
"$BIN" sweep --plan "$REPRO/figures.toml" --spec "$SPEC" --out sw --seeds 0-4 2>/dev/null &&
  "$BIN" merge --plan "$REPRO/figures.toml" --spec "$SPEC" --out sw --seeds 0-4 2>/dev/null &&
  "$BIN" claims --results sw --claims "$SPEC/claims.toml" --family paper --spec "$SPEC" --out sw.csv --power-replicates 100 --no-mde ||
  fail "sweep/merge/claims failed"
same_claims sw.csv s1/default/claims.csv && ok "default reading = twofacets claims on a sweep" ||
  fail "default reading differs from twofacets claims"
n=$(rows s1/default/claims.csv | wc -l)
[ "$n" -gt 0 ] && [ "$(grep -c ',sensitivity,exploratory,' s1/default/claims.csv)" -eq "$n" ] &&
  ok "a reading's claims are the sensitivity family's, exploratory" || fail "a reading's claims are labelled otherwise"

# Resumption: nothing recomputed, the same bytes.
cp -r s1 s1.before
sens --out s1 >/dev/null 2>err.txt || fail "resumed sensitivity failed"
[ "$(grep -c 'computed in' err.txt)" -eq 0 ] && ok "resume recomputes nothing" || fail "resume recomputed: $(grep computed err.txt)"
diff -r -x manifest.json s1.before s1 >/dev/null && ok "resumed outputs identical" || fail "resumed outputs differ"
# A reading whose manifest is gone is computed again, to the same verdicts.
rm s1/A4-w0.1/manifest.json
sens --out s1 >/dev/null 2>err.txt
grep -q 'A4-w0.1: .*computed in' err.txt && ok "a reading without manifest is recomputed" || fail "A4-w0.1 not recomputed"
cmp -s s1.before/A4-w0.1/claims.csv s1/A4-w0.1/claims.csv || fail "recomputed A4-w0.1 differs"

# --threads does not change a byte of the tables.
sens --out s2 --threads 1 >/dev/null 2>&1 || fail "sensitivity --threads 1 failed"
for f in readings.csv verdicts.csv table.csv search.csv confirm.csv confirm-verdicts.csv default/claims.csv best/claims.csv \
  confirm/best/claims.csv; do
  cmp -s "s1/$f" "s2/$f" || fail "$f differs between --threads 2 and 1"
done
ok "sensitivity tables identical across --threads"

# Errors.
expect_error '^twofacets: --threads -1: must be from 0 to 1024' "bad --threads" sens --out e1 --threads -1
expect_error '^twofacets: --seeds' "bad --seeds" "$BIN" sensitivity run --plan "$DATA/plans/tiny_sensitivity.toml" \
  --figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" --spec "$SPEC" --out e1 --seeds 9-2
expect_error '^twofacets: .*tiny_sensitivity.toml:[0-9]+:[0-9]+: the confirmation seeds 3-7 overlap the exploratory seeds 0-4' \
  "confirmation seeds that overlap" sens --out e3 --confirm-seeds 3-7
[ -e e3 ] && fail "an overlap left e3" || ok "an overlap writes nothing"
printf '[[reading]]\nid = "A1-x"\nambiguity = "A1"\nlabel = "l"\nset = ["temperature.reset=sometimes"]\n' >bad.toml
expect_error '^twofacets: bad.toml:[0-9]+:[0-9]+: reading A1-x' "bad value in a reading" \
  "$BIN" sensitivity run --plan bad.toml --figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" --spec "$SPEC" --out e2
[ -e e2/readings.csv ] && fail "a bad plan left readings.csv" || ok "a bad plan writes no table"

# --- robustness --------------------------------------------------------------------------
robust --out r1 >out.txt 2>err.txt || fail "robustness failed: $(tail -1 err.txt)"
[ "$(head -1 r1/triples.csv)" = "triple,shortest_M1,shortest_M2,shortest_M3,reproduced,not_reproduced,inconclusive" ] ||
  fail "triples.csv header"
[ "$(rows r1/triples.csv | cut -d, -f1 | paste -sd' ')" = "0 1 paper" ] && ok "triples.csv rows" ||
  fail "triples.csv rows: $(cat r1/triples.csv)"
grep -q '^paper,13,15,9,' r1/triples.csv && ok "the paper's triple has lengths 13, 15, 9" || fail "paper row"
[ "$(head -1 r1/shares.csv)" = "claim,triples,reproduced,not_reproduced,inconclusive,share,ci_low,ci_high" ] ||
  fail "shares.csv header"
[ "$(rows r1/shares.csv | wc -l)" -eq "$claims" ] && ok "shares.csv: one row per claim" || fail "shares.csv rows"
awk -F, 'NR > 1 && !/^#/ && ($2 != 2 || $3 + $4 + $5 != 2 || $7 > $6 || $6 > $8) {bad = 1} END {exit bad}' r1/shares.csv &&
  ok "shares add up and lie in their intervals" || fail "shares.csv inconsistent"
for k in 0 1; do
  for m in M1 M2 M3; do "$BIN" maze check "r1/mazes/$k/$m.maze" >/dev/null || fail "r1/mazes/$k/$m.maze invalid"; done
done
same_claims r1/paper/claims.csv s1/default/claims.csv && ok "paper triple = default reading (substitution is the identity)" ||
  fail "paper triple's claims differ from the default reading"
grep -q '"C7.threshold"' r1/0/manifest.json && ok "the substituted constants are in the manifest" ||
  fail "no substituted constants in r1/0/manifest.json"
# Each triple's claims.csv states the constants it tested (Y2's quoted texts), read back from its manifest.
for k in 0 1; do
  t7=$(grep -o '"C7.threshold": "[^"]*"' "r1/$k/manifest.json" | cut -d'"' -f4)
  s3=$(grep -o '"C3.optimal_steps": "[^"]*"' "r1/$k/manifest.json" | cut -d'"' -f4)
  m1=$(awk -F, -v k="$k" '$1 == k {print $2}' r1/triples.csv)
  grep -Eq "^C7,\"?[^\"]* below $t7 \(1\.2 x $m1\)\.\"?," "r1/$k/claims.csv" &&
    grep -Eq "^C3,\"?[^\"]* the new $s3-step path " "r1/$k/claims.csv" &&
    ok "triple $k's statements name its C7 threshold $t7 (1.2 x $m1) and C3 path $s3" ||
    fail "triple $k's statements do not name the constants tested: $(grep -E '^C(3|7),' "r1/$k/claims.csv" | cut -c1-120)"
done
"$BIN" maze generate --count 2 --seed 1 --out gen --spec "$SPEC" 2>/dev/null || fail "maze generate failed"
diff -r --exclude='.twofacets-*' gen r1/mazes >/dev/null && ok "maze generate writes the study's triples (generator_seed 1)" ||
  fail "maze generate differs from the robustness study's mazes"
"$BIN" maze generate --count 2 --seed 2 --out gen2 --spec "$SPEC" 2>/dev/null
diff -r gen gen2 >/dev/null && fail "seeds 1 and 2 generate the same triples" || ok "another seed, other triples"
robust --out r1 --threads 1 >/dev/null 2>err.txt || fail "resumed robustness failed"
[ "$(grep -c 'computed in' err.txt)" -eq 0 ] && ok "robustness resume recomputes nothing" || fail "robustness resume recomputed"
robust --out r2 --threads 1 >/dev/null 2>&1
for f in triples.csv shares.csv power.csv 1/claims.csv; do cmp -s "r1/$f" "r2/$f" || fail "$f differs across --threads"; done
ok "robustness tables identical across --threads"
expect_error '^twofacets: --triples -1' "bad --triples" "$BIN" robustness run --plan "$REPRO/robustness.toml" "${COMMON[@]}" \
  --out e3 --triples -1
expect_error '^twofacets: --count 0' "bad --count" "$BIN" maze generate --count 0 --seed 1 --out e4

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "all studies tests passed"
