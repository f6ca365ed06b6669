#!/usr/bin/env bash
# Command-line checks of `twofacets claims`, `aa` and `curves` on the synthetic results in
# data/: outputs exist, have the documented columns, do not depend on --threads, and bad input
# exits 2 with one line. Usage: stats_cli_test.sh TWOFACETS_BINARY DATA_DIR SPEC_DIR
set -euo pipefail
bin=$1 data=$2 spec=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$bin" claims --results "$data/results" --claims "$data/claims_verdicts.toml" --spec "$spec" \
  --out "$tmp/a/verdicts.csv" --threads 1 --power-replicates 100
"$bin" claims --results "$data/results" --claims "$data/claims_verdicts.toml" --spec "$spec" \
  --out "$tmp/b/verdicts.csv" --threads 2 --power-replicates 100
[[ -f $tmp/a/verdicts.json ]] || fail "no JSON sidecar"
cmp -s "$tmp/a/verdicts.csv" "$tmp/b/verdicts.csv" || fail "claims CSV depends on --threads"
cmp -s "$tmp/a/verdicts.json" "$tmp/b/verdicts.json" || fail "claims JSON depends on --threads"
[[ $(head -1 "$tmp/a/verdicts.csv") == "claim,statement,verdict,statistic,p_value,p_adjusted,effect,ci_low,ci_high,n_seeds,power" ]] \
  || fail "claims header"
cut -d, -f1,3 "$tmp/a/verdicts.csv" | tail -n +2 | tr '\n' ' ' | grep -qx "R,reproduced N,not_reproduced I,inconclusive S,not_reproduced " \
  || fail "verdicts: $(cut -d, -f1,3 "$tmp/a/verdicts.csv" | tr '\n' ' ')"
grep -q '"claims_sha256"' "$tmp/a/verdicts.json" || fail "JSON lacks the claims file hash"

"$bin" aa --results "$data/results" --claims "$data/claims_example.toml" --spec "$spec" --out "$tmp/aa.csv" --repeats 200
[[ $(head -1 "$tmp/aa.csv") == claim,agent,test,direction,n_per_half,repeats,alpha,rejections,rejection_rate,se,bound,within_bound,cp_low,cp_high ]] \
  || fail "aa header"
[[ $(wc -l < "$tmp/aa.csv") -eq 6 ]] || fail "aa rows"

"$bin" curves --results "$data/results" --spec "$spec" --out "$tmp/c1" --replicates 200 --threads 1
"$bin" curves --results "$data/results" --spec "$spec" --out "$tmp/c2" --replicates 200 --threads 2
[[ -f $tmp/c1/S1/slow/curves.csv ]] || fail "no curves.csv"
diff -r "$tmp/c1" "$tmp/c2" > /dev/null || fail "curves depend on --threads"
[[ $(head -1 "$tmp/c1/S1/slow/curves.csv") == epoch,metric,stat,value,low,high ]] || fail "curves header"
[[ $(wc -l < "$tmp/c1/S1/slow/curves.csv") -eq 25 ]] || fail "curves rows (4 epochs x 2 metrics x 3 stats + header)"

expect_input_error() {  # expected-substring command...
  local want=$1; shift
  set +e
  "$@" > "$tmp/out" 2> "$tmp/err"
  local rc=$?
  set -e
  [[ $rc -eq 2 ]] || fail "exit $rc, expected 2: $*"
  [[ $(wc -l < "$tmp/err") -eq 1 ]] || fail "not one line: $(cat "$tmp/err")"
  grep -qF -- "$want" "$tmp/err" || fail "message lacks '$want': $(cat "$tmp/err")"
}
expect_input_error "nobody/epochs.csv: cannot open file" \
  "$bin" claims --results "$data/results" --claims "$data/claims_missing.toml" --spec "$spec" --out "$tmp/m.csv"
[[ ! -e $tmp/m.csv ]] || fail "a failed run left an output"
expect_input_error "the seed sets of" \
  "$bin" claims --results "$data/results" --claims "$data/claims_few_seeds.toml" --spec "$spec" --out "$tmp/f.csv"
expect_input_error "no <scenario>/<agent>/epochs.csv found" "$bin" curves --results "$tmp/none" --spec "$spec" --out "$tmp/c3"
expect_input_error "cannot open the claims file" \
  "$bin" aa --results "$data/results" --claims "$tmp/none.toml" --spec "$spec" --out "$tmp/x.csv"
echo "stats_cli_test: ok"
