#!/usr/bin/env bash
# Identity, not just integrity (issue 22 item 3; spec/algorithms.md O6a, O11a): every reader
# refuses a file that is intact but not the one it expects, with exit 2 and one line naming the
# file and the difference, and `verify` refuses what the readers refuse. The hostile user's cases:
#  (a) a stochastic point made by a plan with other alarm pairs or figure agents is not adopted
#      by the real plan's rerun or finishing pass, and `verify` refuses a point of another run
#      copied into a finished study;
#  (b) `stochastic tex`, `mechanism tex`, `scale tex` refuse a table copied from another run;
#  (c) `claims`, `aa`, `curves`, `cross run`, `textbook run` refuse a pair folder run with --set
#      or another root seed under the preset's name;
#  (d) `verify` refuses what `merge` refuses, and a half-committed `curves` seen from inside;
#  (e) a study run into a folder holding another study leaves it as it was.
# Small: a spec copy with 10 epochs, 6 seeds; the studies on tiny plans at 3 seeds.
# Usage: identity_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR (tests/data)
set -u
# shellcheck source=study_script_lib.sh
source "$(dirname "$0")/study_script_lib.sh"

# A spec whose scenarios run 10 epochs: what every reader below is told to expect (--spec t).
cp -r "$SPEC" t
sed -i 's/^count = 200 /count = 10 /; s/^change_epoch = 81 /change_epoch = 5 /' t/scenarios/base.toml
cp -r t t7
sed -i 's/^root_seed = .*/root_seed = 7/' t7/run.toml
cat > claims.toml <<'CLAIMS'
[family]
alpha = 0.05
bootstrap = 200
confidence = 0.95

[[claim]]
id = "c1"
statement = "rbdae takes fewer steps than dae after the change"
scenario = "S1"
metric = "steps"
summary = "mean"
windows = [[5, 10]]
kind = "compare"
agents = ["rbdae", "dae"]
direction = "less"
estimand = "mean"
unit = "seed"
pairing = "independent"
test = "welch"
CLAIMS
run() { "$BIN" run --seeds 0-5 --threads 1 "$@" >/dev/null 2>run.err || fail "run $*: $(cat run.err)"; }
run --spec t --scenario S1 --agent dae --out good/S1/dae
run --spec t --scenario S1 --agent rbdae --out good/S1/rbdae
"$BIN" claims --results good --claims claims.toml --spec t --out good-claims.csv --power-replicates 10 --no-mde \
  >/dev/null 2>err.txt && ok "claims reads the runs it expects" || fail "claims on good: $(cat err.txt)"

# (c) The same folder with rbdae run without its detector, or under another root seed.
cp -r good noset && rm -r noset/S1/rbdae
run --spec t --scenario S1 --agent rbdae --set detector.enabled=false --out noset/S1/rbdae
cp -r good seed7 && rm -r seed7/S1/rbdae
run --spec t7 --scenario S1 --agent rbdae --out seed7/S1/rbdae
NOSET='^twofacets: noset/S1/rbdae/epochs.csv: made with detector.enabled=false, expected true '
SEED7='^twofacets: seed7/S1/rbdae/epochs.csv: made with root seed 7, expected 2006 '
for d in noset seed7; do
  pattern=$NOSET; [ $d = seed7 ] && pattern=$SEED7
  expect_error "$pattern" "(c) claims refuses $d" "$BIN" claims --results $d --claims claims.toml --spec t --out c.csv \
    --power-replicates 10 --no-mde
  [ ! -e c.csv ] || fail "(c) claims on $d wrote c.csv"
  expect_error "$pattern" "(c) aa refuses $d" "$BIN" aa --results $d --claims claims.toml --spec t --out aa.csv --repeats 5
  expect_error "$pattern" "(c) curves refuses $d" "$BIN" curves --results $d --spec t --out cv --replicates 10
  [ ! -e cv ] || fail "(c) curves on $d wrote cv"
done
# A reader told the runs' override reads them: curves --set detector.enabled=false on that pair alone.
mkdir -p ns/S1 && cp -r noset/S1/rbdae ns/S1/rbdae
"$BIN" curves --results ns --spec t --set detector.enabled=false --out nscv --replicates 10 >/dev/null 2>err.txt &&
  ok "(c) curves --set reads the runs made with it" || fail "(c) curves --set: $(cat err.txt)"
# cross: the learners standing in for the claim's agents, one of them under another root seed.
for l in egreedy_q dynaq dynaq_plus action_bonus; do run --spec t --scenario S1 --agent $l --out learners/S1/$l; done
rm -r learners/S1/egreedy_q && run --spec t7 --scenario S1 --agent egreedy_q --out learners/S1/egreedy_q
expect_error '^twofacets: learners/S1/egreedy_q/epochs.csv: made with root seed 7, expected 2006 ' "(c) cross run refuses a learner of another root seed" \
  "$BIN" cross run --plan "$REPRO/cross.toml" --results learners --claims claims.toml --spec t --out cross --power-replicates 10
# textbook: the first pair's steps.csv run with another learning rate.
"$BIN" run --spec t --scenario blocking --agent egreedy_q --seeds 0-1 --set learning.rate=0.5 --out tb/blocking/egreedy_q \
  >/dev/null 2>run.err || fail "textbook run: $(cat run.err)"
expect_error '^twofacets: tb/blocking/egreedy_q/steps.csv: made with learning.rate=0.5, expected 1' "(c) textbook run refuses a --set run" \
  "$BIN" textbook run --plan "$REPRO/textbook.toml" --results tb --spec t --out tbout

# (d) verify refuses what merge refuses: a pair folder of another sweep (sweep.json records other parameters).
PLAN=$DATA/plans/tiny.toml
SMALL=(--threads 1 --spec t --seeds 0-5)
"$BIN" sweep --plan "$PLAN" --out sw "${SMALL[@]}" >/dev/null 2>err.txt || fail "sweep: $(cat err.txt)"
"$BIN" sweep --plan "$PLAN" --out sw2 "${SMALL[@]}" --set learning.rate=0.5 >/dev/null 2>err.txt || fail "sweep 2: $(cat err.txt)"
rm -r sw/S2/rbdae && cp -r sw2/S2/rbdae sw/S2/rbdae
"$BIN" merge --plan "$PLAN" --out sw --seeds 0-5 >/dev/null 2>merge.err && fail "(d) merge took the mixed folder"
expect_error '^twofacets: .*sw/S2/rbdae/manifest.json: its parameters are not those sw/sweep.json records' \
  "(d) verify refuses the mixed sweep folder merge refuses" "$BIN" verify sw
# A chunk of another sweep in a pair's chunks/ (its seal names other parameters).
"$BIN" sweep --plan "$PLAN" --out sw3 "${SMALL[@]}" >/dev/null 2>&1
chunk=$(cd sw3/S1/q_tmin0.05/chunks && ls | grep -v '\.seal$' | head -1)
cp sw2/S1/q_tmin0.05/chunks/"$chunk" sw3/S1/q_tmin0.05/chunks/"$chunk"
cp sw2/S1/q_tmin0.05/chunks/"$chunk".seal sw3/S1/q_tmin0.05/chunks/"$chunk".seal 2>/dev/null
"$BIN" merge --plan "$PLAN" --out sw3 --seeds 0-5 >/dev/null 2>&1 && fail "(d) merge took another sweep's chunk"
expect_error "^twofacets: .*sw3/S1/q_tmin0.05/chunks/$chunk" "(d) verify refuses the chunk merge refuses" "$BIN" verify sw3
# A half-committed curves, seen from a pair's folder: the staging list in the output folder.
"$BIN" curves --results good --spec t --out cv --replicates 10 >/dev/null 2>&1 || fail "curves on good"
# (the list names no file: what a kill leaves after the commit point, src/io/staged_files.cpp)
mkdir -p cv/.twofacets-staging.1.1 && : > cv/.twofacets-staging.1.1/.commit-list
expect_error '^twofacets: cv/\.twofacets-staging\.1\.1: a write into cv was interrupted' \
  "(d) verify of a pair's curves refuses a half-committed curves" "$BIN" verify cv/S1/rbdae
expect_error '^twofacets: cv/\.twofacets-staging\.1\.1: a write into cv was interrupted' \
  "(d) verify of one curves.csv refuses a half-committed curves" "$BIN" verify cv/S1/rbdae/curves.csv

# The studies on a figures plan of four pairs (the claim's two, the alarm pair's twin in S2).
cat > fig.toml <<'FIG'
chunk_seeds = 3
seeds = "0-5"
test_seeds = "0-2"
[[figure]]
id = "a"
caption = "the claim's pairs"
section = "3"
scenario = "S1"
agents = ["dae", "rbdae"]
metrics = ["steps"]
[[figure]]
id = "b"
caption = "an alarm pair"
section = "4"
scenario = "S2"
agents = ["rbe", "rbdae"]
metrics = ["steps"]
FIG
stoch_plan() {  # FILE FIGURE-AGENTS
  printf '%s\n' 'slips = [0, 0.1]' 'bootstrap = 200' 'power_replicates = 10' 'quiet = "2-4"' '[[alarm]]' 'agent = "rbdae"' \
    'twin = "rbe"' '[figure]' "agents = $2" >"$1"
}
stoch_plan real.toml '["rbe", "rbdae"]'
stoch_plan other.toml '["rbe"]'
STUDY=(--figures fig.toml --claims claims.toml --spec t --power-replicates 10 --threads 1)
stoch() { "$BIN" stochastic run "${STUDY[@]}" "$@" >/dev/null 2>stoch.err || fail "stochastic $*: $(cat stoch.err)"; }
# (a) A finished run of the other plan, then the real plan's rerun into the same folder.
stoch --plan other.toml --seeds 0-2 --out st
cp -r st st-before
expect_error '^twofacets: st/p0/manifest.json: a point made with other inputs \(extra.figure_agents: "rbe", expected "rbe rbdae"\)' \
  "(a) the real plan's rerun refuses the other plan's point" "$BIN" stochastic run --plan real.toml "${STUDY[@]}" --seeds 0-2 --out st
diff -r --exclude='.twofacets-*.lock' st-before st >/dev/null && ok "(a) the folder is as it was" || fail "(a) st changed"
# The same for the finishing pass after a shard of the other plan.
"$BIN" stochastic run --plan other.toml "${STUDY[@]}" --seeds 0-2 --out sh --shard 0/1 >/dev/null 2>&1
expect_error '^twofacets: sh/p0/manifest.json: a point made with other inputs \(extra.figure_agents' \
  "(a) the real plan's finishing pass refuses the other plan's shard" "$BIN" stochastic run --plan real.toml "${STUDY[@]}" --seeds 0-2 --out sh
# --replace computes it again; the result is the real plan's own.
stoch --plan real.toml --seeds 0-2 --out st --replace
stoch --plan real.toml --seeds 0-2 --out st-real
[ -s st/curves.csv ] && cmp -s <(rows st/curves.csv) <(rows st-real/curves.csv) && ok "(a) --replace gives the real plan's curves" || fail "(a) curves differ after --replace"

# (b) tex refuses a table copied from another run of the study (its manifest records another seal).
stoch --plan real.toml --seeds 3-5 --out st-other
for t in table verdicts alarms; do
  rm -rf stx && cp -r st-real stx && cp st-other/$t.csv stx/$t.csv && cp st-other/$t.csv.seal stx/$t.csv.seal
  expect_error "^twofacets: stx/$t.csv: not the $t.csv stx/manifest.json records" "(b) stochastic tex refuses another run's $t.csv" \
    "$BIN" stochastic tex --study stx --out gen
done
"$BIN" stochastic tex --study st-real --out gen >/dev/null 2>err.txt && ok "(b) stochastic tex reads its own run" || fail "(b) tex: $(cat err.txt)"
# (a) verify: a point of another run copied into a finished study is not the one its manifest records.
"$BIN" verify st-real >/dev/null 2>err.txt && ok "(a) verify: the study is intact" || fail "(a) verify st-real: $(cat err.txt)"
rm -rf stp && cp -r st-real stp && rm -r stp/p0 && cp -r st-other/p0 stp/p0
expect_error '^twofacets: stp/p0/manifest.json: a point made with other inputs than stp/manifest.json records' \
  "(a) verify refuses a point of another run in a finished study" "$BIN" verify stp
# The tiny mechanism grid, its probe on 2 seeds (the spec's 200 epochs: its windows are 41-200).
sed "s/^seeds = 3$/seeds = 2/" "$DATA/plans/tiny_mechanism.toml" >mech.toml
STUDY_FULL=(--figures fig.toml --claims claims.toml --spec "$SPEC" --power-replicates 10 --threads 1)
"$BIN" mechanism run --plan mech.toml "${STUDY_FULL[@]}" --seeds 0-2 --out m1 >/dev/null 2>mech.err || fail "mechanism 1: $(cat mech.err)"
"$BIN" mechanism run --plan mech.toml "${STUDY_FULL[@]}" --seeds 2-4 --out m2 >/dev/null 2>mech.err || fail "mechanism 2: $(cat mech.err)"
cp m2/grid.csv m1/grid.csv && cp m2/grid.csv.seal m1/grid.csv.seal
expect_error '^twofacets: m1/grid.csv: not the grid.csv m1/manifest.json records' "(b) mechanism tex refuses another run's grid.csv" \
  "$BIN" mechanism tex --study m1 --out gen

# (e) A study run into a folder holding another study: refused, the folder as it was.
cp -r st-real st-keep
expect_error '^twofacets: st-real/manifest.json: the folder holds the stochastic study, not a mechanism study' \
  "(e) mechanism run into the stochastic study's folder" "$BIN" mechanism run --plan mech.toml "${STUDY_FULL[@]}" --seeds 0-2 --out st-real
diff -r --exclude='.twofacets-*.lock' st-keep st-real >/dev/null && ok "(e) the stochastic study is as it was" || fail "(e) st-real changed"
expect_error '^twofacets: good/S1/dae/manifest.json: the folder holds a run of S1/dae, not a stochastic study' \
  "(e) a study run into a run's folder" "$BIN" stochastic run --plan real.toml "${STUDY[@]}" --seeds 0-2 --out good/S1/dae

[ "$failures" -eq 0 ] || { echo "$failures failure(s)" >&2; exit 1; }
echo "identity_test: all passed"
