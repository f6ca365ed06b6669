#!/usr/bin/env bash
# `twofacets game` refuses bad game data (spec/algorithms.md W1): a payoff matrix of the wrong
# shape, a switch round past the end, a probability outside [0, 1], an unknown key, a bad plan:
# exit 2, one line naming file:line:col, and nothing written into --out.
source "$(dirname "$0")/cli_script_lib.sh"
repro=$(cd "$(dirname "$0")/../../reproduce" && pwd)
game="$spec/games/coordination.toml"
claims="$spec/games/coordination-claims.toml"

# refused_in EDITED REFUSED NAME EDIT_FROM EDIT_TO WHERE [TEXT]: the game file and its claims file
# in a plan beside them, the one named by EDITED (game or claims) with one edit; refused at line
# WHERE of the one named by REFUSED (with TEXT in the message, when given).
refused_in() {
  local which=$1 refusing=$2 name=$3 from=$4 to=$5 where=$6 text=${7-} dir="$tmp/$3"
  mkdir -p "$dir/out"
  cp "$game" "$dir/coordination.toml"
  cp "$claims" "$dir/coordination-claims.toml"
  local edited=$dir/coordination.toml refused_file=$dir/coordination.toml
  [ "$which" = claims ] && edited=$dir/coordination-claims.toml
  [ "$refusing" = claims ] && refused_file=$dir/coordination-claims.toml
  python3 - "$edited" "$from" "$to" <<'PY'
import sys
path, a, b = sys.argv[1:]
text = open(path).read()
assert a in text, a
open(path, "w").write(text.replace(a, b, 1))
PY
  sed -e 's#\.\./spec/games/##' "$repro/game.toml" > "$dir/game.toml"
  local err rc
  err=$("$bin" game run --plan "$dir/game.toml" --out "$dir/out" --seeds 0-1 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2 ($err)"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "$name: not one line: $err"
  case "$err" in
    "twofacets: $refused_file:$where:"*"$text"*) ;;
    *) fail "$name: expected twofacets: $refused_file:$where:...$text..., got: $err" ;;
  esac
  [ -z "$(ls -A "$dir/out")" ] || fail "$name: wrote into --out: $(ls -A "$dir/out")"
}
refused() { refused_in game game "$@"; }

refused payoff-shape 'payoff = [[1.0, 0.0], [0.0, 1.0]]' 'payoff = [[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]' 9
refused payoff-row 'payoff = [[1.0, 0.0], [0.0, 1.0]]' 'payoff = [[1.0, 0.0], [0.0]]' 9
# Sums over rounds of 1e100 and their squares overflow (issue 23: "Degrees of freedom argument is -nan").
refused payoff-huge 'payoff = [[1.0, 0.0], [0.0, 1.0]]' 'payoff = [[1e100, 0.0], [0.0, 1.0]]' 9
refused payoff-negative-huge 'payoff = [[1.0, 0.0], [0.0, 1.0]]' 'payoff = [[1.0, 0.0], [-2e6, 1.0]]' 9
refused switch-past-end 'switch_rounds = [1001, 2001, 3001]' 'switch_rounds = [1001, 2001, 4001]' 17
refused probability 'strategies = [[0.9, 0.1], [0.1, 0.9]' 'strategies = [[1.5, -0.5], [0.1, 0.9]' 16
# The claims' premises (issue 23, W1 and W9): a game or a claim whose number would not mean what
# the claim says is refused when read.
refused_in game claims switch-in-stationary-window 'switch_rounds = [1001, 2001, 3001]' 'switch_rounds = [501, 2001, 3001]' \
  41 "hold the opponent's switch at round 501"
refused_in game claims censored-switches 'run = 10 ' 'run = 5000 ' 19 'shorter than recoordination.run'
refused never-changing 'strategies = [[0.9, 0.1], [0.1, 0.9], [0.9, 0.1], [0.1, 0.9]]' \
  'strategies = [[0.9, 0.1], [0.9, 0.1], [0.9, 0.1], [0.9, 0.1]]' 16 'strategy 2 is strategy 1 again'
refused dominant 'payoff = [[1.0, 0.0], [0.0, 1.0]]' 'payoff = [[1.0, 1.0], [0.0, 0.0]]' 9 'strictly dominates'
refused_in game claims no-flip 'strategies = [[0.9, 0.1], [0.1, 0.9], [0.9, 0.1], [0.1, 0.9]]' \
  'strategies = [[0.9, 0.1], [0.8, 0.2], [0.9, 0.1], [0.1, 0.9]]' 19 'keeps the best response of segment 1'
refused_in claims claims segment-twice 'segments = [2, 3, 4]' 'segments = [2, 2, 4]' 19 'segment 2 is listed twice'
refused unknown-key 'run = 10 ' 'runs = 10 ' 20
refused basis 'basis = "action"' 'basis = "outcome"' 21

# The good plan runs (2 seeds) and writes its four files, sealed; a second run into the same
# folder is refused unless --replace.
out="$tmp/good"
"$bin" game run --plan "$repro/game.toml" --out "$out" --seeds 0-1 --power-replicates 20 \
  || fail "the project's plan did not run"
for f in rounds.csv seeds.csv claims.csv manifest.json; do [ -s "$out/$f" ] || fail "missing $f"; done
"$bin" verify "$out/rounds.csv" "$out/seeds.csv" "$out/claims.csv" >/dev/null || fail "verify refused the study's files"
err=$("$bin" game run --plan "$repro/game.toml" --out "$out" --seeds 0-1 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] || fail "a second run into the folder: exit $rc ($err)"
err=$("$bin" game run --plan "$repro/game.toml" --out "$tmp/s" --seeds 3 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] || fail "one seed: exit $rc, expected 2 ($err)"
finish
