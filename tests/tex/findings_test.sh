#!/usr/bin/env bash
# `twofacets tex findings` (src/tex/findings.cpp): the audit findings' numbers recomputed here
# with awk from a small run's epochs.csv, the detector's false alarms per epoch and per run
# (issue 21 item 10), the calibration's fixed-scale rows, and the refusals (exit 2, one line).
# Usage: findings_test.sh TWOFACETS SPEC_DIR
set -u
bin=$1 spec=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }
def() { sed -n "s/^\\\\tfdef{finding}{$1}{\\(.*\\)}\$/\\1/p" gen/findings.tex; }

"$bin" run --scenario S1 --agent dae --seeds 0-5 --set epoch.count=40 --set maze.change_epoch=31 --spec "$spec" \
  --out r/S1/dae >/dev/null 2>err.txt || { fail "run: $(tail -1 err.txt)"; exit 1; }
"$bin" calibrate --alpha 0.05 --window 3 --trials 200 --out cal.csv 2>err.txt || fail "calibrate: $(tail -1 err.txt)"
"$bin" calibrate --variant calibrated as-printed --alpha 0.05 --sd 0.1 10 --window 3 --trials 200 --out cal-sd.csv \
  2>err.txt || fail "calibrate --sd: $(tail -1 err.txt)"
cat >findings.toml <<'TOML'
[[finding]]
key = "epoch"
what = "share of epochs 5-30 with a detection"
scenario = "S1"
agent = "dae"
column = "alarmed"
epochs = [5, 30]
digits = 6

[[finding]]
key = "run"
what = "share of seeds with a detection in epochs 5-30"
scenario = "S1"
agent = "dae"
column = "alarmed"
per = "run"
epochs = [5, 30]
digits = 6

[[finding]]
key = "count"
what = "mean detections per epoch"
scenario = "S1"
agent = "dae"
column = "detections"
epochs = [5, 30]
digits = 6
TOML
"$bin" tex findings --findings findings.toml --results r --calibration cal.csv cal-sd.csv --out gen 2>err.txt ||
  { fail "tex findings: $(tail -1 err.txt)"; exit 1; }
# epochs.csv by column name: the epochs 5-30 of each seed.
col() { python3 - "$1" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open('r/S1/dae/epochs.csv')) if 5 <= int(r['epoch']) <= 30]
d = [int(r['detections']) for r in rows]
seeds = {}
for r in rows: seeds[r['seed']] = seeds.get(r['seed'], 0) + int(r['detections'])
what = sys.argv[1]
v = {'epoch': sum(x > 0 for x in d) / len(d), 'run': sum(x > 0 for x in seeds.values()) / len(seeds),
     'count': sum(d) / len(d)}[what]
print('%.6f' % v)
PY
}
for k in epoch run count; do
  want=$(col $k) got=$(def $k)
  python3 -c "import sys; sys.exit(abs(float('$got') - float('$want')) > 1e-5 * max(1, abs(float('$want'))))" 2>/dev/null && ok "$k: $got" ||
    fail "$k: tex findings $got, epochs.csv $want"
done
[ "$(def run-runs)" = 6 ] && ok "per run: 6 seeds" || fail "run-runs: $(def run-runs)"
def run-ci | grep -Eq '^\[[0-9.]+, [0-9.]+\]$' && ok "per run: an interval $(def run-ci)" || fail "run-ci: $(def run-ci)"
# The detections of these epochs are not all zero, so the shares test something.
[ "$(def count)" != 0 ] || fail "no detection in epochs 5-30: the test checks nothing"
grep -q '^\\tfdef{cal}{as-printed-0.05-sd-0.1}{' gen/findings.tex && grep -q '^\\tfdef{cal}{calibrated-0.05-sd-10}{' gen/findings.tex &&
  ok "fixed-scale calibration rows named by their sd" || fail "no fixed-scale calibration keys"
grep -q '^\\tfdef{cal}{calibrated-min}{' gen/findings.tex && ! grep -q '^\\tfdef{cal}{as-printed-min}{' gen/findings.tex &&
  ok "the range over levels comes from the mixed-scale rows only" || fail "the mixed-scale range"

# Refusals: exit 2, one line, the place.
sed 's/^column = "detections"/column = "detections"\nper = "run"/' findings.toml >bad.toml
"$bin" tex findings --findings bad.toml --results r --calibration cal.csv --out gen2 >out.txt 2>&1
rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <out.txt)" -eq 1 ] && grep -q 'bad.toml:[0-9]*:[0-9]*: .*column must be capped or alarmed' out.txt &&
  ok "per = run on a count is refused" || fail "per = run on a count: rc $rc, $(cat out.txt)"
"$bin" tex findings --findings findings.toml --results r --calibration cal-sd.csv --out gen3 >out.txt 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q 'no row of the default mix of scales' out.txt && ok "fixed-scale rows alone are refused" ||
  fail "fixed scales alone: rc $rc, $(cat out.txt)"
"$bin" calibrate --alpha 0.05 --window 3 --trials 10 --sd 0 >out.txt 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q -- '--sd 0: must be a positive finite number' out.txt && ok "--sd 0 refused" ||
  fail "--sd 0: rc $rc, $(cat out.txt)"
for d in gen2 gen3; do [ -e $d/findings.tex ] && fail "a refused tex findings wrote $d/findings.tex"; done

[ "$failures" -eq 0 ] && echo "findings_test: all passed" || { echo "findings_test: $failures failure(s)"; exit 1; }
