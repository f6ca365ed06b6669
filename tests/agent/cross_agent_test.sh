#!/usr/bin/env bash
# Issue 24 item 3: `cross run --agent-cmd` re-tests every claim naming RBE, DAE or RB-DAE with an
# external agent (examples/agents/boltzmann_q.py) in that agent's place, on a small results
# folder (3 seeds, the cap cut to 300 steps so that Python plays 200 epochs in seconds). Checks:
# the rows are the family cross, one per (claim, replaced agent); a threshold claim's effect is
# the agent's own rows' location (computed here with awk from its epochs.csv); the verdicts are
# printed beside the paper agent's; the agent's runs are complete, reused on a second call and
# byte-identical whatever the thread count; `cross tex` on its folder writes the card's table;
# every mismatch with the paper agents' runs (seeds, scenario parameters, missing runs, a folder
# holding other results) is one line, exit 2, nothing written; an agent flag without --agent-cmd
# is refused.
# Usage: cross_agent_test.sh TWOFACETS SPEC_DIR EXAMPLES_DIR PYTHON3
source "$(dirname "$0")/../cli/cli_script_lib.sh"
examples=${3:?usage: cross_agent_test.sh TWOFACETS SPEC_DIR EXAMPLES_DIR PYTHON3}
python=${4:?usage: cross_agent_test.sh TWOFACETS SPEC_DIR EXAMPLES_DIR PYTHON3}
agent="$python $examples/boltzmann_q.py"
r=$tmp/r
cap=(--set epoch.cap=300)

for s in S1 S2; do
  for a in q_tmin0.05 q_tmin1.5 q_tmin2 rbe dae rbdae; do
    "$bin" run --scenario $s --agent $a --seeds 0-2 "${cap[@]}" --out "$r/$s/$a" --threads 2 || fail "run $s $a"
  done
done
"$bin" claims --results "$r" "${cap[@]}" --family paper --out "$r/claims.csv" --power-replicates 50 --threads 2 || fail "claims"

plan=$spec/../reproduce/cross.toml
cross() { "$bin" cross run --plan "$plan" --results "$r" --power-replicates 50 --agent-cmd "$agent" "$@"; }

# refuse CASE PATTERN ARGS...: exit 2, one line matching PATTERN, no --out folder written.
refuse() {
  local name=$1 pattern=$2
  shift 2
  cross --out "$tmp/$name" "$@" >"$tmp/$name.stdout" 2>"$tmp/$name.err"
  local got=$?
  [ "$got" -eq 2 ] || fail "$name: exit $got, expected 2: $(cat "$tmp/$name.err")"
  [ "$(wc -l <"$tmp/$name.err")" -eq 1 ] || fail "$name: not one line: $(cat "$tmp/$name.err")"
  grep -Eq -- "$pattern" "$tmp/$name.err" || fail "$name: '$(cat "$tmp/$name.err")' does not match '$pattern'"
  [ ! -e "$tmp/$name" ] || fail "$name: $tmp/$name was written"
}
refuse params "on S1: the external agent's scenario parameters differ from those of .*/S1/.*manifest.json \(epoch.cap: 5000 here, 300 there\)"
refuse seeds "^twofacets: --seeds 0-9: the paper agents' runs in .* have seeds 0-2" "${cap[@]}" --seeds 0-9
mkdir -p "$tmp/empty"
"$bin" cross run --plan "$plan" --results "$tmp/empty" --agent-cmd "$agent" --out "$tmp/missing" 2>"$tmp/missing.err"
[ $? -eq 2 ] && grep -q "manifest.json: cannot open file (the run of .* on S1 that the substituted claims compare with" "$tmp/missing.err" ||
  fail "missing paper runs: $(cat "$tmp/missing.err")"
[ ! -e "$r/S1/boltzmann_q" ] || fail "a refused call created the agent's folder"
[ ! -e "$tmp/missing" ] || fail "a refused call created its --out folder"
# The agent's flags need --agent-cmd (the textbook comparison reads none of them).
for flag in "--seeds 0-2" "--agent-name x" "--agent-timeout 5" "--set epoch.cap=300" "--agent-replace"; do
  # shellcheck disable=SC2086
  "$bin" cross run --plan "$plan" --results "$r" --out "$tmp/noagent" $flag >/dev/null 2>"$tmp/noagent.err"
  got=$?
  [ $got -eq 2 ] && grep -q -- "--agent-cmd" "$tmp/noagent.err" || fail "$flag without --agent-cmd: exit $got: $(cat "$tmp/noagent.err")"
  [ ! -e "$tmp/noagent" ] || fail "$flag without --agent-cmd wrote $tmp/noagent"
done
refuse timeout "^twofacets: --agent-timeout 0: must be above 0" "${cap[@]}" --agent-timeout 0

# The substituted claims, the agent played on two threads; then the card's table from its folder.
cross "${cap[@]}" --out "$r/cross" --threads 2 >"$tmp/first.stdout" 2>"$tmp/first.err" ||
  fail "cross run --agent-cmd: $(cat "$tmp/first.err")"
"$bin" cross tex --plan "$plan" --study "$r/cross" --results "$r" --out "$r/crosstex" 2>"$tmp/tex.err" ||
  fail "cross tex on the agent's folder: $(cat "$tmp/tex.err")"
[ ! -e "$r/crosstex/cross-table.tex" ] || fail "cross tex wrote the textbook comparison's table for the agent's folder"
grep -q "boltzmann_q on S1, seeds 0-2: played into" "$tmp/first.err" || fail "S1 not played: $(cat "$tmp/first.err")"
"$bin" verify "$r/S1/boltzmann_q" "$r/S2/boltzmann_q" "$r/cross" >/dev/null || fail "the agent's runs or verdicts do not verify"
# O6a for an external agent's runs: expected with the reader's scenario, root seed and --set, the
# program as its manifest records it; read without the cap they were made with, refused.
view=$tmp/view && mkdir -p "$view/S1" && ln -s "$r/S1/boltzmann_q" "$view/S1/boltzmann_q"
"$bin" curves --results "$view" "${cap[@]}" --out "$tmp/curves-ok" --replicates 10 >/dev/null 2>"$tmp/curves.err" ||
  fail "curves on the agent's runs: $(cat "$tmp/curves.err")"
"$bin" curves --results "$view" --out "$tmp/curves-no" --replicates 10 >/dev/null 2>"$tmp/curves.err"
[ $? -eq 2 ] && grep -q "boltzmann_q/epochs.csv: made with epoch.cap=300, expected 5000" "$tmp/curves.err" &&
  [ "$(wc -l <"$tmp/curves.err")" -eq 1 ] || fail "curves without the runs' --set: $(cat "$tmp/curves.err")"
# The rows, and every threshold claim on a window mean with the agent: its effect is the
# location (mean or median, the claim's estimand) of the agent's per-seed window means, computed
# here from its epochs.csv, minus the threshold; at least one with seeds that differ.
"$python" - "$r" "$spec/claims.toml" "$tmp/first.stdout" <<'PY' || fail "the substituted claims' rows"
import csv, statistics, sys, tomllib
r, claims_path, stdout = sys.argv[1:]
def table(path):
    return list(csv.DictReader(l for l in open(path) if not l.startswith("#")))
rows = table(r + "/cross/cross.csv")
claims = {c["id"]: c for c in tomllib.load(open(claims_path, "rb"))["claim"]}
bad = [x["claim"] for x in rows if x["family"] != "cross" or x.get("role", "exploratory") != "exploratory"]
assert not bad, f"not in the exploratory family cross: {bad}"
expected = [f"{c['id']}:{a}=boltzmann_q" for c in claims.values() if c["scenario"] in ("S1", "S2")
            for a in c["agents"] if a in ("rbe", "dae", "rbdae")]
got = [x["claim"] for x in rows]
assert sorted(got) == sorted(expected), f"ids {got}, expected {expected}"
lines = open(stdout).read().splitlines()
assert len(lines) == len(rows) and all("paper's agent: " in l for l in lines), "stdout: not each verdict beside the paper's"
checked = varied = 0
for x in rows:
    c = claims[x["claim"].split(":")[0]]
    if c["kind"] != "threshold" or c["summary"] != "mean" or c["metric"] not in ("steps", "estimation_error"):
        continue
    first, last = c["windows"][0]
    per = {}
    for e in table(f"{r}/{c['scenario']}/boltzmann_q/epochs.csv"):
        if first <= int(e["epoch"]) <= last:
            per.setdefault(e["seed"], []).append(float(e[c["metric"]]))
    means = [sum(v) / len(v) for v in per.values()]
    assert len(means) == 3, f"{x['claim']}: {len(means)} seeds"
    effect = float(x["effect"])
    options = [statistics.mean(means) - c["threshold"], statistics.median(means) - c["threshold"]]
    assert min(abs(o - effect) for o in options) <= 1e-9 * max(1, abs(effect)), \
        f"{x['claim']}: effect {effect}, the agent's rows give {options}"
    checked += 1
    varied += len(set(means)) > 1
assert checked >= 4 and varied >= 1, f"{checked} threshold claims checked, {varied} with seeds that differ"
PY
grep -q 'C7 & \\texttt{dae}' "$r/crosstex/cross-agent-table.tex" || fail "the table has no row C7 / dae"
grep -q "S1/boltzmann_q/epochs.csv" "$r/cross/cross.json" || fail "the sidecar does not name the agent's epochs.csv"

# A second call reuses the runs and writes the same verdicts.
cp "$r/cross/cross.csv" "$tmp/first.csv"
cross "${cap[@]}" --out "$r/cross" --threads 2 >/dev/null 2>"$tmp/second.err" || fail "second call"
grep -q "boltzmann_q on S1, seeds 0-2: reused" "$tmp/second.err" || fail "not reused: $(cat "$tmp/second.err")"
cmp -s "$tmp/first.csv" "$r/cross/cross.csv" || fail "the reused runs gave other verdicts"

# One thread, played again: the same bytes.
cp "$r/S1/boltzmann_q/epochs.csv" "$tmp/two-threads.csv"
cross "${cap[@]}" --out "$r/cross" --threads 1 --agent-replace >/dev/null 2>"$tmp/third.err" ||
  fail "--agent-replace: $(cat "$tmp/third.err")"
grep -q "played into" "$tmp/third.err" || fail "--agent-replace did not play again"
cmp -s "$tmp/two-threads.csv" "$r/S1/boltzmann_q/epochs.csv" || fail "epochs.csv differs between 1 and 2 threads"
cmp -s "$tmp/first.csv" "$r/cross/cross.csv" || fail "cross.csv differs between 1 and 2 threads"

# A folder holding another agent's results under the name is refused unless --replace.
"$bin" run --scenario S2 --agent-cmd "$python $examples/random_agent.py" --agent-name boltzmann_q --seeds 0-2 "${cap[@]}" \
  --out "$r/S2/boltzmann_q" --replace >/dev/null 2>&1 || fail "run random_agent.py"
refuse other "results of boltzmann_q on S2 in .*/S2/boltzmann_q: the folder already holds results" "${cap[@]}"
[ ! -e "$tmp/other" ] || fail "the refused call wrote its --out folder"

finish
