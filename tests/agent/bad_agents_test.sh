#!/usr/bin/env bash
# Issue 24 item 6 (docs/agent-protocol.md, "Errors"): every kind of bad agent ends `run
# --agent-cmd` with one line naming the seed, the epoch and step, what went wrong and the agent's
# log (which holds what the agent wrote to stderr); exit 2 for a protocol violation, 1 for a
# crash; and no results folder looks complete afterwards (a finished run being replaced keeps
# its files). The bad agent is tests/data/agents/bad_agent.py MODE [SEED EPOCH STEP].
# Usage: bad_agents_test.sh TWOFACETS SPEC_DIR AGENTS_DIR PYTHON3
source "$(dirname "$0")/../cli/cli_script_lib.sh"
agents=${3:?usage: bad_agents_test.sh TWOFACETS SPEC_DIR AGENTS_DIR PYTHON3}
python=${4:?usage: bad_agents_test.sh TWOFACETS SPEC_DIR AGENTS_DIR PYTHON3}
bad="$python $agents/bad_agent.py"
short=(--scenario S1 --set epoch.count=3 --set maze.change_epoch=3 --set epoch.cap=40 --seeds 0-1 --threads 1)

# expect STATUS PATTERN NAME -- RUN-ARGS...: the run fails with STATUS and one line matching
# PATTERN (grep -E), names a log that holds the agent's stderr, and leaves no results in its folder.
expect() {
  local status=$1 pattern=$2 name=$3
  shift 4
  local out=$tmp/$name
  rm -rf "$out"
  "$bin" run "$@" --out "$out" >"$tmp/$name.stdout" 2>"$tmp/$name.err"
  local got=$?
  local msg
  msg=$(cat "$tmp/$name.err")
  [ "$got" -eq "$status" ] || fail "$name: exit $got, expected $status: $msg"
  [ "$(wc -l <"$tmp/$name.err")" -eq 1 ] || fail "$name: not one line: $msg"
  echo "$msg" | grep -Eq -- "$pattern" || fail "$name: '$msg' does not match '$pattern'"
  for f in epochs.csv steps.csv manifest.json; do
    [ ! -e "$out/$f" ] || fail "$name: $out/$f was written"
  done
  local log
  log=$(echo "$msg" | sed -n 's/.*is in \([^ )]*\)[;)].*/\1/p')
  if [ -n "$log" ]; then
    grep -q "bad_agent" "$log" || fail "$name: the log $log does not hold the agent's stderr"
  fi
}

# Crashes: exit 1, the status or the signal.
expect 1 "^twofacets: --agent-cmd 'no-such-agent-program': cannot start 'no-such-agent-program'" nostart -- \
  "${short[@]}" --agent-cmd 'no-such-agent-program' --agent-file "$agents/bad_agent.py"
expect 1 "seed 0, epoch 1, step 1: the agent exited with status 3 instead of answering \(its stderr is in .*agent-logs/agent-1.log\)$" exit -- \
  "${short[@]}" --agent-cmd "$bad exit"
expect 1 "seed 1, epoch 2, step 5: the agent was killed by signal 9 \(Killed\) instead of answering" killed -- \
  "${short[@]}" --agent-cmd "$bad killed 1 2 5"
expect 1 "after its last seed: the agent exited with status 4" byestatus -- "${short[@]}" --agent-cmd "$bad byestatus"

# Protocol violations: exit 2, the offending text quoted.
expect 2 "seed 0, epoch 1, step 1: the answer is not JSON: 'hello there' \(the agent's stderr is in .*agent-1.log\)$" notjson -- \
  "${short[@]}" --agent-cmd "$bad notjson"
expect 2 "seed 0, epoch 1, step 3: the answer is an array, not an object: '\[1, 2\]'" array -- \
  "${short[@]}" --agent-cmd "$bad array 0 1 3"
expect 2 "seed 1, epoch 1, step 2: unknown key 'confidence' .*: '\{\"action\": 1, \"confidence\": 0.5\}'" unknownkey -- \
  "${short[@]}" --agent-cmd "$bad unknownkey 1 1 2"
expect 2 "seed 0, epoch 2, step 7: the action 7 is not from 0 to 3: '\{\"action\": 7\}'" range -- \
  "${short[@]}" --agent-cmd "$bad range 0 2 7"
expect 2 "seed 0, epoch 1, step 1: the answer lacks the key 'action': '\{\"acton\": 1\}'" missing -- \
  "${short[@]}" --agent-cmd "$bad missing"
expect 2 "the handshake: the answer to hello lacks the key 'protocol'" noprotocol -- "${short[@]}" --agent-cmd "$bad noprotocol"
expect 2 "the handshake: the agent speaks protocol 2, this suite speaks protocol 1: '\{\"protocol\": 2\}'" version -- \
  "${short[@]}" --agent-cmd "$bad version"
expect 2 "seed 0, epoch 3, its report at the end of the epoch: 'values' has 3 numbers, the maze has 49 states" values -- \
  "${short[@]}" --agent-cmd "$bad values 0 3 report"
expect 2 "seed 0, epoch 1, step 4: a line longer than 1048576 bytes: '\{\"action\": \"xxx.*\.\.\.' \(1048576 bytes\)" megabytes -- \
  "${short[@]}" --agent-cmd "$bad megabytes 0 1 4"
# (10 s, not less: the handshake waits as long, and Python took more than 3 s to start on a
# machine running two other Python agents and a build.)
start=$(date +%s)
expect 2 "seed 1, epoch 1, step 3: no answer within 10 s \(--agent-timeout; the agent's stderr is in .*\)$" silent -- \
  "${short[@]}" --agent-cmd "$bad silent 1 1 3" --agent-timeout 10
[ $(($(date +%s) - start)) -lt 40 ] || fail "silent: the timeout of 10 s took more than 40 s"

# The same with two threads: the run still stops with one line, whichever seed fails first.
expect 2 "seed 1, epoch 1, step 2: the action 7 is not from 0 to 3" threads -- \
  --scenario S1 --set epoch.count=3 --set maze.change_epoch=3 --set epoch.cap=40 --seeds 0-3 --threads 2 --agent-cmd "$bad range 1 1 2"

# Bad commands and flags: exit 2 before anything starts.
expect 2 "^twofacets: --agent-cmd $python a \| b: '\|' is shell syntax" shell -- "${short[@]}" --agent-cmd "$python a | b"
expect 2 "^twofacets: --agent-timeout 0: must be above 0" timeout0 -- "${short[@]}" --agent-cmd "$bad exit" --agent-timeout 0
expect 2 "excludes" both -- "${short[@]}" --agent rbe --agent-cmd "$bad exit"
expect 2 "^twofacets: run: give an agent, --agent PRESET or --agent-cmd COMMAND" neither -- "${short[@]}"
expect 2 "^twofacets: --agent-name rbe: a preset of spec/agents has this name" presetname -- \
  "${short[@]}" --agent-cmd "$bad exit" --agent-name rbe
expect 2 "^twofacets: --set temperature.t0=1: an external agent" agentkey -- \
  "${short[@]}" --agent-cmd "$bad exit" --set temperature.t0=1

# A finished run replaced by a failing one keeps its files, byte for byte.
good=$tmp/good
"$bin" run "${short[@]}" --agent-cmd "$python $agents/bad_agent.py fine" --agent-name fine --out "$good" \
  || fail "a well-behaved run failed"
cp "$good/epochs.csv" "$tmp/epochs.before"
cp "$good/manifest.json" "$tmp/manifest.before"
"$bin" run "${short[@]}" --agent-cmd "$bad range 1 1 2" --agent-name fine --out "$good" --replace 2>"$tmp/replace.err"
[ $? -eq 2 ] || fail "replace: a failing run did not exit 2: $(cat "$tmp/replace.err")"
cmp -s "$good/epochs.csv" "$tmp/epochs.before" || fail "replace: epochs.csv changed"
cmp -s "$good/manifest.json" "$tmp/manifest.before" || fail "replace: manifest.json changed"
"$bin" verify "$good" >/dev/null || fail "replace: the kept folder does not verify"

finish
