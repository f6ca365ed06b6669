#!/usr/bin/env bash
# The textbook's claims (spec/claims.toml, family "textbook") evaluated end to end on a small
# real results folder (ctest label unit; issue 14 item 3): `twofacets run` of the blocking and
# shortcut scenarios (seeds 0-9, the agents the claims name), then `twofacets claims --family
# textbook`. Checks: five rows T1-T5 of family textbook on 10 seeds; the effects of T1 and T3
# recomputed here from steps.csv with awk (goals in a window = cumulative at its end minus
# cumulative before it); a claims run of every family on this folder fails (exit 2, one line)
# for the paper's missing epochs.csv; --family with a name the file does not hold is refused;
# aa --family textbook calibrates the five tests.
# Usage: tests/claims/textbook_claims_test.sh PATH_TO_TWOFACETS SPEC_DIR
set -u

. "$(dirname "$0")/../cli/cli_script_lib.sh"

R=$tmp/results
for pair in blocking/dynaq blocking/dynaq_plus shortcut/dynaq shortcut/dynaq_plus shortcut/action_bonus; do
  "$bin" run --scenario "${pair%/*}" --agent "${pair#*/}" --seeds 0-9 --threads 2 --out "$R/$pair" \
    >"$tmp/run.stdout" 2>"$tmp/run.stderr" || { fail "run $pair: $(cat "$tmp/run.stderr")"; exit 1; }
done

C=$tmp/claims.csv
"$bin" claims --results "$R" --family textbook --spec "$spec" --out "$C" --power-replicates 200 --threads 2 \
  2>"$tmp/claims.stderr" || { fail "claims --family textbook: $(cat "$tmp/claims.stderr")"; exit 1; }
[[ -f ${C%.csv}.json ]] || fail "no JSON sidecar"
[[ $(head -1 "$C") == "claim,statement,family,role,estimand,"* ]] || fail "claims header: $(head -1 "$C")"
ids=$(grep -v '^#' "$C" | tail -n +2 | cut -d, -f1 | tr '\n' ' ')
[[ $ids == "T1 T2 T3 T4 T5 " ]] || fail "rows: '$ids', expected T1-T5"

# column NAME ID: the field of claim ID under the header's NAME (statements are quoted and may
# hold commas, so fields are counted from the end of the row; no later field holds a comma).
column() {
  grep -v '^#' "$C" | awk -F, -v name="$1" -v id="$2" '
    NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) back = NF - i; next }
    $1 == id { print $(NF - back) }'
}
for id in T1 T2 T3 T4 T5; do
  [[ $(column family "$id") == textbook ]] || fail "$id: family '$(column family "$id")'"
  [[ $(column n_seeds "$id") == 10 ]] || fail "$id: n_seeds '$(column n_seeds "$id")'"
  case $(column verdict "$id") in reproduced | below_margin | contradicted | inconclusive | not_estimable) ;;
    *) fail "$id: verdict '$(column verdict "$id")'" ;; esac
  p=$(column p_adjusted "$id")
  awk -v p="$p" 'BEGIN { exit !(p >= 0 && p <= 1) }' || fail "$id: p_adjusted '$p'"
done

# mean_goals SCENARIO AGENT FIRST LAST: the mean over seeds of the goals reached in time steps
# FIRST..LAST, from steps.csv (cumulative at LAST minus cumulative at FIRST - 1).
mean_goals() {
  grep -v '^#' "$R/$1/$2/steps.csv" | awk -F, -v a="$3" -v b="$4" '
    NR > 1 && $4 == a - 1 { before[$3] = $5 }
    NR > 1 && $4 == b { after[$3] = $5; seeds[$3] = 1 }
    END { for (s in seeds) { sum += after[s] - before[s]; ++n } printf "%.12f\n", sum / n }'
}
close_to() { awk -v x="$1" -v y="$2" 'BEGIN { d = x - y; if (d < 0) d = -d; exit !(d <= 1e-9) }'; }
t1=$(awk -v x="$(mean_goals blocking dynaq_plus 1001 3000)" -v y="$(mean_goals blocking dynaq 1001 3000)" 'BEGIN { printf "%.12f", x - y }')
close_to "$(column effect T1)" "$t1" || fail "T1 effect $(column effect T1), steps.csv gives $t1"
t3=$(awk -v x="$(mean_goals shortcut dynaq 5001 6000)" 'BEGIN { printf "%.12f", x - 68.5 }')
close_to "$(column effect T3)" "$t3" || fail "T3 effect $(column effect T3), steps.csv gives $t3"

# The A-vs-A calibration of the textbook's tests: one row per claim, on its first agent.
"$bin" aa --results "$R" --family textbook --spec "$spec" --out "$tmp/aa.csv" --repeats 50 --threads 2 \
  2>"$tmp/aa.stderr" || fail "aa --family textbook: $(cat "$tmp/aa.stderr")"
aa_rows=$(grep -v '^#' "$tmp/aa.csv" | tail -n +2 | cut -d, -f1,2 | tr '\n' ' ')
[[ $aa_rows == "T1,dynaq_plus T2,dynaq_plus T3,dynaq T4,dynaq_plus T5,action_bonus " ]] || fail "aa rows: '$aa_rows'"

# Every family by default: the paper's claims need their epochs.csv, which this folder lacks.
"$bin" claims --results "$R" --spec "$spec" --out "$tmp/all.csv" >/dev/null 2>"$tmp/all.stderr"
status=$?
[[ $status -eq 2 && $(wc -l <"$tmp/all.stderr") -eq 1 ]] || fail "all families: exit $status, $(cat "$tmp/all.stderr")"
grep -q "/S1/.*/epochs.csv: cannot open file" "$tmp/all.stderr" || fail "all families: $(cat "$tmp/all.stderr")"
[[ ! -e $tmp/all.csv ]] || fail "all families: wrote its output"
"$bin" claims --results "$R" --family book --spec "$spec" --out "$tmp/book.csv" >/dev/null 2>"$tmp/book.stderr"
status=$?
[[ $status -eq 2 ]] && grep -q -- "--family book: no claim of" "$tmp/book.stderr" || fail "--family book: exit $status, $(cat "$tmp/book.stderr")"

finish
