#!/usr/bin/env bash
# Command-line checks of `twofacets claims`, `aa` and `curves` on the synthetic results in
# data/ (--any-run: no preset made them, spec/algorithms.md O6a): outputs exist, have the documented columns, do not depend on --threads, and bad input
# exits 2 with one line. Usage: stats_cli_test.sh TWOFACETS_BINARY DATA_DIR SPEC_DIR SEAL_FIXTURES
# (SEAL_FIXTURES: the test-only tool that seals data/results as the suite writes results).
set -euo pipefail
bin=$1 plain=$2 spec=$3 seal=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# The claims files from DATA_DIR, the results sealed into the temporary folder.
data=$tmp/data
mkdir -p "$data"
cp "$plain"/*.toml "$data"/
"$seal" "$plain/results" "$data/results"

"$bin" claims --any-run --results "$data/results" --claims "$data/claims_verdicts.toml" --spec "$spec" \
  --out "$tmp/a/verdicts.csv" --threads 1 --power-replicates 100
"$bin" claims --any-run --results "$data/results" --claims "$data/claims_verdicts.toml" --spec "$spec" \
  --out "$tmp/b/verdicts.csv" --threads 2 --power-replicates 100
[[ -f $tmp/a/verdicts.json ]] || fail "no JSON sidecar"
cmp -s "$tmp/a/verdicts.csv" "$tmp/b/verdicts.csv" || fail "claims CSV depends on --threads"
cmp -s "$tmp/a/verdicts.json" "$tmp/b/verdicts.json" || fail "claims JSON depends on --threads"
[[ $(head -1 "$tmp/a/verdicts.csv") == "claim,statement,family,role,estimand,unit,pairing,test,verdict,reason,p_value,p_adjusted,p_short_adjusted,p_opposite_adjusted,effect,ci_low,ci_high,ci_level_claimed,ci_level_other,n_seeds,event_share_a,event_share_b,power,alternative,mde,paper_effect,informative,previous_verdict,previous_test,previous_p_adjusted,previous_effect,previous_ci_low,previous_ci_high" ]] \
  || fail "claims header"
# The five verdicts, one claim each; power and MDE of the whole rule finite for every claim but
# the not estimable one (blank, with its reason); informative n/a exactly for the reproduced and
# the not estimable; the previous rule's verdict beside each.
python3 - "$tmp/a/verdicts.csv" <<'PY' || fail "verdict, power, mde, informative or previous columns"
import csv, math, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#'))]
want = {'R': 'reproduced', 'N': 'contradicted', 'I': 'inconclusive', 'S': 'below_margin', 'E': 'not_estimable'}
assert {r['claim']: r['verdict'] for r in rows} == want, [(r['claim'], r['verdict']) for r in rows]
for r in rows:
    blank = r['verdict'] == 'not_estimable'
    assert (r['power'] == '' and r['mde'] == '') == blank, r
    assert (r['reason'] != '') == blank, r
    if not blank:
        assert 0 <= float(r['power']) <= 1 and math.isfinite(float(r['mde'])), r
    assert (r['informative'] == 'n/a') == (r['verdict'] in ('reproduced', 'not_estimable')), r
    assert r['family'] == 'paper' and r['previous_verdict'] in ('reproduced', 'not_reproduced', 'inconclusive'), r
PY
grep -q '"power_rule"' "$tmp/a/verdicts.json" || fail "JSON lacks the power rule"
grep -q '"claims_sha256"' "$tmp/a/verdicts.json" || fail "JSON lacks the claims file hash"

"$bin" aa --any-run --results "$data/results" --claims "$data/claims_example.toml" --spec "$spec" --out "$tmp/aa.csv" --repeats 200
[[ $(head -1 "$tmp/aa.csv") == claim,agent,estimand,test,direction,boundary,n_per_half,repeats,alpha,rejections,not_estimable,rejection_rate,cp_low,cp_high,p_exact,flag ]] \
  || fail "aa header"
[[ $(wc -l < "$tmp/aa.csv") -eq 6 ]] || fail "aa rows (header, 5 claims)"

"$bin" curves --any-run --results "$data/results" --spec "$spec" --out "$tmp/c1" --replicates 200 --threads 1
"$bin" curves --any-run --results "$data/results" --spec "$spec" --out "$tmp/c2" --replicates 200 --threads 2
[[ -f $tmp/c1/S1/slow/curves.csv ]] || fail "no curves.csv"
diff -r "$tmp/c1" "$tmp/c2" > /dev/null || fail "curves depend on --threads"
[[ $(head -1 "$tmp/c1/S1/slow/curves.csv") == epoch,metric,stat,value,low,high ]] || fail "curves header"
[[ $(wc -l < "$tmp/c1/S1/slow/curves.csv") -eq 25 ]] || fail "curves rows (4 epochs x 2 metrics x 3 stats + header)"
"$bin" verify "$tmp/a" "$tmp/aa.csv" "$tmp/c1" 2> /dev/null || fail "the outputs do not verify"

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
  "$bin" claims --any-run --results "$data/results" --claims "$data/claims_missing.toml" --spec "$spec" --out "$tmp/m.csv"
[[ ! -e $tmp/m.csv ]] || fail "a failed run left an output"
expect_input_error "the seed sets of" \
  "$bin" claims --any-run --results "$data/results" --claims "$data/claims_few_seeds.toml" --spec "$spec" --out "$tmp/f.csv"
expect_input_error "no <scenario>/<agent>/epochs.csv found" "$bin" curves --any-run --results "$tmp/none" --spec "$spec" --out "$tmp/c3"
# An estimand that does not fit its metric (issue 21): the mean of a censored time, refused with
# the claims file's line and column before anything is read or written.
sed 's/^estimand = "rmst"$/estimand = "mean"/' "$data/claims_verdicts.toml" > "$tmp/censored-mean.toml"
expect_input_error "censored-mean.toml:86:12: claim E: an adaptation epoch is a time censored" \
  "$bin" claims --any-run --results "$data/results" --claims "$tmp/censored-mean.toml" --spec "$spec" --out "$tmp/cm.csv"
[[ ! -e $tmp/cm.csv ]] || fail "a refused claims file left an output"
expect_input_error "cannot open the claims file" \
  "$bin" aa --any-run --results "$data/results" --claims "$tmp/none.toml" --spec "$spec" --out "$tmp/x.csv"
# A results folder that is not what it says (spec/algorithms.md O6) is refused by every reader,
# naming the file, and no output is written. Each case was read without a word before the seals.
damaged() {  # NAME: a copy of the sealed results to damage
  rm -rf "$tmp/$1" && cp -r "$data/results" "$tmp/$1"
}
refused_by_readers() {  # NAME PATTERN
  local name=$1 want=$2
  expect_input_error "$want" "$bin" claims --any-run --results "$tmp/$name" --claims "$data/claims_verdicts.toml" --spec "$spec" \
    --out "$tmp/$name-claims.csv" --power-replicates 10
  [[ ! -e $tmp/$name-claims.csv ]] || fail "$name: claims wrote its output"
  expect_input_error "$want" "$bin" aa --any-run --results "$tmp/$name" --claims "$data/claims_example.toml" --spec "$spec" \
    --out "$tmp/$name-aa.csv" --repeats 10
  expect_input_error "$want" "$bin" curves --any-run --results "$tmp/$name" --spec "$spec" --out "$tmp/$name-curves" --replicates 10
  [[ ! -e $tmp/$name-curves/S1 ]] || fail "$name: curves wrote a pair"
}
# A seed's rows deleted (and the count put right by hand): the hash finds it.
damaged noseed
grep -v '^S1,slow,7,' "$data/results/S1/slow/epochs.csv" >"$tmp/noseed/S1/slow/epochs.csv"
refused_by_readers noseed "noseed/S1/slow/epochs.csv: "
# Another pair's manifest beside an epochs.csv.
damaged wrongmanifest
cp "$data/results/S1/fast/manifest.json" "$tmp/wrongmanifest/S1/slow/manifest.json"
refused_by_readers wrongmanifest "wrongmanifest/S1/slow/manifest.json: the manifest of S1/fast, not of S1/slow"
# Another pair's epochs.csv and manifest moved in together (relabelled by copying).
damaged moved
cp "$data/results/S1/fast/epochs.csv" "$data/results/S1/fast/epochs.csv.seal" "$data/results/S1/fast/manifest.json" "$tmp/moved/S1/slow/"
refused_by_readers moved "moved/S1/slow/manifest.json: the manifest of S1/fast"
# The epochs.csv of another run beside this manifest.
damaged replaced
cp "$data/results/S1/fast2/epochs.csv" "$tmp/replaced/S1/fast/epochs.csv" && cp "$data/results/S1/fast2/epochs.csv.seal" "$tmp/replaced/S1/fast/epochs.csv.seal"
refused_by_readers replaced "replaced/S1/fast/manifest.json: does not match"
# No manifest.
damaged nomanifest && rm "$tmp/nomanifest/S1/fast/manifest.json"
refused_by_readers nomanifest "nomanifest/S1/fast/manifest.json: missing"
# A plain CSV (not written by the suite): no seal file beside it (O5a).
damaged plain && cp "$plain/results/S1/fast/epochs.csv" "$tmp/plain/S1/fast/epochs.csv" && rm -f "$tmp/plain/S1/fast/epochs.csv.seal"
refused_by_readers plain "plain/S1/fast/epochs.csv: no seal line"

# The report reads the tables back with the same checks.
cp "$tmp/a/verdicts.csv" "$tmp/edited.csv" && cp "$tmp/a/verdicts.csv.seal" "$tmp/edited.csv.seal" && sed -i '2s/reproduced/not_reproduced/' "$tmp/edited.csv"
expect_input_error "edited.csv: the content does not match its seal" \
  "$bin" tex claims --verdicts "$tmp/edited.csv" --claims "$data/claims_verdicts.toml" --out "$tmp/gen"
[[ ! -e $tmp/gen ]] || fail "tex wrote output from an edited table"
echo "stats_cli_test: ok"
