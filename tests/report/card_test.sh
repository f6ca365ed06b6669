#!/usr/bin/env bash
# Issue 24 item 4: `make -f Makefile.paper card AGENT=...` at 3 seeds, into temporary folders,
# with a copy of the spec whose cap is cut to 300 steps (so that the Python learner plays its
# 200 epochs a seed in seconds; the paper's agents run with the same copy). The main job's runs
# and claims are made first and must be reused (not run again) by the card, which must leave
# every file of them as it was (their behaviour fingerprint, tests/report/fingerprint.py, before
# and after, the card's own new files aside). Checks the PDF: the
# agent, its file's SHA-256 and the protocol version; a caption per panel of the redrawn figures
# and each panel drawn with the agent's curve; every substituted claim of cross.csv in the table
# with the counts the CSV gives. Then the counts check runs against a CSV with one verdict
# changed and must fail. `card` without AGENT is refused with one line.
# Usage: card_test.sh SOURCE_DIR BUILD_DIR PYTHON3 [KEEP_DIR]
set -euo pipefail
src=$1 build=$2 python=$3
tmp=${4:-$(mktemp -d)}
mkdir -p "$tmp"
[ -n "${4:-}" ] || trap 'rm -rf "$tmp"' EXIT
fail() { echo "card_test: FAIL: $*" >&2; exit 1; }

rm -rf "$tmp/spec" && cp -r "$src/spec" "$tmp/spec"
sed -i 's/^cap = 5000 /cap = 300 /' "$tmp/spec/scenarios/base.toml"
grep -q '^cap = 300 ' "$tmp/spec/scenarios/base.toml" || fail "could not cut the cap in the spec copy"
export TWOFACETS_SPEC_DIR=$tmp/spec
agent="$python examples/agents/boltzmann_q.py"
args=(NO_BUILD=1 BUILD="$build" JOBS=2 SEEDS=0-2 RESULTS="$tmp/results" REPORT_DIR="$tmp/report" STUDY_SEEDS=test
      CURVE_REPLICATES=50 POWER_REPLICATES=50)

if make -s -C "$src" -f Makefile.paper card "${args[@]}" >"$tmp/noagent.log" 2>&1; then fail "card without AGENT succeeded"; fi
grep -q "card: give the agent's command" "$tmp/noagent.log" || fail "card without AGENT: $(cat "$tmp/noagent.log")"

# The main job's runs and claims first: the card must reuse them.
make -s -C "$src" -f Makefile.paper claims curves textbook "${args[@]}" >"$tmp/main.log" 2>&1 \
  || { tail -30 "$tmp/main.log" >&2; fail "make claims curves textbook failed"; }
before=$(stat -c %Y "$tmp/results/S1/rbe/epochs.csv" "$tmp/results/claims.csv" "$tmp/results/curves/S1/rbe/curves.csv")
"$python" "$src/tests/report/fingerprint.py" "$src" "$tmp/results" "$tmp/report" > "$tmp/main.sha256"
sleep 1
make -s -C "$src" -f Makefile.paper card AGENT="$agent" "${args[@]}" >"$tmp/card.log" 2>&1 \
  || { tail -30 "$tmp/card.log" >&2; fail "make card failed"; }
after=$(stat -c %Y "$tmp/results/S1/rbe/epochs.csv" "$tmp/results/claims.csv" "$tmp/results/curves/S1/rbe/curves.csv")
[ "$before" = "$after" ] || fail "the card ran the main job's runs, claims or curves again"
# The card's own files: the agent's runs and curves, its folder under results/card, gen/card.
"$python" "$src/tests/report/fingerprint.py" "$src" "$tmp/results" "$tmp/report" |
  grep -Ev '  (results/(curves/)?[^/]+/boltzmann_q/|results/card/|gen/card/)' > "$tmp/after.sha256"
"$python" "$src/tests/report/fingerprint.py" --diff "$tmp/main.sha256" "$tmp/after.sha256" > "$tmp/fingerprint.diff" ||
  fail "the card changed the main job's files: $(head -5 "$tmp/fingerprint.diff" | tr '\n' ' ')"
make -q -C "$src" -f Makefile.paper card AGENT="$agent" "${args[@]}" || fail "card is not up to date after it was made"

pdf=$tmp/report/card.pdf
[ -s "$pdf" ] || fail "no $pdf"
pages=$(pdfinfo "$pdf" | awk '/^Pages:/ {print $2}')
[ "${pages:-0}" -ge 4 ] || fail "$pdf has ${pages:-0} pages"
pdftotext -layout "$pdf" "$tmp/card.txt"
tr '\n' ' ' < "$tmp/card.txt" | tr -s ' ' > "$tmp/flat.txt"
grep -qF "Report card: boltzmann_q" "$tmp/flat.txt" || fail "no title naming the agent"
sha=$(sha256sum "$src/examples/agents/boltzmann_q.py" | cut -c1-64)
tr -d ' ' < "$tmp/flat.txt" | grep -qF "$sha" || fail "the agent file's SHA-256 $sha is not in the PDF"
grep -qF "Protocol version 1" "$tmp/flat.txt" || fail "no protocol version"

# Every panel: its caption, the picture read by pdflatex, the agent's curve in it.
tr -d '\n' < "$tmp/report/card.build.log" > "$tmp/buildlog.txt"  # pdflatex's log breaks lines at 79
panels=$(sed -n 's/^TF_PANELS := //p' "$tmp/report/gen/plan.mk")
[ -n "$panels" ] || fail "no panels in plan.mk"
for p in $panels; do
  grep -qF "Panel $p of the redrawn figures" "$tmp/flat.txt" || fail "no caption for panel $p"
  grep -qF "card/fig/$p.tex" "$tmp/buildlog.txt" || fail "pdflatex did not read panel $p"
  grep -qF 'boltzmann\_q' "$tmp/report/gen/card/fig/$p.tex" || fail "panel $p has no curve of the agent"
  [ -s "$tmp/report/gen/card/fig/$p.tex.$(( $(wc -w <<<"$(sed -n "s/^TF_PANEL_PAIRS.$p := //p" "$tmp/report/gen/plan.mk")") + 1 )).dat" ] ||
    fail "panel $p: the agent's rows were not drawn"
done

# The textbook mazes: every panel of the redrawn Figures 8.4 and 8.5, with the agent's curve
# (its rows in the panel's last table, from its own steps.csv on the textbook's test seeds).
pictures=$(sed -n 's/^TB_PICTURES := //p' "$tmp/report/gen/textbook.mk")
[ -n "$pictures" ] || fail "no textbook pictures in textbook.mk"
for s in blocking shortcut; do
  [ -s "$tmp/results/$s/boltzmann_q/steps.csv" ] || fail "the agent did not play $s"
done
"$python" - "$tmp/results" <<'PY' || fail "the agent's textbook curves"
import csv, sys
r = sys.argv[1]
for s, budget in (("blocking", 3000), ("shortcut", 6000)):
    rows = list(csv.DictReader(open(f"{r}/card/boltzmann_q/textbook/{s}.csv")))
    assert {x["agent"] for x in rows} == {"boltzmann_q"}, f"{s}: agents {set(x['agent'] for x in rows)}"
    assert rows[-1]["step"] == str(budget) and (rows[0]["first_seed"], rows[0]["last_seed"]) == ("0", "9"), rows[-1]
    # The mean at the budget is the mean over seeds of the agent's steps.csv at its last step.
    goals = {}
    for x in csv.DictReader(open(f"{r}/{s}/boltzmann_q/steps.csv")):
        if int(x["step"]) == budget:
            goals[x["seed"]] = float(x["cumulative_reward"])
    assert len(goals) == 10, f"{s}: {len(goals)} seeds at step {budget}"
    mean = sum(goals.values()) / len(goals)
    assert abs(float(rows[-1]["mean"]) - mean) <= 1e-9 * max(1, mean), f"{s}: mean {rows[-1]['mean']}, steps.csv {mean}"
PY
for p in $pictures; do
  grep -qF "Panel $p of the redrawn textbook figures" "$tmp/flat.txt" || fail "no caption for textbook panel $p"
  grep -qF "card/fig/$p.tex" "$tmp/buildlog.txt" || fail "pdflatex did not read textbook panel $p"
  n=$(( $(sed -n 's/^n = //p' "$tmp/report/gen/fig/$p.gp") + 1 ))
  [ -s "$tmp/report/gen/card/fig/$p.tex.$n.dat" ] || fail "textbook panel $p: the agent's rows were not drawn"
  grep -qF 'boltzmann\_q' "$tmp/report/gen/card/fig/$p.tex" || fail "textbook panel $p has no curve of the agent"
done

# The claims table: every substituted claim's row, and the counts sentence equal to the CSV's.
check_counts() {  # CSV: the sentence "Of the N claims ...: k verdict, ..." must give its counts
  "$python" - "$1" "$tmp/flat.txt" <<'PY'
import collections, csv, re, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
text = open(sys.argv[2]).read()
m = re.search(r"Of the (\d+) claims with boltzmann_q in the place of RBE, DAE or RB-DAE: ([^.]*)\.", text)
assert m, "no counts sentence"
assert int(m.group(1)) == len(rows), f"{m.group(1)} claims in the PDF, {len(rows)} in the CSV"
said = {v: int(n) for n, v in re.findall(r"(\d+) ([a-z ]+?)(?:,|$)", m.group(2))}
want = collections.Counter(r["verdict"].replace("_", " ") for r in rows)
assert said == dict(want), f"PDF counts {said}, CSV {dict(want)}"
for r in rows:
    claim, rest = r["claim"].split(":")
    assert re.search(rf"\b{claim} {rest.split('=')[0]} ", text), f"no row {r['claim']}"
PY
}
cross=$tmp/results/card/boltzmann_q/cross.csv
check_counts "$cross" || fail "the claims table does not match $cross"
# The check fails on a CSV with one verdict changed.
"$python" - "$cross" "$tmp/changed.csv" <<'PY'
import csv, sys
text = open(sys.argv[1]).read().splitlines(True)
head = [l for l in text if l.startswith("#")]
rows = list(csv.DictReader(l for l in text if not l.startswith("#")))
i = next(k for k, r in enumerate(rows) if r["verdict"] != "reproduced")
rows[i]["verdict"] = "reproduced"
with open(sys.argv[2], "w", newline="") as f:
    f.writelines(head)
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
PY
if check_counts "$tmp/changed.csv" 2>/dev/null; then fail "the counts check passed on a changed CSV"; fi
echo "card_test: all checks passed"
