#!/usr/bin/env bash
# Builds the report with Makefile.paper at a small seed count, into a temporary folder, and
# checks the PDF: it exists; it has every section report.tex declares; every figure is in it
# (each figure environment's caption is in the text, and pdflatex read every drawn panel);
# every claim of the claims CSV appears in the claims table with the verdict the CSV gives, and
# every reading the sensitivity study confirmed on fresh seeds in the confirmation table.
# The checker is then run against a copy of the CSV with one verdict changed, and must fail:
# a check that cannot fail proves nothing. Last, the outputs' behaviour fingerprint.
# Usage: report_test.sh SOURCE_DIR BUILD_DIR [KEEP_DIR]
set -euo pipefail
src=$1 build=$2
tmp=${3:-$(mktemp -d)}
mkdir -p "$tmp"
[ -n "${3:-}" ] || trap 'rm -rf "$tmp"' EXIT
fail() { echo "report_test: FAIL: $*" >&2; exit 1; }

# The small job of Makefile.paper's header, with its defaults otherwise: the job whose
# fingerprint tests/data/behaviour/small-job.sha256 holds (checked at the end).
make -s -C "$src" -f Makefile.paper report NO_BUILD=1 BUILD="$build" JOBS=2 \
  SEEDS=0-49 RESULTS="$tmp/results" REPORT_DIR="$tmp/report" STUDY_SEEDS=test > "$tmp/make.log" 2>&1 \
  || { tail -30 "$tmp/make.log" >&2; fail "make -f Makefile.paper report failed"; }

# Plain CSV (O5a): every results CSV loads in Python's csv module with its defaults, one column
# count on every row and no comment line; every one the suite sealed has its seal file beside it.
python3 - "$tmp/results" <<'PY' || fail "a results CSV is not plain CSV (above)"
import csv, pathlib, sys
bad = 0
files = sorted(pathlib.Path(sys.argv[1]).rglob('*.csv'))
for f in files:
    rows = list(csv.reader(open(f, newline='')))
    widths = {len(r) for r in rows}
    if not rows or len(widths) != 1 or any(r and r[0].startswith('#') for r in rows):
        print(f'{f}: {len(rows)} rows, column counts {sorted(widths)}', file=sys.stderr); bad += 1
sealed = sum(1 for f in files if f.with_name(f.name + '.seal').is_file())
if len(files) < 100 or sealed < len(files) // 2:
    print(f'{len(files)} CSV files, {sealed} with a seal file: not the main job\'s results?', file=sys.stderr); bad += 1
sys.exit(1 if bad else 0)
PY

pdf=$tmp/report/report.pdf
[ -s "$pdf" ] || fail "no $pdf"
pages=$(pdfinfo "$pdf" | awk '/^Pages:/ {print $2}')
[ "${pages:-0}" -ge 5 ] || fail "$pdf has ${pages:-0} pages"
pdftotext -layout "$pdf" "$tmp/report.txt"
# pdftotext breaks lines and hyphenates; the section and caption checks use one long line.
tr '\n' ' ' < "$tmp/report.txt" | tr -s ' ' > "$tmp/flat.txt"

# The report's text as pdflatex reads it: report.tex with \tfstudies replaced by the studies'
# sections (report/studies/<name>.tex) in the order of the registry's gen/studies.tex.
studies=$(sed -n 's/^\\input{studies\/\(.*\)}$/\1/p' "$tmp/report/gen/studies.tex")
[ -n "$studies" ] || fail "gen/studies.tex names no study"
while IFS= read -r line; do
  if [ "$line" = '\tfstudies' ]; then
    for s in $studies; do cat "$src/report/studies/$s.tex"; done
  else
    printf '%s\n' "$line"
  fi
done < "$src/report/report.tex" > "$tmp/report-full.tex"

# Sections: every \section{...} of the report's text, with its number.
n=0
while IFS= read -r title; do
  n=$((n + 1))
  grep -qF "$n $title" "$tmp/flat.txt" || fail "section '$n $title' not in the PDF"
done < <(sed -n 's/^\\section{\([^}]*\)}.*/\1/p' "$tmp/report-full.tex")
[ $n -ge 8 ] || fail "only $n sections found in report.tex"

# Figures: one caption "Figure k:" per figure environment (report.tex's and the generated
# ones), and every gnuplot picture they input was read by pdflatex.
figs=$(( $(grep -c '\\begin{figure}' "$tmp/report-full.tex") + $(grep -c '\\begin{figure}' "$tmp/report/gen/figures.tex") ))
plan=$(grep -c '^\[\[figure\]\]' "$src/reproduce/figures.toml")
[ "$(grep -c '\\begin{figure}' "$tmp/report/gen/figures.tex")" -eq "$plan" ] || fail "figures.tex has not one figure per plan entry"
for k in $(seq 1 "$figs"); do
  grep -qE "Figure $k: " "$tmp/flat.txt" || fail "no caption 'Figure $k:' ($figs figures expected)"
done
grep -qE "Figure $((figs + 1)): " "$tmp/flat.txt" && fail "more than $figs figure captions"
pictures=$( (grep -o '\\input{[^}]*}' "$tmp/report/gen/figures.tex"; grep -o '\\input{\(mazes\|plot-[a-z]*\|game-[ab]\)}' "$tmp/report-full.tex") \
            | sed 's/\\input{\(.*\)}/\1/')
# pdflatex's log breaks its lines at 79 characters, so a long path may be split: join them.
tr -d '\n' < "$tmp/report/report.log" > "$tmp/report.log.joined"
for p in $pictures; do
  [ -s "$tmp/report/gen/fig/$p.pdf" ] || fail "picture $p.pdf was not drawn"
  grep -qF "fig/$p.pdf" "$tmp/report.log.joined" || fail "pdflatex did not include $p.pdf"
done

# Claims: each id of the CSV at the start of a line of the claims table, followed by its
# figure (the paper's "3", "8a"; the textbook family's "S&B 8.4", "S&B Ex. 8.4") and its
# verdict in words.
check_claims() {  # CSV -> 0 iff every claim's row in the PDF shows the CSV's verdict
  local csv=$1 ok=0 id verdict words
  while IFS=, read -r id verdict; do
    words=${verdict//_/ }
    grep -qE "^ *$id +([0-9a-z]+|S&B( Ex\.)? [0-9.]+) +$words( |$)" "$tmp/report.txt" || { echo "claim $id: no row with verdict '$words'" >&2; ok=1; }
  done < <(python3 - "$csv" <<'PY'
import csv, sys
for row in csv.DictReader(open(sys.argv[1], newline='')):
    print(row['claim'] + ',' + row['verdict'])
PY
)
  return $ok
}
claims=$tmp/results/claims.csv
[ "$(python3 -c 'import csv,sys; print(sum(1 for _ in csv.DictReader(open(sys.argv[1]))))' "$claims")" -ge 20 ] \
  || fail "claims.csv has fewer than 20 claims"
check_claims "$claims" || fail "the PDF's claims table does not match $claims"

# The same check must reject a CSV whose first verdict is another one.
python3 - "$claims" "$tmp/wrong.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline='')))
other = {'reproduced': 'not_reproduced', 'not_reproduced': 'inconclusive', 'inconclusive': 'reproduced'}
rows[0]['verdict'] = other[rows[0]['verdict']]
with open(sys.argv[2], 'w', newline='') as f:
    w = csv.DictWriter(f, fieldnames=rows[0].keys())
    w.writeheader(); w.writerows(rows)
PY
if check_claims "$tmp/wrong.csv" 2>/dev/null; then fail "the claims check accepted a wrong verdict"; fi
# Y1a: every reading of confirm.csv is a row of the confirmation table with its exploratory and
# confirmatory counts (E R N I), under the table's caption.
grep -qF "The singled-out readings confirmed on fresh seeds" "$tmp/flat.txt" || fail "no confirmation table in the PDF"
confirmed=0
while IFS=, read -r id e r nr i; do
  grep -qE "^ *$id +$e +$r +$nr +$i( |$)" "$tmp/report.txt" || fail "confirmation table: no row '$id $e $r $nr $i'"
  confirmed=$((confirmed + 1))
done < <(python3 - "$tmp/results/sensitivity/confirm.csv" <<'PY'
import csv, sys
for row in csv.DictReader(open(sys.argv[1], newline='')):
    print(','.join([row['reading'], row['exploratory_reproduced'], row['reproduced'], row['not_reproduced'], row['inconclusive']]))
PY
)
[ $confirmed -ge 2 ] || fail "confirm.csv has $confirmed readings (the defaults and best at least)"

# Behaviour (issue 22): every results and gen file hashes as the fingerprint recorded when the
# layers were reshaped (tests/report/fingerprint.py says what is left out: seal lines, the
# machine's paths, the commit and the command). A change of behaviour fails here; an intended
# one regenerates the list (fingerprint.py SOURCE RESULTS REPORT) and says why in its commit.
expected=$src/tests/data/behaviour/small-job.sha256
python3 "$src/tests/report/fingerprint.py" "$src" "$tmp/results" "$tmp/report" > "$tmp/fingerprint.sha256"
python3 "$src/tests/report/fingerprint.py" --diff "$expected" "$tmp/fingerprint.sha256" > "$tmp/fingerprint.diff" \
  || { head -20 "$tmp/fingerprint.diff" >&2; fail "the small job's outputs differ from $expected ($(wc -l < "$tmp/fingerprint.diff") files)"; }
# The comparison must see a changed file.
sed '1s/^./x/' "$tmp/fingerprint.sha256" > "$tmp/fingerprint.wrong"
if python3 "$src/tests/report/fingerprint.py" --diff "$expected" "$tmp/fingerprint.wrong" > /dev/null; then
  fail "the fingerprint comparison accepted a changed file"
fi

echo "report_test: ok ($pages pages, $n sections, $figs figures, $(wc -w <<< "$pictures") pictures)"
