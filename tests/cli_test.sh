#!/usr/bin/env bash
# Command-line tests of `twofacets` (ctest label unit).
# Usage: tests/cli_test.sh PATH_TO_TWOFACETS SPEC_DIR
# Checks the outputs of `run`, that they do not depend on repetition or on the thread count,
# and that every malformed input exits with status 2, one line on stderr and no epochs.csv.
set -u

bin=${1:?usage: cli_test.sh PATH_TO_TWOFACETS SPEC_DIR}
spec=${2:?usage: cli_test.sh PATH_TO_TWOFACETS SPEC_DIR}
export TWOFACETS_SPEC_DIR=$spec
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# run_ok NAME ARGS...: runs `twofacets run ARGS... --out $tmp/NAME` and expects success.
run_ok() {
  local name=$1
  local log=$tmp/${name//\//_}
  shift
  if ! "$bin" run "$@" --out "$tmp/$name" >"$log.stdout" 2>"$log.stderr"; then
    fail "$name: twofacets run $* failed: $(cat "$log.stderr")"
  fi
}

# input_error NAME PATTERN ARGS...: runs `twofacets ARGS...` (with --out $tmp/NAME appended for
# run) and expects exit status 2, exactly one line on stderr matching PATTERN, no epochs.csv.
input_error() {
  local name=$1 pattern=$2
  shift 2
  local args=("$@")
  [ "${args[0]}" = run ] && args+=(--out "$tmp/$name")
  "$bin" "${args[@]}" >"$tmp/$name.stdout" 2>"$tmp/$name.stderr"
  local status=$?
  [ "$status" -eq 2 ] || fail "$name: exit status $status, expected 2"
  local lines
  lines=$(wc -l <"$tmp/$name.stderr")
  [ "$lines" -eq 1 ] || fail "$name: $lines lines on stderr, expected 1: $(cat "$tmp/$name.stderr")"
  grep -q -- "$pattern" "$tmp/$name.stderr" || fail "$name: stderr does not match '$pattern': $(cat "$tmp/$name.stderr")"
  [ ! -e "$tmp/$name/epochs.csv" ] || fail "$name: epochs.csv was written"
  [ ! -e "$tmp/$name/manifest.json" ] || fail "$name: manifest.json was written"
}

# --- A run and its outputs ----------------------------------------------------------------
run_ok a --scenario S1 --agent rbdae --seeds 0-4
if [ -f "$tmp/a/epochs.csv" ]; then
  lines=$(wc -l <"$tmp/a/epochs.csv")
  [ "$lines" -eq 1001 ] || fail "epochs.csv has $lines lines, expected 1001 (header + 5 seeds x 200 epochs)"
  head -n 1 "$tmp/a/epochs.csv" | grep -qx 'scenario,agent,seed,epoch,maze,steps,reached_goal,estimation_error,detections,temperature,learning_rate' ||
    fail "epochs.csv header: $(head -n 1 "$tmp/a/epochs.csv")"
  sed -n 2p "$tmp/a/epochs.csv" | grep -q '^S1,rbdae,0,1,M1,' || fail "first row: $(sed -n 2p "$tmp/a/epochs.csv")"
  tail -n 1 "$tmp/a/epochs.csv" | grep -q '^S1,rbdae,4,200,M2,' || fail "last row: $(tail -n 1 "$tmp/a/epochs.csv")"
else
  fail "no epochs.csv"
fi
[ -f "$tmp/a/manifest.json" ] || fail "no manifest.json"
grep -q '"root_seed": 2006' "$tmp/a/manifest.json" || fail "manifest.json lacks the root seed"
grep -q '"count": 5' "$tmp/a/manifest.json" || fail "manifest.json lacks the seed count"
[ -z "$(ls "$tmp/a" | grep -v -x -e epochs.csv -e manifest.json)" ] || fail "stray files in the out folder: $(ls "$tmp/a")"

# The same run again, and with 1 and 2 threads: byte-identical epochs.csv.
run_ok b --scenario S1 --agent rbdae --seeds 0-4
run_ok t1 --scenario S1 --agent rbdae --seeds 0-4 --threads 1
run_ok t2 --scenario S1 --agent rbdae --seeds 0-4 --threads 2
cmp -s "$tmp/a/epochs.csv" "$tmp/b/epochs.csv" || fail "two identical runs differ"
cmp -s "$tmp/t1/epochs.csv" "$tmp/t2/epochs.csv" || fail "--threads 1 and --threads 2 differ"
cmp -s "$tmp/a/epochs.csv" "$tmp/t1/epochs.csv" || fail "default threads and --threads 1 differ"

# --set reaches the run; a nested --out folder is created.
run_ok nested/deeper --scenario S2 --agent q_tmin2 --seeds 3 --set epoch.count=5 --set maze.change_epoch=3
if [ -f "$tmp/nested/deeper/epochs.csv" ]; then
  [ "$(wc -l <"$tmp/nested/deeper/epochs.csv")" -eq 6 ] || fail "--set epoch.count=5: not 5 rows"
  sed -n 4p "$tmp/nested/deeper/epochs.csv" | grep -q '^S2,q_tmin2,3,3,M3,' || fail "--set maze.change_epoch=3 not applied"
else
  fail "no nested epochs.csv"
fi

# --- Malformed inputs ----------------------------------------------------------------------
input_error preset "unknown agent preset 'nope' (known: dae, q_tmin0.05, q_tmin1.5, q_tmin2, rbdae, rbe)" \
  run --scenario S1 --agent nope
input_error scenario_name "unknown scenario 'S7'" run --scenario S7 --agent rbe
input_error set_key "--set temperature.t9=1: unknown key 'temperature.t9'" \
  run --scenario S1 --agent rbe --set temperature.t9=1
input_error set_form "expected key=value" run --scenario S1 --agent rbe --set temperature.t0
input_error inf "--set temperature.t0=inf: the value must be finite" \
  run --scenario S1 --agent rbe --set temperature.t0=inf
input_error nan "the value must be finite" run --scenario S1 --agent rbe --set learning.gamma=nan
input_error range "learning.gamma = 1: must be in \[0, 1)" run --scenario S1 --agent rbe --set learning.gamma=1
input_error window "detector.window = 0: must be a whole number from 1 to 64" \
  run --scenario S1 --agent dae --set detector.window=0
input_error seeds_reversed "--seeds 4-0: the first seed is greater than the last" \
  run --scenario S1 --agent rbe --seeds 4-0
input_error seeds_abc "--seeds abc: expected A-B" run --scenario S1 --agent rbe --seeds abc
input_error missing_scenario "--scenario: no such file '$tmp/none.toml'" run --scenario "$tmp/none.toml" --agent rbe
input_error threads "--threads -1: must be >= 0" run --scenario S1 --agent rbe --threads -1
input_error no_scenario_flag "scenario" run --agent rbe

# A malformed maze and an unsolvable one, through scenario files that point at them (scenario
# files are layered on spec/scenarios/base.toml; paths are relative to the file).
mkdir -p "$tmp/mine/mazes"
printf '; bad\nS.x\n..G\n' >"$tmp/mine/mazes/bad.maze"
printf 'S#G\n.#.\n' >"$tmp/mine/mazes/walled.maze"
printf '[maze]\nbefore = "mazes/bad.maze"\nafter = ""\n' >"$tmp/mine/bad.toml"
printf '[maze]\nbefore = "../spec-like/none.maze"\n' >"$tmp/mine/missing.toml"
printf '[maze]\nbefore = "mazes/walled.maze"\n' >"$tmp/mine/walled.toml"
printf '[maze]\nbefore = "mazes/walled.maze"\nshape = "round"\n' >"$tmp/mine/unknown_key.toml"
input_error bad_maze "$tmp/mine/mazes/bad.maze:2:3: unexpected 'x'" run --scenario "$tmp/mine/bad.toml" --agent rbe
input_error walled_maze "$tmp/mine/mazes/walled.maze:1:3: the goal cannot be reached" \
  run --scenario "$tmp/mine/walled.toml" --agent rbe
input_error missing_maze "cannot open maze file" run --scenario "$tmp/mine/missing.toml" --agent rbe
input_error scenario_key "$tmp/mine/unknown_key.toml:3:[0-9]*: unknown key 'maze.shape'" \
  run --scenario "$tmp/mine/unknown_key.toml" --agent rbe
printf '[maze\nbefore = "x"\n' >"$tmp/mine/broken.toml"
input_error toml_syntax "$tmp/mine/broken.toml:1:" run --scenario "$tmp/mine/broken.toml" --agent rbe
input_error maze_check_bad "$tmp/mine/mazes/bad.maze:2:3:" maze check "$tmp/mine/mazes/bad.maze"

# --- maze and help -------------------------------------------------------------------------
out=$("$bin" maze check "$spec/mazes/M1.maze") || fail "maze check M1 failed"
echo "$out" | grep -q "shortest path 13 steps" || fail "maze check M1: $out"
echo "$out" | grep -q "7x7" || fail "maze check M1: $out"
out=$("$bin" maze check "$spec/mazes/M2.maze") || fail "maze check M2 failed"
echo "$out" | grep -q "shortest path 15 steps" || fail "maze check M2: $out"
out=$("$bin" maze check "$spec/mazes/M3.maze") || fail "maze check M3 failed"
echo "$out" | grep -q "shortest path 9 steps" || fail "maze check M3: $out"
"$bin" maze show "$spec/mazes/M1.maze" >"$tmp/M1.shown" || fail "maze show M1 failed"
grep -v '^;' "$spec/mazes/M1.maze" | cmp -s - "$tmp/M1.shown" || fail "maze show M1 is not the file without comments"

"$bin" --help >"$tmp/help.out" 2>&1 || fail "twofacets --help: exit status $?"
grep -q run "$tmp/help.out" || fail "twofacets --help does not mention run"
"$bin" run --help >"$tmp/runhelp.out" 2>&1 || fail "twofacets run --help: exit status $?"
grep -q -- --seeds "$tmp/runhelp.out" || fail "twofacets run --help does not mention --seeds"
"$bin" maze --help >/dev/null 2>&1 || fail "twofacets maze --help: exit status $?"
"$bin" >/dev/null 2>&1
[ $? -eq 2 ] || fail "twofacets with no subcommand should exit 2"

if [ "$failures" -ne 0 ]; then
  echo "cli_test: $failures failure(s)" >&2
  exit 1
fi
echo "cli_test: all passed"
