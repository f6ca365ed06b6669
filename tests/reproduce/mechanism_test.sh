#!/usr/bin/env bash
# `twofacets mechanism run` and `twofacets mechanism tex` end to end (ctest label "reproduce") on
# tests/data/plans/tiny_mechanism.toml (two floors, one gamma) at 5 seeds: the tables' formats,
# the confirmation on its own seeds, resumption (nothing recomputed, same bytes), a damaged point
# computed again, --threads invariance, and one-line errors with exit status 2.
# Usage: mechanism_test.sh TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR (tests/data)
set -u
# shellcheck source=study_script_lib.sh
source "$(dirname "$0")/study_script_lib.sh"

PLAN=$DATA/plans/tiny_mechanism.toml
COMMON=(--figures "$REPRO/figures.toml" --claims "$SPEC/claims.toml" --spec "$SPEC")
mech() { "$BIN" mechanism run --plan "$PLAN" "${COMMON[@]}" --seeds 0-4 "$@"; }

mech --out m1 --threads 2 >out.txt 2>err.txt || fail "mechanism failed: $(tail -1 err.txt)"
[ "$(head -1 m1/grid.csv)" = "point,floor,gamma,seeds,verdicts,reproduced,not_reproduced,inconclusive,paper_like,defaults" ] ||
  fail "grid.csv header: $(head -1 m1/grid.csv)"
got=$(rows m1/grid.csv | cut -d, -f1,4,5 | paste -sd' ')
[ "$got" = "f0.01-g0.999,0-4,exploratory f0.05-g0.999,0-4,exploratory confirm,5-9,confirmatory" ] &&
  ok "grid.csv rows: $got" || fail "grid.csv rows: $got"
[ "$(rows m1/grid.csv | grep -c ',true,[a-z]*$')" -eq 2 ] && ok "one paper-like point and its confirmation" ||
  fail "paper_like: $(rows m1/grid.csv | cut -d, -f1,9)"
[ "$(rows m1/grid.csv | awk -F, '$10 == "true"' | cut -d, -f1)" = "f0.05-g0.999" ] && ok "the defaults' point is marked" ||
  fail "defaults column: $(rows m1/grid.csv | cut -d, -f1,10)"
# The confirmation runs the paper-like point's settings.
best=$(rows m1/grid.csv | awk -F, '$9 == "true" && $5 == "exploratory"' | cut -d, -f2,3)
conf=$(rows m1/grid.csv | awk -F, '$1 == "confirm"' | cut -d, -f2,3)
[ "$best" = "$conf" ] && ok "confirm has the paper-like settings ($conf)" || fail "confirm $conf, paper-like $best"
pairs=$(python3 -c 'import tomllib,sys; p=tomllib.load(open(sys.argv[1],"rb")); print(len({(f["scenario"],a) for f in p["figure"] for a in f["agents"]}))' "$REPRO/figures.toml")
[ "$(rows m1/pairs.csv | wc -l)" -eq $((pairs * 2 * 3)) ] && ok "pairs.csv: $pairs pairs x 2 windows x 3 points" ||
  fail "pairs.csv has $(rows m1/pairs.csv | wc -l) rows"
# The floor is varied for rbe only; the baselines and the other agents keep theirs.
[ "$(rows m1/pairs.csv | awk -F, '$1 == "f0.01-g0.999" && $6 == "0.01"' | cut -d, -f5 | sort -u)" = "rbe" ] &&
  ok "the floor is set for the floor agents only" || fail "agent floors: $(rows m1/pairs.csv | cut -d, -f1,5,6 | sort -u)"
# The studies evaluate the paper's family only (the textbook's claims carry family = "textbook").
claims=$(($(grep -c '^\[\[claim\]\]' "$SPEC/claims.toml") - $(grep -c '^family = "textbook"' "$SPEC/claims.toml")))
[ "$(rows m1/verdicts.csv | wc -l)" -eq $((claims * 3)) ] && ok "verdicts.csv: $claims claims x 3" ||
  fail "verdicts.csv has $(rows m1/verdicts.csv | wc -l) rows"
for p in f0.01-g0.999 f0.05-g0.999 confirm; do
  "$BIN" verify m1/$p/mechanism.csv >/dev/null 2>&1 || fail "$p/mechanism.csv does not verify"
done
"$BIN" verify m1/grid.csv m1/pairs.csv m1/verdicts.csv m1/table.csv >/dev/null 2>&1 && ok "the tables are sealed" ||
  fail "tables do not verify"
# The probe's shares are shares.
bad=$(rows m1/pairs.csv | awk -F, '($14 != "nan" && ($14 < 0 || $14 > 1)) || ($15 != "nan" && ($15 < 0 || $15 > 1)) || ($16 != "nan" && ($16 < 0 || $16 > 1))' | wc -l)
[ "$bad" -eq 0 ] && ok "floor, greedy and p_greedy shares lie in [0, 1]" || fail "$bad rows with a share outside [0, 1]"
# The probe ran on the plan's first 3 seeds of each range.
[ "$(rows m1/pairs.csv | cut -d, -f10 | sort -u)" = "3" ] && ok "probe_seeds is the plan's 3" ||
  fail "probe_seeds: $(rows m1/pairs.csv | cut -d, -f10 | sort -u | paste -sd' ')"

# Resumption: every point found, the same bytes.
for f in grid pairs verdicts table; do cp m1/$f.csv before-$f.csv; done
mech --out m1 --threads 2 >out2.txt 2>err2.txt || fail "resume failed: $(tail -1 err2.txt)"
[ "$(grep -c 'found in' err2.txt)" -eq 3 ] && ok "resume computes nothing" || fail "resume: $(cat err2.txt)"
for f in grid pairs verdicts table; do cmp -s m1/$f.csv before-$f.csv || fail "resume changed $f.csv"; done
# A damaged point is computed again, not trusted.
sed -i '2s/^S1,/S9,/' m1/f0.01-g0.999/mechanism.csv
grep -q '^S9,' m1/f0.01-g0.999/mechanism.csv || fail "the damage was not made"
mech --out m1 --threads 2 >/dev/null 2>err3.txt || fail "rerun after damage failed: $(tail -1 err3.txt)"
grep -q 'f0.01-g0.999: .*computed in' err3.txt && ok "a damaged point is recomputed" || fail "damaged point: $(cat err3.txt)"
for f in grid pairs verdicts table; do cmp -s m1/$f.csv before-$f.csv || fail "recomputing changed $f.csv"; done
# --threads does not change a byte.
mech --out m2 --threads 1 >/dev/null 2>&1 || fail "--threads 1 failed"
for f in grid pairs verdicts table; do cmp -s m1/$f.csv m2/$f.csv || fail "--threads 1 changed $f.csv"; done
ok "resume, damage and --threads leave the tables byte-identical"

# The report's text and figure data.
"$BIN" mechanism tex --study m1 --out gen >/dev/null 2>err.txt || fail "tex mechanism: $(cat err.txt)"
for f in gen/mechanism.tex gen/fig/mechanism.csv gen/fig/mechanism-panels.gp; do [ -s "$f" ] || fail "no $f"; done
"$BIN" verify gen/fig/mechanism.csv >/dev/null 2>&1 || fail "fig/mechanism.csv does not verify"
grep -q 'tfdef{mech}{paragraph}' gen/mechanism.tex && grep -q 'tfdef{mech}{confirm-reproduced}' gen/mechanism.tex &&
  ok "mechanism.tex defines the paragraph and the counts" || fail "mechanism.tex lacks its macros"
r=$(rows m1/grid.csv | awk -F, '$1 == "confirm"' | cut -d, -f6)
grep -q "tfdef{mech}{confirm-reproduced}{$r}" gen/mechanism.tex && ok "the confirmatory count is the table's ($r)" ||
  fail "confirm-reproduced is not $r"

# Errors: one line, exit 2, naming the plan's position or the flag.
printf '[grid]\nfloor = [0.01]\ngamma = [0.999]\nfloor_agents = ["rbe"]\ncolour = 1\n' >bad1.toml
sed -n '/^\[probe\]/,$p' "$PLAN" >>bad1.toml
expect_error "^twofacets: .*bad1.toml:5:[0-9]+: unknown key 'colour'" "unknown key" \
  "$BIN" mechanism run --plan bad1.toml "${COMMON[@]}" --seeds 0-4 --out e1
sed 's/^floor = .*/floor = [0.01, 0]/' "$PLAN" >bad2.toml
expect_error "^twofacets: .*bad2.toml:[0-9]+:[0-9]+: floor 0 is out of range" "floor 0" \
  "$BIN" mechanism run --plan bad2.toml "${COMMON[@]}" --seeds 0-4 --out e2
sed 's/^gamma = .*/gamma = [1.2]/' "$PLAN" >bad3.toml
expect_error "^twofacets: .*bad3.toml:[0-9]+:[0-9]+: gamma 1.2 is out of range" "gamma 1.2" \
  "$BIN" mechanism run --plan bad3.toml "${COMMON[@]}" --seeds 0-4 --out e3
expect_error "^twofacets: .*tiny_mechanism.toml:[0-9]+:[0-9]+: the confirmation seeds 5-9 overlap the study's seeds 0-6" \
  "confirmation seeds overlapping --seeds" "$BIN" mechanism run --plan "$PLAN" "${COMMON[@]}" --seeds 0-6 --out e4
expect_error '^twofacets: --seeds' "bad --seeds" "$BIN" mechanism run --plan "$PLAN" "${COMMON[@]}" --seeds 9-1 --out e5
# A baseline defined by its floor is not a floor agent (issue 23; Y4).
sed 's/^floor_agents = .*/floor_agents = ["rbe", "q_tmin1.5"]/' "$PLAN" >bad6.toml
expect_error "^twofacets: .*bad6.toml:[0-9]+:[0-9]+: agent 'q_tmin1.5' is defined with the floor 1.5, which is not on the grid" \
  "a high-floor baseline as a floor agent" "$BIN" mechanism run --plan bad6.toml "${COMMON[@]}" --seeds 0-4 --out e6
[ ! -e e1 ] && [ ! -e e2 ] && [ ! -e e3 ] && [ ! -e e4 ] && [ ! -e e6 ] && ok "a refused plan writes nothing" || fail "a refused run left a folder"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "all mechanism study checks passed"
