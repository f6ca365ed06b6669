#!/usr/bin/env bash
# Command-line tests of `twofacets` (ctest label unit).
# Usage: tests/cli_test.sh PATH_TO_TWOFACETS SPEC_DIR
# Checks the outputs of `run`, that they do not depend on repetition or on the thread count,
# and that every malformed input exits with status 2, one line on stderr and no epochs.csv.
set -u

. "$(dirname "$0")/cli_script_lib.sh"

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
  # A bounded time: an input that is read without end (/dev/zero, a FIFO) must fail, not hang.
  timeout 60 "$bin" "${args[@]}" >"$tmp/$name.stdout" 2>"$tmp/$name.stderr"
  local status=$?
  [ "$status" -eq 2 ] || fail "$name: exit status $status, expected 2"
  local lines
  lines=$(wc -l <"$tmp/$name.stderr")
  [ "$lines" -eq 1 ] || fail "$name: $lines lines on stderr, expected 1: $(cat "$tmp/$name.stderr")"
  grep -q -- "$pattern" "$tmp/$name.stderr" || fail "$name: stderr does not match '$pattern': $(cat "$tmp/$name.stderr")"
  [ ! -e "$tmp/$name/epochs.csv" ] || fail "$name: epochs.csv was written"
  [ ! -e "$tmp/$name/manifest.json" ] || fail "$name: manifest.json was written"
}

# resource_error NAME PATTERN ULIMITS ARGS...: runs `twofacets ARGS...` (with --out $tmp/NAME
# appended for run) in a subshell under `ulimit ULIMITS` and expects exit status 1 (a resource
# failure; an abort would be 134), exactly one line on stderr matching PATTERN, no epochs.csv.
# RLIMIT_NPROC (ulimit -u) does not bind root, so threads are made to fail by the address space
# (ulimit -v) and large stacks (ulimit -s), which bind everyone. MALLOC_ARENA_MAX=1 keeps glibc
# from reserving 64 MB of address space per thread, so that thread creation, not malloc, fails.
# A sanitizer build cannot start under ulimit -v (its shadow memory); the check is skipped then.
resource_error() {
  local name=$1 pattern=$2 limits=$3
  shift 3
  local args=("$@")
  [ "${args[0]}" = run ] && args+=(--out "$tmp/$name")
  # shellcheck disable=SC2086
  if ! (ulimit $limits && "$bin" --version) >/dev/null 2>&1; then
    echo "cli_test: $name skipped: the binary cannot start under ulimit $limits (a sanitizer build)" >&2
    return
  fi
  # shellcheck disable=SC2086
  (ulimit $limits && MALLOC_ARENA_MAX=1 exec timeout 60 "$bin" "${args[@]}") >"$tmp/$name.stdout" 2>"$tmp/$name.stderr"
  local status=$?
  [ "$status" -eq 1 ] || fail "$name: exit status $status, expected 1"
  local lines
  lines=$(wc -l <"$tmp/$name.stderr")
  [ "$lines" -eq 1 ] || fail "$name: $lines lines on stderr, expected 1: $(cat "$tmp/$name.stderr")"
  grep -q -- "$pattern" "$tmp/$name.stderr" || fail "$name: stderr does not match '$pattern': $(cat "$tmp/$name.stderr")"
  [ ! -e "$tmp/$name/epochs.csv" ] || fail "$name: epochs.csv was written"
}

# --- A run and its outputs ----------------------------------------------------------------
run_ok a --scenario S1 --agent rbdae --seeds 0-4
if [ -f "$tmp/a/epochs.csv" ]; then
  lines=$(wc -l <"$tmp/a/epochs.csv")
  [ "$lines" -eq 1001 ] || fail "epochs.csv has $lines lines, expected 1001 (header + 5 seeds x 200 epochs; the seal is beside it)"
  head -n 1 "$tmp/a/epochs.csv" | grep -qx 'scenario,agent,seed,epoch,maze,steps,reached_goal,estimation_error,detections,temperature,learning_rate' ||
    fail "epochs.csv header: $(head -n 1 "$tmp/a/epochs.csv")"
  sed -n 2p "$tmp/a/epochs.csv" | grep -q '^S1,rbdae,0,1,M1,' || fail "first row: $(sed -n 2p "$tmp/a/epochs.csv")"
  tail -n 1 "$tmp/a/epochs.csv" | grep -q '^S1,rbdae,4,200,M2,' || fail "last row: $(tail -n 1 "$tmp/a/epochs.csv")"
  # O5a: the seal is the one line of epochs.csv.seal, and the CSV is plain: Python's csv module
  # reads it with its defaults, one column count on every row.
  [ "$(wc -l <"$tmp/a/epochs.csv.seal")" -eq 1 ] && grep -Eq '^# twofacets-seal v1 lines=1001 inputs=[0-9a-f]{64} sha256=[0-9a-f]{64}$' "$tmp/a/epochs.csv.seal" ||
    fail "seal file: $(cat "$tmp/a/epochs.csv.seal")"
  python3 -c 'import csv,sys; rows=list(csv.reader(open(sys.argv[1], newline=""))); sys.exit(len(rows) != 1001 or len({len(r) for r in rows}) != 1)' "$tmp/a/epochs.csv" ||
    fail "epochs.csv is not plain CSV with one column count"
else
  fail "no epochs.csv"
fi
[ -f "$tmp/a/manifest.json" ] || fail "no manifest.json"
grep -q '"root_seed": 2006' "$tmp/a/manifest.json" || fail "manifest.json lacks the root seed"
grep -q '"count": 5' "$tmp/a/manifest.json" || fail "manifest.json lacks the seed count"
[ -z "$(ls "$tmp/a" | grep -v -x -e epochs.csv -e epochs.csv.seal -e manifest.json)" ] || fail "stray files in the out folder: $(ls "$tmp/a")"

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
  [ "$(wc -l <"$tmp/nested/deeper/epochs.csv")" -eq 6 ] || fail "--set epoch.count=5: not 5 rows (and header)"
  sed -n 4p "$tmp/nested/deeper/epochs.csv" | grep -q '^S2,q_tmin2,3,3,M3,' || fail "--set maze.change_epoch=3 not applied"
else
  fail "no nested epochs.csv"
fi

# --- Malformed inputs ----------------------------------------------------------------------
input_error preset "unknown agent preset 'nope' (known: action_bonus, dae, dynaq, dynaq_plus, egreedy_q, q_tmin0.05, q_tmin1.5, q_tmin2, rbdae, rbe)" \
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
input_error threads "--threads -1: must be from 0 to 1024 (0: all cores)" run --scenario S1 --agent rbe --threads -1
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

# --- Issue 17: the machine's failures are exit 1 and one line, never an abort -------------
# Thread creation fails after a few threads (1 GB stacks); the started ones are joined first.
resource_error threads_cannot_start "^twofacets: cannot start 1000 threads: " "-v 400000 -s 65536" \
  run --scenario S1 --agent rbe --seeds 0-999 --set epoch.count=1 --set maze.change_epoch=2 --threads 1000
# Memory runs out in the seeds' workers (one seed of a million epochs is about 100 MB).
resource_error out_of_memory "^twofacets: out of memory: " "-v 250000" \
  run --scenario S1 --agent q_tmin2 --seeds 0-199 --set epoch.count=1000000 --set epoch.cap=20 --threads 2
# A run whose epochs.csv could not be read back (more than 16 GiB at 22 bytes a row at least) is
# refused before it starts; below that, memory that runs out is the case above.
input_error rows_too_many "--seeds 0-9999999: 10000000 seeds x 100 epochs is more than the 780903144 rows" \
  run --scenario S1 --agent rbe --seeds 0-9999999 --set epoch.count=100
# More threads than 1024 are bad input, on every command that takes --threads.
input_error threads_bound "--threads 1025: must be from 0 to 1024 (0: all cores)" run --scenario S1 --agent rbe --threads 1025
input_error threads_huge "--threads 100000: must be from 0 to 1024" run --scenario S1 --agent rbe --threads 100000
input_error sweep_threads "--threads 100000: must be from 0 to 1024" sweep --plan "$tmp/none.toml" --out "$tmp/sw" --threads 100000
input_error claims_threads "--threads 5000: must be from 0 to 1024" claims --results "$tmp/none" --out "$tmp/c.csv" --threads 5000
input_error aa_threads "--threads 5000: must be from 0 to 1024" aa --results "$tmp/none" --out "$tmp/aa.csv" --threads 5000
input_error curves_threads "--threads 5000: must be from 0 to 1024" curves --results "$tmp/none" --out "$tmp/cu" --threads 5000
input_error study_threads "--threads 5000: must be from 0 to 1024" sensitivity run --plan "$tmp/none.toml" \
  --figures "$spec/../reproduce/figures.toml" --claims "$spec/claims.toml" --out "$tmp/st" --threads 5000
"$bin" run --help | grep -q -- "--threads.*0 to 1024" || fail "run --help does not give the --threads bound"
"$bin" sweep --help | grep -q -- "--threads.*0 to 1024" || fail "sweep --help does not give the --threads bound"

# --- Issue 17: numbers that do not fit are refused, not clamped ---------------------------
input_error set_t0_huge "--set temperature.t0=1e309: too large for a double" \
  run --scenario S1 --agent rbe --set temperature.t0=1e309
input_error set_t0_tiny "--set temperature.t0=1e-400: too small for a double" \
  run --scenario S1 --agent rbe --set temperature.t0=1e-400
input_error set_int_huge "--set epoch.count=99999999999999999999: does not fit a whole number" \
  run --scenario S1 --agent rbe --set epoch.count=99999999999999999999
mkdir -p "$tmp/nums"
printf '[temperature]\nt0 = 1e309\n' >"$tmp/nums/huge_t0.toml"
input_error file_t0_huge "$tmp/nums/huge_t0.toml:2:6: 1e309 is too large for a double" \
  run --scenario S1 --agent "$tmp/nums/huge_t0.toml"
cp -r "$spec" "$tmp/nums/spec"
printf '[run]\nroot_seed = 99999999999999999999\n' >"$tmp/nums/spec/run.toml"
input_error root_seed_huge "$tmp/nums/spec/run.toml:2:13: 99999999999999999999 does not fit a whole number" \
  run --scenario S1 --agent rbe --spec "$tmp/nums/spec"
input_error generate_seed_huge "--seed: '99999999999999999999' does not fit: expected a whole number from 0 to 18446744073709551615" \
  maze generate --seed 99999999999999999999 --count 1 --out "$tmp/nums/gen"
[ ! -e "$tmp/nums/gen" ] || fail "maze generate --seed 99999999999999999999 wrote triples"
input_error aa_repeats_negative "--repeats: expected a whole number from 0 to 18446744073709551615, got '-1'" \
  aa --results "$tmp/none" --out "$tmp/aa.csv" --repeats -1
input_error curves_replicates_huge "--replicates: '99999999999999999999' does not fit" \
  curves --results "$tmp/none" --out "$tmp/cu" --replicates 99999999999999999999
input_error claims_power_negative "--power-replicates: expected a whole number" \
  claims --results "$tmp/none" --out "$tmp/c.csv" --power-replicates -5
input_error calibrate_alpha_tiny "--alpha: '1e-400' is too large or too small for a double" \
  calibrate --alpha 1e-400 --window 3 --trials 10
input_error calibrate_window_huge "--window: '99999999999999999999' does not fit" \
  calibrate --alpha 0.05 --window 99999999999999999999 --trials 10
# A window of epochs past int's range wrapped round when cast (4294967297 read as epoch 1).
printf '[[finding]]\nkey = "k"\nwhat = "w"\nscenario = "S1"\nagent = "rbe"\ncolumn = "steps"\nepochs = [4294967297, 4294967298]\n' \
  >"$tmp/nums/findings.toml"
"$bin" calibrate --alpha 0.05 --window 3 --trials 10 >"$tmp/nums/calibration.csv" 2>&1 || fail "calibrate failed"
input_error findings_epochs_huge "$tmp/nums/findings.toml:7:10: 'epochs' must be 1 <= first <= last <= 1000000" \
  tex findings --findings "$tmp/nums/findings.toml" --results "$tmp/none" --calibration "$tmp/nums/calibration.csv" \
  --out "$tmp/tex"
# "010" is ten, not octal 8 (CLI11 reads numbers in base 0).
out=$("$bin" calibrate --alpha 0.05 --window 010 --memory 10 --trials 10 2>&1) || fail "calibrate --window 010: $out"
echo "$out" | grep -q '^calibrated,0.05,10,10,' || fail "calibrate --window 010 is not window 10: $out"

# --- Issue 17: no value stands for a default silently -------------------------------------
input_error calibrate_memory_zero "--memory 0: must be a whole number from 1 to 1024" \
  calibrate --alpha 0.05 --window 3 --trials 10 --memory 0
input_error robustness_triples_zero "--triples 0: must be >= 1" robustness run --plan "$tmp/none.toml" \
  --figures "$tmp/none.toml" --claims "$tmp/none.toml" --out "$tmp/rob" --triples 0
input_error sweep_stop_zero "--stop-after-chunks: must be >= 1" sweep --plan "$tmp/none.toml" --out "$tmp/sw" \
  --stop-after-chunks 0
input_error empty_spec "--spec: an empty value is not allowed" run --scenario S1 --agent rbe --spec ''
input_error empty_seeds "--seeds: an empty value is not allowed" merge --plan "$tmp/none.toml" --out "$tmp/m" --seeds ''
input_error empty_aa "--aa: an empty value is not allowed" tex claims --verdicts "$tmp/v.csv" --aa '' --out "$tmp/tex"

# --- Issue 17: inputs are read with a bound, and refused at once --------------------------
mkdir -p "$tmp/bounded"
mkfifo "$tmp/bounded/fifo.maze"
truncate -s 1G "$tmp/bounded/sparse.maze"
truncate -s 5M "$tmp/bounded/large.toml"
input_error maze_dev_zero "^twofacets: /dev/zero: not a regular file$" maze check /dev/zero
input_error maze_fifo "$tmp/bounded/fifo.maze: not a regular file" maze check "$tmp/bounded/fifo.maze"
input_error maze_folder "$tmp/bounded: is a folder, expected a file" maze check "$tmp/bounded"
input_error maze_sparse "$tmp/bounded/sparse.maze: 1073741824 bytes, more than the 4194304 allowed" \
  maze check "$tmp/bounded/sparse.maze"
printf '[maze]\nbefore = "/dev/zero"\n' >"$tmp/bounded/zero_maze.toml"
input_error scenario_dev_zero "/dev/zero: not a regular file" run --scenario "$tmp/bounded/zero_maze.toml" --agent rbe
input_error large_preset "$tmp/bounded/large.toml: 5242880 bytes, more than the 4194304 allowed" \
  run --scenario S1 --agent "$tmp/bounded/large.toml"
input_error plan_dev_zero "/dev/zero: not a regular file" merge --plan /dev/zero --out "$tmp/m"

# --- Issue 17: names written into epochs.csv are of a safe set ----------------------------
mkdir -p "$tmp/names/mazes"
for f in 'my,agent' 'my"agent' "my'agent" $'my\nagent' $'my\ragent'; do
  printf '[recency]\nenabled = true\n' >"$tmp/names/$f.toml"
done
input_error name_comma "--agent $tmp/names/my,agent.toml: the agent preset's name 'my,agent' holds ','" \
  run --scenario S1 --agent "$tmp/names/my,agent.toml"
input_error name_quote "the agent preset's name 'my\"agent' holds '\"'" run --scenario S1 --agent "$tmp/names/my\"agent.toml"
input_error name_apostrophe "name 'my'agent' holds" run --scenario S1 --agent "$tmp/names/my'agent.toml"
input_error name_lf "the agent preset's name holds byte 10" run --scenario S1 --agent "$tmp/names/my"$'\n'"agent.toml"
input_error name_cr "the agent preset's name holds byte 13" run --scenario S1 --agent "$tmp/names/my"$'\r'"agent.toml"
printf '' >"$tmp/names/S,1.toml"
input_error name_scenario "the scenario's name 'S,1' holds ','" run --scenario "$tmp/names/S,1.toml" --agent rbe
cp "$spec/mazes/M1.maze" "$tmp/names/mazes/M,1.maze"
printf '[maze]\nbefore = "mazes/M,1.maze"\n' >"$tmp/names/maze_comma.toml"
input_error name_maze "$tmp/names/maze_comma.toml:2:10: maze.before = mazes/M,1.maze: the maze file's name 'M,1' holds ','" \
  run --scenario "$tmp/names/maze_comma.toml" --agent rbe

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

finish
