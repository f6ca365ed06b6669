#!/usr/bin/env bash
# `twofacets textbook plan`, `textbook run` and `textbook tex` end to end (ctest label
# "reproduce", issue 14 item 4): reproduce/textbook.toml is read; on a small plan written here (both
# textbook mazes, Dyna-Q and Dyna-Q+, seeds 0-4 from `twofacets run`) the curves file has one row
# per agent and 10th step, a valid seal, a mean that never falls and equals the mean over seeds
# of steps.csv (recomputed here), and the band mean +- t(0.975, 4) se; the LaTeX counts the runs;
# bad input is refused with exit status 2 and one line: an unknown agent or a scenario without a
# time-step budget in the plan (at its file:line:col), a missing steps.csv, damaged curves.
# Usage: textbook_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR (tests/data)
set -u
# shellcheck source=study_script_lib.sh
source "$(dirname "$0")/study_script_lib.sh"
LEGENDS=$REPRO/../report/legends.toml

# The main plan reads, and names every pair of its scenarios and agents.
"$BIN" textbook plan --plan "$REPRO/textbook.toml" --legends "$LEGENDS" --spec "$SPEC" --out main >/dev/null 2>err.txt ||
  fail "textbook plan on reproduce/textbook.toml: $(cat err.txt)"
[ "$(sed -n 's/^TB_SEEDS := //p' main/textbook.mk)" = "0-99" ] && ok "main plan: seeds 0-99" || fail "main plan TB_SEEDS: $(cat main/textbook.mk)"
[ "$(sed -n 's/^TB_PAIRS := //p' main/textbook.mk | wc -w)" -eq 20 ] && ok "main plan: 20 pairs" || fail "main plan TB_PAIRS"

cat > plan.toml <<'TOML'
seeds = "0-4"
test_seeds = "0-1"
every = 10
scenarios = ["blocking", "shortcut"]
agents = ["dynaq", "dynaq_plus"]
[[figure]]
name = "blocking"
id = "8.4"
source = "section 8.3, Example 8.2"
caption = "Blocking"
scenario = "blocking"
[[figure.panel]]
title = "both"
agents = ["dynaq", "dynaq_plus"]
TOML
"$BIN" textbook plan --plan plan.toml --legends "$LEGENDS" --spec "$SPEC" --out gen >/dev/null 2>err.txt || fail "textbook plan: $(cat err.txt)"
[ "$(sed -n 's/^TB_PAIRS := //p' gen/textbook.mk)" = "blocking/dynaq blocking/dynaq_plus shortcut/dynaq shortcut/dynaq_plus" ] &&
  ok "textbook.mk pairs" || fail "textbook.mk: $(cat gen/textbook.mk)"
grep -q "^agent2 = 'dynaq_plus'" gen/fig/textbook-blocking-a.gp && grep -q "^change = 1000" gen/fig/textbook-blocking-a.gp &&
  ok "panel script" || fail "gen/fig/textbook-blocking-a.gp: $(cat gen/fig/textbook-blocking-a.gp)"

for s in blocking shortcut; do
  for a in dynaq dynaq_plus; do
    "$BIN" run --scenario $s --agent $a --seeds 0-4 --spec "$SPEC" --threads 2 --out r/$s/$a >/dev/null 2>err.txt ||
      fail "run $s $a: $(cat err.txt)"
  done
done
"$BIN" textbook run --plan plan.toml --results r --out r/textbook --spec "$SPEC" >/dev/null 2>err.txt ||
  fail "textbook run: $(cat err.txt)"
for s in blocking shortcut; do
  f=r/textbook/$s.csv
  "$BIN" verify "$f" >/dev/null 2>&1 && ok "$s.csv verifies" || fail "$s.csv does not verify"
  [ "$(head -1 "$f")" = "scenario,agent,first_seed,last_seed,step,mean,low,high" ] || fail "$s.csv header: $(head -1 "$f")"
  budget=$([ $s = blocking ] && echo 3000 || echo 6000)
  [ "$(rows "$f" | wc -l)" -eq $((2 * budget / 10)) ] && ok "$s.csv: $((budget / 10)) rows per agent" ||
    fail "$s.csv has $(rows "$f" | wc -l) rows"
  # Independent check: the mean and the t band at every 10th step from steps.csv itself.
  python3 - "$f" r/$s "$budget" <<'PY' && ok "$s.csv: mean and band recomputed from steps.csv, mean never falls" || fail "$s.csv: $(cat py.txt)"
import csv, math, sys
path, folder, budget = sys.argv[1], sys.argv[2], int(sys.argv[3])
T = 2.7764451051977987  # t quantile 0.975, 4 degrees of freedom
err = []
rows = [r for r in csv.DictReader(l for l in open(path) if not l.startswith('# twofacets-seal '))]
for agent in ('dynaq', 'dynaq_plus'):
    cum = {}
    for r in csv.DictReader(l for l in open(f'{folder}/{agent}/steps.csv') if not l.startswith('# twofacets-seal ')):
        cum.setdefault(int(r['step']), []).append(int(r['cumulative_reward']))
    mine = [r for r in rows if r['agent'] == agent]
    if [int(r['step']) for r in mine] != list(range(10, budget + 1, 10)): err.append(f'{agent}: steps')
    prev = -1.0
    for r in mine:
        v = cum[int(r['step'])]
        n = len(v); m = sum(v) / n
        sd = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1))
        mean, low, high = float(r['mean']), float(r['low']), float(r['high'])
        if n != 5 or (r['first_seed'], r['last_seed']) != ('0', '4'): err.append(f'{agent}: seeds')
        if abs(mean - m) > 1e-9 or abs(high - mean - T * sd / math.sqrt(n)) > 1e-6 * (1 + sd) or abs(mean - low - (high - mean)) > 1e-6:
            err.append(f"{agent} step {r['step']}: {mean} [{low}, {high}], expected {m} +- {T * sd / math.sqrt(n)}")
        if not (low <= mean <= high) or mean < prev: err.append(f"{agent} step {r['step']}: band or monotone")
        prev = mean
    if mine and float(mine[-1]['mean']) < 10: err.append(f'{agent}: fewer than 10 goals on average')
open('py.txt', 'w').write('; '.join(err[:3]))
sys.exit(1 if err else 0)
PY
done

"$BIN" textbook tex --plan plan.toml --legends "$LEGENDS" --results r --study r/textbook --out gen --spec "$SPEC" >/dev/null 2>err.txt ||
  fail "textbook tex: $(cat err.txt)"
grep -qF '\tfdef{tb}{runs}{20}' gen/textbook.tex && grep -qF '\tfdef{tb}{seeds}{0--4}' gen/textbook.tex &&
  ok "textbook.tex: 20 runs, seeds 0--4" || fail "textbook.tex: $(grep -F 'tb}{runs' gen/textbook.tex)"
grep -qF '\input{textbook-blocking-a}' gen/textbook-figure-1.tex && grep -qF '\label{fig:textbook-1}' gen/textbook-figure-1.tex &&
  ok "textbook-figure-1.tex" || fail "textbook-figure-1.tex: $(cat gen/textbook-figure-1.tex)"
# The paragraph quotes the curves' final means.
final=$(rows r/textbook/blocking.csv | awk -F, '$2 == "dynaq_plus" && $5 == 3000 {print $6}')
grep -F 'tb}{paragraph-1}' gen/textbook.tex | grep -qF "Dyna-Q+ $(printf '%.1f' "$final")" &&
  ok "the paragraph quotes Dyna-Q+'s mean at step 3000 ($final)" || fail "paragraph: $(grep -F 'paragraph-1' gen/textbook.tex)"

# Refusals: exit 2, one line.
sed 's/agents = \["dynaq", "dynaq_plus"\]$/agents = ["dynaq", "dyna_qq"]/' plan.toml > bad-agent.toml
expect_error '^twofacets: bad-agent\.toml:5:[0-9]+: unknown agent .dyna_qq.' "unknown agent in the plan" \
  "$BIN" textbook run --plan bad-agent.toml --results r --out x --spec "$SPEC"
sed 's/^scenarios = .*/scenarios = ["blocking", "S1"]/' plan.toml > bad-scenario.toml
expect_error '^twofacets: bad-scenario\.toml:4:[0-9]+: scenario .S1. has no time-step budget' "a scenario without a budget" \
  "$BIN" textbook run --plan bad-scenario.toml --results r --out x --spec "$SPEC"
sed 's/^every = 10/every = 7/' plan.toml > bad-every.toml
expect_error '^twofacets: bad-every\.toml:3:[0-9]+: every = 7 must divide' "every that does not divide the budget" \
  "$BIN" textbook run --plan bad-every.toml --results r --out x --spec "$SPEC"
sed "0,/^agents = /s/^agents = .*/agents = [\"dynaq\"]/" plan.toml > bad-panel.toml
expect_error '^twofacets: bad-panel\.toml:[0-9]+:[0-9]+: unknown agent .dynaq_plus. \(the plan runs: dynaq\)' "a panel agent the plan does not run" \
  "$BIN" textbook plan --plan bad-panel.toml --legends "$LEGENDS" --out x --spec "$SPEC"
cp -r r r2 && rm r2/shortcut/dynaq_plus/steps.csv
expect_error 'r2/shortcut/dynaq_plus/steps\.csv' "a missing steps.csv" \
  "$BIN" textbook run --plan plan.toml --results r2 --out r2/textbook --spec "$SPEC"
[ ! -e r2/textbook/blocking.csv ] || cmp -s r/textbook/blocking.csv r2/textbook/blocking.csv && ok "no new curves written on failure" ||
  fail "r2/textbook changed on failure"
# Curves that do not match the steps files (another run) or were edited are refused.
"$BIN" run --scenario blocking --agent dynaq --seeds 0-5 --spec "$SPEC" --out r2/blocking/dynaq --replace >/dev/null 2>&1
expect_error 'blocking\.csv.*inputs' "curves made from other steps files" \
  "$BIN" textbook tex --plan plan.toml --legends "$LEGENDS" --results r2 --study r/textbook --out x --spec "$SPEC"
sed -i '3s/,[0-9.e-]*$/,999/' r/textbook/blocking.csv
expect_error 'blocking\.csv' "edited curves" \
  "$BIN" textbook tex --plan plan.toml --legends "$LEGENDS" --results r --study r/textbook --out x --spec "$SPEC"

[ "$failures" -eq 0 ] || { echo "textbook_test: $failures failure(s)" >&2; exit 1; }
echo "textbook_test: ok"
