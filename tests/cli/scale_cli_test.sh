#!/usr/bin/env bash
# The scale study's command line refuses bad input with exit 2, one line and nothing written
# (issue 15 item 3; spec/algorithms.md G4-G6): a bad side for `maze generate --size`, a triple
# whose S1 or S2 change breaks M5 or M6 for `maze check-triple`, and bad flags or plan entries
# for `twofacets scale` (which are refused before anything runs, so this test runs nothing).
# Usage: scale_cli_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR (tests/data)
set -u
# shellcheck source=../reproduce/study_script_lib.sh
source "$(dirname "$0")/../reproduce/study_script_lib.sh"

PLAN=$DATA/plans/tiny_scale.toml
scale() { "$BIN" scale run --plan "$PLAN" --figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" --spec "$SPEC" "$@"; }
"$BIN" maze generate --size 15 --count 2 --seed 1 --out g --spec "$SPEC" 2>/dev/null || fail "maze generate --size 15"
"$BIN" maze check-triple g/1 | grep -q 'S1 (M5) and S2 (M6) hold' && ok "check-triple passes a generated triple" ||
  fail "check-triple g/1"
mkdir -p bad1 bad2
cp g/0/M1.maze g/0/M3.maze bad1/ && cp g/0/M1.maze bad1/M2.maze
cp g/0/M1.maze g/0/M2.maze bad2/ && cp g/0/M1.maze bad2/M3.maze
expect_error '^twofacets: bad1/M2.maze: S1 \(M5\): a shortest path of the first maze is still open' \
  "check-triple refuses an S1 change that blocks nothing" "$BIN" maze check-triple bad1
expect_error '^twofacets: bad2/M3.maze: S2 \(M6\): exactly one block must be removed' \
  "check-triple refuses an S2 change that removes nothing" "$BIN" maze check-triple bad2
for side in 8 5 65 abc; do
  expect_error "size|side" "maze generate --size $side" "$BIN" maze generate --size $side --count 1 --seed 1 --out gs$side --spec "$SPEC"
  [ -e gs$side ] && fail "--size $side wrote gs$side"
done

# The study's refusals: nothing written.
expect_error 'only --seeds test' "scale --seeds 0-3" scale --out x1 --seeds 0-3
sed 's/^side = 15/side = 16/' "$PLAN" >bad_side.toml
expect_error 'bad_side.toml:[0-9]+:[0-9]+: .*maze side 16 must be odd' "a bad side in the plan" \
  "$BIN" scale run --plan bad_side.toml --figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" --spec "$SPEC" --out x2
sed 's/^measure = "shortcut_epochs"/measure = "readapt_epochs"/' "$PLAN" >bad_measure.toml
expect_error 'bad_measure.toml:[0-9]+:[0-9]+: .*changes to M3' "a measure of the other scenario" \
  "$BIN" scale run --plan bad_measure.toml --figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" --spec "$SPEC" --out x3
# A claim's unit is the maze: one test triple at a claim's side is refused when the plan is read,
# before any point is computed (issues 21 and 23).
sed 's/^test_mazes = 2/test_mazes = 1/' "$PLAN" >one_seed.toml
expect_error 'one_seed.toml:[0-9]+:[0-9]+: side 15 gives claim .* one maze under test_mazes' \
  "one test maze" "$BIN" scale run --plan one_seed.toml --figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" \
  --spec "$SPEC" --out x4 --seeds test
# A claim comparing an agent with itself (issue 23).
sed 's/^agents = \["rbe", "dae"\]/agents = ["rbe", "rbe"]/' "$PLAN" >self.toml
grep -q 'agents = \["rbe", "rbe"\]' self.toml || fail "self.toml: the edit did not apply"
expect_error 'self.toml:[0-9]+:[0-9]+: a claim compares two different agents' "a claim of rbe against rbe" \
  "$BIN" scale run --plan self.toml --figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" --spec "$SPEC" --out x5 --seeds test
for x in x1 x2 x3 x4 x5; do [ -e $x ] && fail "a refused study wrote $x"; done


[ "$failures" -eq 0 ] && echo "scale_cli_test: all passed" || { echo "scale_cli_test: $failures failure(s)"; exit 1; }
