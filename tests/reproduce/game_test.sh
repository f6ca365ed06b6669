#!/usr/bin/env bash
# The coordination-game study end to end (spec/algorithms.md W8-W9) on the plan's test_seeds:
# `twofacets game` with one thread and with two gives the same files byte for byte; `game tex`
# writes the report's macros, claims table and panel scripts; a damaged results file is refused.
set -u
bin=${1:?usage: game_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR}
spec=${2:?}
repro=${3:?}
export TWOFACETS_SPEC_DIR=$spec
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

"$bin" game run --plan "$repro/game.toml" --out "$tmp/a" --seeds test --threads 1 --power-replicates 50 || fail "game, 1 thread"
"$bin" game run --plan "$repro/game.toml" --out "$tmp/b" --seeds test --threads 2 --power-replicates 50 || fail "game, 2 threads"
for f in rounds.csv seeds.csv claims.csv; do
  cmp -s "$tmp/a/$f" "$tmp/b/$f" || fail "$f differs between 1 and 2 threads"
done
# test_seeds 0-29: 5 agents x 4000 rounds, 5 x 30 x 4 segments, 3 claims (+ a header each; the seal is beside).
[ "$(wc -l < "$tmp/a/rounds.csv")" -eq 20001 ] || fail "rounds.csv has $(wc -l < "$tmp/a/rounds.csv") lines"
[ "$(wc -l < "$tmp/a/seeds.csv")" -eq 601 ] || fail "seeds.csv has $(wc -l < "$tmp/a/seeds.csv") lines"
for id in G1 G2 G3; do grep -q "^$id," "$tmp/a/claims.csv" || fail "claims.csv lacks $id"; done
grep -q '"count":30' <(tr -d ' \n' < "$tmp/a/manifest.json") || fail "the manifest does not record 30 seeds"
# The per-round band holds its mean; the coordination mean of a round is a share of 30 seeds.
awk -F, 'NR > 1 && !/^#/ { if ($4 > $3 + 1e-12 || $3 > $5 + 1e-12) bad = 1; r = $6 * 30; if (r - int(r + 0.5) > 1e-9 || int(r + 0.5) - r > 1e-9) bad = 1 }
         END { exit bad }' "$tmp/a/rounds.csv" || fail "a band or share in rounds.csv is wrong"

mkdir -p "$tmp/gen"
"$bin" game tex --plan "$repro/game.toml" --legends "$repro/../report/legends.toml" --study "$tmp/a" --out "$tmp/gen" \
  || fail "game tex"
for f in game.tex game-claims-table.tex fig/game-a.gp fig/game-b.gp; do [ -s "$tmp/gen/$f" ] || fail "game tex did not write $f"; done
for key in G1-verdict G2-verdict G3-verdict dae-recoord q_tmin0.05-recoord rbe-payoff1 seedcount; do
  grep -q "{game}{$key}" "$tmp/gen/game.tex" || fail "game.tex lacks $key"
done
[ "$(grep -c '\\\\$' "$tmp/gen/game-claims-table.tex")" -eq 3 ] || fail "the claims table does not have 3 rows"

# One digit of seeds.csv changed: `game tex` refuses, exit 2, one line.
sed -i '3s/,0,/,1,/' "$tmp/b/seeds.csv"
err=$("$bin" game tex --plan "$repro/game.toml" --legends "$repro/../report/legends.toml" --study "$tmp/b" --out "$tmp/gen2" 2>&1 >/dev/null)
rc=$?
[ "$rc" -eq 2 ] || fail "damaged seeds.csv: exit $rc, expected 2 ($err)"
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "damaged seeds.csv: not one line: $err"
[ ! -e "$tmp/gen2/game.tex" ] || fail "game tex wrote from a damaged study"

if [ "$failures" -ne 0 ]; then echo "game_test.sh: $failures failure(s)" >&2; exit 1; fi
echo "game_test.sh: all checks passed"
