#!/usr/bin/env bash
# `twofacets game` refuses bad game data (spec/algorithms.md W1): a payoff matrix of the wrong
# shape, a switch round past the end, a probability outside [0, 1], an unknown key, a bad plan:
# exit 2, one line naming file:line:col, and nothing written into --out.
source "$(dirname "$0")/cli_script_lib.sh"
repro=$(cd "$(dirname "$0")/../../reproduce" && pwd)
game="$spec/games/coordination.toml"
claims="$spec/games/coordination-claims.toml"

# refused NAME EDIT_FROM EDIT_TO WHERE: the game file with one edit, in a plan beside it.
refused() {
  local name=$1 from=$2 to=$3 where=$4 dir="$tmp/$1"
  mkdir -p "$dir/out"
  python3 - "$game" "$dir/coordination.toml" "$from" "$to" <<'PY'
import sys
src, dst, a, b = sys.argv[1:]
text = open(src).read()
assert a in text, a
open(dst, "w").write(text.replace(a, b, 1))
PY
  cp "$claims" "$dir/coordination-claims.toml"
  sed -e 's#\.\./spec/games/##' "$repro/game.toml" > "$dir/game.toml"
  local err rc
  err=$("$bin" game --plan "$dir/game.toml" --out "$dir/out" --seeds 0-1 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2 ($err)"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "$name: not one line: $err"
  case "$err" in
    "twofacets: $dir/coordination.toml:$where:"*) ;;
    *) fail "$name: expected twofacets: $dir/coordination.toml:$where:..., got: $err" ;;
  esac
  [ -z "$(ls -A "$dir/out")" ] || fail "$name: wrote into --out: $(ls -A "$dir/out")"
}

refused payoff-shape 'payoff = [[1.0, 0.0], [0.0, 1.0]]' 'payoff = [[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]' 9
refused payoff-row 'payoff = [[1.0, 0.0], [0.0, 1.0]]' 'payoff = [[1.0, 0.0], [0.0]]' 9
refused switch-past-end 'switch_rounds = [1001, 2001, 3001]' 'switch_rounds = [1001, 2001, 4001]' 17
refused probability 'strategies = [[0.9, 0.1], [0.1, 0.9]' 'strategies = [[1.5, -0.5], [0.1, 0.9]' 16
refused unknown-key 'run = 10 ' 'runs = 10 ' 20
refused basis 'basis = "action"' 'basis = "outcome"' 21

# The good plan runs (2 seeds) and writes its four files, sealed; a second run into the same
# folder is refused unless --replace.
out="$tmp/good"
"$bin" game --plan "$repro/game.toml" --out "$out" --seeds 0-1 --power-replicates 20 \
  || fail "the project's plan did not run"
for f in rounds.csv seeds.csv claims.csv manifest.json; do [ -s "$out/$f" ] || fail "missing $f"; done
"$bin" verify "$out/rounds.csv" "$out/seeds.csv" "$out/claims.csv" >/dev/null || fail "verify refused the study's files"
err=$("$bin" game --plan "$repro/game.toml" --out "$out" --seeds 0-1 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] || fail "a second run into the folder: exit $rc ($err)"
err=$("$bin" game --plan "$repro/game.toml" --out "$tmp/s" --seeds 3 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] || fail "one seed: exit $rc, expected 2 ($err)"
finish
