#!/usr/bin/env bash
# twofacets stochastic (issue 15 item 1, spec/algorithms.md Y5) end to end on the figures plan's
# test seeds (0-9) at two slips: the tables and their shape; the alarm rows recomputed from `twofacets run` outputs; a second run reuses every
# point and changes no byte, nor does another thread count; tex stochastic; bad plans refused
# with exit 2, one line, nothing written.
# Usage: stochastic_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR
source "$(dirname "$0")/study_script_lib.sh"
FIG=$REPRO/figures.toml
cat > plan.toml <<'PLAN'
slips = [0, 0.2]
bootstrap = 200
power_replicates = 10
quiet = "20-80"
[[alarm]]
agent = "dae"
twin = "q_tmin0.05"
[[alarm]]
agent = "rbdae"
twin = "rbe"
[figure]
agents = ["rbe", "rbdae"]
PLAN
study() { "$BIN" stochastic run --plan plan.toml --figures "$FIG" --claims "$SPEC/claims.toml" --seeds test "$@"; }

if study --out out --threads 2 > run1.txt 2>err1.txt; then ok "study ran"; else fail "study: $(cat err1.txt)"; fi
for t in table verdicts alarms curves; do
  [ -s out/$t.csv ] || fail "no out/$t.csv"
  "$BIN" verify out/$t.csv >/dev/null 2>&1 || fail "out/$t.csv does not verify"
done
[ "$(rows out/table.csv | wc -l)" -eq 2 ] && ok "two points" || fail "table.csv: $(rows out/table.csv | wc -l) rows"
claims=$(rows out/verdicts.csv | wc -l)
[ "$claims" -ge 20 ] && ok "$claims claims at each point" || fail "verdicts.csv: $claims rows"
# Alarms: dae and rbdae in S1 and S2 at each slip.
[ "$(rows out/alarms.csv | cut -d, -f1,3,4 | sort | tr '\n' ' ')" = "p0,S1,dae p0,S1,rbdae p0,S2,dae p0,S2,rbdae p0.2,S1,dae p0.2,S1,rbdae p0.2,S2,dae p0.2,S2,rbdae " ] \
  && ok "alarm rows" || fail "alarm rows: $(rows out/alarms.csv | cut -d, -f1,3,4 | tr '\n' ' ')"
# Curves: 2 points x 2 scenarios x (rbe, rbdae) x 200 epochs.
[ "$(rows out/curves.csv | wc -l)" -eq 1600 ] && ok "curve rows" || fail "curves.csv: $(rows out/curves.csv | wc -l) rows"

# The alarm row of dae on S1 at p = 0.2 from `twofacets run` (the test seeds 0-9): the share of epochs
# 20-80 with a detection, averaged over seeds, and the mean steps of both agents.
for a in dae q_tmin0.05; do
  "$BIN" run --scenario S1 --agent $a --seeds 0-9 --set dynamics.slip=0.2 --out run-$a >/dev/null 2>&1 || fail "run $a"
done
expect=$(awk -F, 'FNR == 1 || /^#/ {next} $4 >= 20 && $4 <= 80 {
    if (FILENAME ~ /run-dae/) { n[$3]++; s[$3] += $6; if ($9 > 0) al[$3]++ } else { tn++; ts += $6 } }
  END { for (k in n) { share += al[k] / n[k]; steps += s[k] / n[k]; m++ }
        printf "%.6f %.6f %.6f\n", share / m, steps / m, ts / tn }' run-dae/epochs.csv run-q_tmin0.05/epochs.csv)
got=$(rows out/alarms.csv | awk -F, '$1 == "p0.2" && $3 == "S1" && $4 == "dae" { printf "%.6f %.6f %.6f\n", $7, $11, $12 }')
[ "$expect" = "$got" ] && ok "alarm row recomputed from run ($got)" || fail "alarm row: study $got, from run $expect"
# A slip changes the runs: p0.2's steps differ from p0's.
[ "$(rows out/alarms.csv | awk -F, '$3 == "S1" && $4 == "dae" {print $11}' | sort -u | wc -l)" -eq 2 ] && ok "slip changes the steps" \
  || fail "the steps of p0 and p0.2 are the same"

# Resume: everything reused, the tables byte for byte; another thread count too.
cp -r out first
study --out out --threads 1 > run2.txt 2>err2.txt || fail "second run: $(cat err2.txt)"
for t in table verdicts alarms curves; do
  cmp -s <(rows first/$t.csv) <(rows out/$t.csv) || fail "$t.csv changed on a rerun"
done
ok "rerun and one thread: same tables"
study --out fresh1 --threads 1 >/dev/null 2>&1 || fail "fresh one-thread run"
for t in table verdicts alarms curves; do
  cmp -s <(rows first/$t.csv) <(rows fresh1/$t.csv) || fail "$t.csv differs with one thread"
done

# tex stochastic.
if "$BIN" stochastic tex --study out --out gen >/dev/null 2>tex.err; then
  for f in stochastic.tex stochastic-verdicts.tex stochastic-counts.tex stochastic-alarms.tex; do [ -s gen/$f ] || fail "no gen/$f"; done
  grep -q 'tfdef{slip}{lost}' gen/stochastic.tex && ! grep -q 'tfdef{slip}{paragraph}' gen/stochastic.tex && ok "tex stochastic: values, no sentence" || fail "stochastic.tex: no lost claims, or a generated paragraph"
else fail "tex stochastic: $(cat tex.err)"; fi

# Bad plans: exit 2, one line naming file:line:col, no output folder.
bad() {
  sed "$1" plan.toml > bad.toml
  expect_error "$2" "$3" "$BIN" stochastic run --plan bad.toml --figures "$FIG" --claims "$SPEC/claims.toml" --seeds test --out badout
  [ ! -e badout ] || { fail "$3: badout written"; rm -rf badout; }
}
bad 's/slips = \[0, 0.2\]/slips = [0, 1.5]/' '^twofacets: bad.toml:1:[0-9]+: slips 1.5 is out of range' "a slip above 1"
bad 's/quiet = "20-80"/quiet = "20-90"/' '^twofacets: bad.toml:4:[0-9]+: quiet must end before epoch 81' "quiet epochs past the change"
bad 's/twin = "rbe"/twin = "dae"/' 'has a detector' "a twin with a detector"
# The premises of the false-alarm cost and the figure (issue 23).
bad 's/twin = "rbe"/twin = "q_tmin0.05"/' "^twofacets: bad.toml:10:[0-9]+: the twin 'q_tmin0.05' is not 'rbdae' without its detector \\(recency.enabled" \
  "a twin that differs by more than the detector"
bad 's/agents = \["rbe", "rbdae"\]/agents = ["rbe", "rbdae", "rbe"]/' "^twofacets: bad.toml:12:[0-9]+: agent 'rbe' is named twice" \
  "a figure agent twice"
expect_error 'dynamics.slip' "--set dynamics.slip=2 refused" "$BIN" run --scenario S1 --agent dae --seeds 0-1 --set dynamics.slip=2 --out badrun
[ ! -e badrun ] || fail "badrun written"
expect_error 'dynamics.slip' "--set dynamics.slip=nan refused" "$BIN" run --scenario S1 --agent dae --seeds 0-1 --set dynamics.slip=nan --out badrun

[ "$failures" -eq 0 ] || { echo "$failures failure(s)" >&2; exit 1; }
echo "stochastic_test: all passed"
