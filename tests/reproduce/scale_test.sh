#!/usr/bin/env bash
# `twofacets scale run`, `scale tex` and `maze generate --size` end to end (ctest label
# "reproduce"; issue 15 item 3) on tests/data/plans/tiny_scale.toml (sides 7 and 15, 2 triples of
# 3 seeds): the tables, the claims, measures recomputed from plain `twofacets run`s on the same
# maze, resumption, --threads invariance, the small set and the report's files. The refusals
# are tests/cli/scale_cli_test.sh.
# Usage: scale_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR (tests/data)
set -u
# shellcheck source=study_script_lib.sh
source "$(dirname "$0")/study_script_lib.sh"

PLAN=$DATA/plans/tiny_scale.toml
scale() { "$BIN" scale run --plan "$PLAN" --figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" --spec "$SPEC" \
  --power-replicates 100 "$@"; }

scale --out sc --threads 2 >out.txt 2>err.txt || fail "scale failed: $(tail -1 err.txt)"
"$BIN" verify sc/runs.csv sc/summary.csv sc/claims.csv >/dev/null 2>&1 && ok "the tables' seals check" ||
  fail "verify: $("$BIN" verify sc/runs.csv sc/summary.csv sc/claims.csv 2>&1 | tail -1)"
pairs=10  # the figures plan's (scenario, agent) pairs: S1 and S2 with five agents each
n=$(rows sc/runs.csv | wc -l)
[ "$n" -eq $((2 * (2 * 3) * pairs)) ] && ok "runs.csv: 2 sides x 2 triples x 3 seeds x $pairs pairs" || fail "runs.csv has $n rows"
[ "$(head -1 sc/summary.csv)" = "side,scenario,agent,measure,runs,mean,low,high" ] || fail "summary.csv header"
[ "$(rows sc/summary.csv | wc -l)" -eq $((2 * pairs * 4)) ] && ok "summary.csv: 4 measures per side and pair" ||
  fail "summary.csv has $(rows sc/summary.csv | wc -l) rows"
rows sc/summary.csv | awk -F, '$5 != 6 || $7 > $6 || $8 < $6 {bad=1} END {exit bad}' && ok "6 runs a band, low <= mean <= high" ||
  fail "a band is off: $(rows sc/summary.csv | awk -F, '$5 != 6 || $7 > $6 || $8 < $6' | head -1)"
ids=$(rows sc/claims.csv | cut -d, -f1 | paste -sd' ')
[ "$ids" = "Z1-15 Z2-15" ] && ok "claims.csv: $ids" || fail "claims.csv claims: $ids"
# claims.csv by column name (statements are quoted and may hold commas).
col() { python3 -c "import csv,sys; print('\n'.join(r[sys.argv[1]] for r in csv.DictReader(l for l in open('sc/claims.csv') if not l.startswith('#'))))" "$1"; }
col family | grep -v '^scale$' && fail "a claim outside family scale" || ok "family scale"
# The unit is the maze (issue 21 item 9): n_seeds counts the units, 2 triples, the agents paired
# by them, the estimand the mean over mazes of each maze's restricted mean.
col n_seeds | grep -qv '^2$' && fail "n_seeds is not 2 (mazes)" || ok "n_seeds 2 (mazes)"
col unit | grep -qv '^maze$' && fail "a scale claim's unit is not the maze" || ok "unit maze"
col pairing | grep -qv '^paired$' && fail "a scale claim is not paired by maze" || ok "paired by maze"
col estimand | grep -qv '^mean$' && fail "a scale claim's estimand is not the mean" || ok "estimand mean (of restricted means)"
# The effect is the mean over mazes of the difference of the per-maze means, from runs.csv.
want=$(rows sc/runs.csv | awk -F, '$1 == 15 && $3 == "S2" && ($4 == "rbe" || $4 == "dae") {
    s[$4 "," $2] += $9; n[$4 "," $2]++ }
    END { d = 0; for (k = 0; k < 2; k++) d += s["rbe," k] / n["rbe," k] - s["dae," k] / n["dae," k]; printf "%.6f", d / 2 }')
got=$(col effect | head -1)
python3 -c "import sys; sys.exit(abs(float('$got') - float('$want')) > 1e-6)" && ok "Z1-15's effect from runs.csv ($want)" ||
  fail "Z1-15's effect $got, from runs.csv $want"
for k in 0 1; do
  "$BIN" maze check-triple sc/mazes/15/$k >/dev/null 2>err.txt || fail "check-triple 15/$k: $(cat err.txt)"
done
ok "the study's triples pass check-triple"

# One pair's measures from a plain run on the same maze and protocol (Y6: side 15 gives cap
# 22959, 429 epochs, the change at 172), computed here with awk.
len() { "$BIN" maze check "$1" | sed 's/.*shortest path \([0-9]*\) steps/\1/'; }
T=sc/mazes/15/1
L1=$(len $T/M1.maze) L2=$(len $T/M2.maze) L3=$(len $T/M3.maze)
P=(--set epoch.cap=22959 --set epoch.count=429 --set maze.change_epoch=172 --seeds 0-2 --spec "$SPEC" --threads 1)
for a in dae rbe q_tmin1.5; do
  "$BIN" run --scenario S1 --agent $a --set maze.before=$T/M1.maze --set maze.after=$T/M2.maze "${P[@]}" --out r1$a 2>/dev/null ||
    fail "run S1 $a"
done
"$BIN" run --scenario S2 --agent rbe --set maze.before=$T/M1.maze --set maze.after=$T/M3.maze "${P[@]}" --out r2 2>/dev/null ||
  fail "run S2 rbe"
# epochs.csv: scenario,agent,seed,epoch,maze,steps,... ; adaptation from epoch 172 on.
readapt() { grep -v '^#' "r1$1/epochs.csv" | awk -F, -v lim="$(echo "1.5 * $L2" | bc)" 'NR > 1 && $4 >= 172 {
    if (!($3 in done)) { run[$3] = ($6 <= lim) ? run[$3] + 1 : 0; if (run[$3] == 3) { done[$3] = $4 - 2 - 172 + 1 } } }
    END { for (s = 0; s <= 2; s++) print s "," ((s in done) ? done[s] : 429 - 172 + 2) }'; }
# S2: the epoch of the first step onto the opened cell is not in epochs.csv, but an epoch
# shorter than M1's path must go through it, so it can come no later than the first such epoch;
# and the records (final steps) are the plain run's.
shorter() { grep -v '^#' r2/epochs.csv | awk -F, -v lim=$((L1 - 1)) 'NR > 1 && $4 >= 172 {
    if (!($3 in done) && $6 <= lim) done[$3] = $4 - 172 + 1 }
    END { for (s = 0; s <= 2; s++) print s "," ((s in done) ? done[s] : 429 - 172 + 2) }'; }
final() { grep -v '^#' r2/epochs.csv | awk -F, -v l3="$L3" 'NR > 1 && $4 >= 388 { sum[$3] += $6; n[$3]++ }
    END { for (s = 0; s <= 2; s++) printf "%d,%.9f\n", s, sum[s] / n[s] / l3 }'; }
for a in dae rbe q_tmin1.5; do
  want1=$(readapt $a | paste -sd' ')
  got1=$(rows sc/runs.csv | awk -F, -v a=$a '$1 == 15 && $2 == 1 && $3 == "S1" && $4 == a {print $5 "," $9}' | paste -sd' ')
  [ -n "$want1" ] && [ "$want1" = "$got1" ] && ok "S1 $a re-adaptation epochs from epochs.csv" ||
    fail "S1 $a: runs.csv $got1, epochs.csv $want1"
done
got2=$(rows sc/runs.csv | awk -F, '$1 == 15 && $2 == 1 && $3 == "S2" && $4 == "rbe" {print $5 "," $9}')
bad=$(join -t, <(echo "$got2") <(shorter) | awk -F, '$2 > $3')
[ -n "$got2" ] && [ -z "$bad" ] && ok "S2 rbe: the short cut is entered no later than the first shorter epoch" ||
  fail "S2 rbe: runs.csv $got2, first epoch shorter than M1 $(shorter | paste -sd' ')"
want3=$(final | paste -sd' ')
got3=$(rows sc/runs.csv | awk -F, '$1 == 15 && $2 == 1 && $3 == "S2" && $4 == "rbe" {printf "%d,%.9f\n", $5, $11}' | paste -sd' ')
[ "$want3" = "$got3" ] && ok "S2 rbe final steps ratio from epochs.csv (the traced run's records are the plain run's)" ||
  fail "S2 rbe final steps: runs.csv $got3, epochs.csv $want3"
rows sc/runs.csv | awk -F, -v a="$L1" -v b="$L3" '$1 == 15 && $2 == 1 && $3 == "S2" && ($6 != a || $7 != b) {bad=1} END {exit bad}' &&
  ok "shortest paths recorded ($L1 before, $L3 after)" || fail "shortest paths in runs.csv"

# Resumption: every point is found, the tables are the same bytes; --threads changes nothing.
cp sc/summary.csv sum.before && cp sc/claims.csv claims.before
scale --out sc --threads 2 >/dev/null 2>err.txt || fail "second scale failed"
grep -q "computed" err.txt && fail "a point was recomputed on resume" || ok "resumed: no point recomputed"
cmp -s sc/summary.csv sum.before && cmp -s sc/claims.csv claims.before && ok "same bytes after resuming" ||
  fail "tables changed on resume"
scale --out sc1 --threads 1 >/dev/null 2>&1 || fail "scale --threads 1"
for f in runs.csv summary.csv claims.csv; do cmp -s sc/$f sc1/$f || fail "$f differs with --threads 1"; done
ok "--threads 1 gives the same tables"

# The small set: one triple of each side, its own seeds.
scale --out st --seeds test >/dev/null 2>&1 || fail "scale --seeds test"
[ "$(rows st/runs.csv | wc -l)" -eq $((2 * 2 * pairs)) ] && ok "--seeds test: 1 triple x 2 seeds a side" ||
  fail "--seeds test: $(rows st/runs.csv | wc -l) runs"

# The report's files.
"$BIN" scale tex --plan "$PLAN" --study sc --figures "$REPRO/figures.toml" --legends "$REPRO/../report/legends.toml" \
  --spec "$SPEC" --out gen 2>err.txt || fail "scale tex: $(cat err.txt)"
grep -q 'tfdef{scale}{Z1-15-verdict}' gen/scale.tex && grep -q 'tfdef{scale}{15-cap}{22959}' gen/scale.tex &&
  ok "scale.tex defines the verdicts and the protocol" || fail "scale.tex: $(head -5 gen/scale.tex)"
[ "$(grep -c '\\\\$' gen/scale-table.tex)" -eq 2 ] && ok "scale-table.tex: 2 rows" || fail "scale-table.tex rows"
grep -q '^\$P6 << EOD' gen/fig/scale-panels.gp && grep -q '^labels_S2\[5\] = ' gen/fig/scale-panels.gp &&
  ok "the figure's data blocks and labels" || fail "scale-panels.gp: $(head -5 gen/fig/scale-panels.gp)"

# maze generate --size and check-triple.
"$BIN" maze generate --size 15 --count 2 --seed 1 --out g --spec "$SPEC" 2>/dev/null || fail "maze generate --size 15"
for m in M1 M2 M3; do
  cmp -s <(grep -v '^;' g/0/$m.maze) <(grep -v '^;' sc/mazes/15/0/$m.maze) || fail "generate --size 15 triple 0 $m differs from the study's"
done
ok "maze generate --size 15 draws the study's triples"
[ "$failures" -eq 0 ] && echo "scale_test: all passed" || { echo "scale_test: $failures failure(s)"; exit 1; }
