#!/usr/bin/env bash
# reproduce/slurm/submit.sh checks every argument before it creates or submits anything (issue
# 23): each bad argument is one line on stderr and exit 2, with no sbatch call and no log
# folder; an sbatch that fails leaves no log folder, and a refused finishing job cancels the
# array. sbatch and scancel are stand-ins on PATH that record their arguments, so no cluster is
# needed (the cluster itself: slurm_test.sh).
# Usage: submit_args_test.sh TWOFACETS REPO_DIR
set -u
BIN=$(realpath "$1") REPO=$(realpath "$2")
SUBMIT=$REPO/reproduce/slurm/submit.sh
fails=0
ok() { echo "ok: $*"; }
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
T=$(mktemp -d /tmp/twofacets-submit.XXXXXX) || exit 1
trap 'rm -rf "$T"' EXIT
mkdir -p "$T/fake"
cat >"$T/fake/sbatch" <<'EOF'
#!/usr/bin/env bash
# One line per call: its arguments, each in [brackets] (a word stays one word).
line=
for a in "$@"; do line+="[$a]"; done
echo "$line" >>"$FAKE_LOG"
n=$(wc -l <"$FAKE_LOG")
case ${FAKE_FAIL:-} in "$n") echo "sbatch: error: refused" >&2; exit 1 ;; esac
echo "$((100 + n));cluster"
EOF
cat >"$T/fake/scancel" <<'EOF'
#!/usr/bin/env bash
echo "scancel $*" >>"$FAKE_LOG"
EOF
chmod +x "$T/fake/sbatch" "$T/fake/scancel"
export PATH=$T/fake:$PATH

SWEEP=(sweep --plan "$REPO/reproduce/figures.toml" --out results)
STUDY=(sensitivity run --plan "$REPO/reproduce/sensitivity.toml" --figures "$REPO/reproduce/figures.toml"
  --claims "$REPO/spec/claims.toml" --out results/sensitivity)
n=0
# submit WANT_STATUS ARGS...: submit.sh in a new folder; sets D (the folder), OUT, ERR.
submit() {
  local want=$1
  shift
  n=$((n + 1))
  D=$T/case$n
  mkdir -p "$D"
  ln -s "$REPO/spec" "$D/spec"  # the sweep's default --claims, spec/claims.toml
  (cd "$D" && FAKE_LOG=$D/sbatch.log "$SUBMIT" --bin "$BIN" "$@" >"$D/out" 2>"$D/err")
  STATUS=$?
  ERR=$(cat "$D/err")
  [ "$STATUS" -eq "$want" ] || { fail "submit.sh $*: exit $STATUS, expected $want: $ERR"; return 1; }
}
# refused WHAT TEXT ARGS...: exit 2, one line holding TEXT, nothing submitted, no log folder.
refused() {
  local what=$1 text=$2
  shift 2
  submit 2 "$@" || return
  if [ "$(wc -l <"$D/err")" -ne 1 ]; then fail "$what: not one line: $ERR"
  elif [[ $ERR != *"$text"* ]]; then fail "$what: the message does not say '$text': $ERR"
  elif [ -e "$D/sbatch.log" ]; then fail "$what: sbatch was called: $(cat "$D/sbatch.log")"
  elif [ -e "$D/slurm-logs" ]; then fail "$what: the log folder was created"
  else ok "$what refused: $ERR"; fi
}

refused "--shards without a value" "--shards needs a value" --shards
refused "--shards followed by an option" "--shards --cpus: expected a value" --shards --cpus 2 -- "${SWEEP[@]}"
refused "a huge --shards" "from 1 to 4000000" --shards 99999999999999999999999 -- "${SWEEP[@]}"
refused "--shards 4000001" "from 1 to 4000000" --shards 4000001 -- "${SWEEP[@]}"
refused "--shards 0" "from 1 to 4000000" --shards 0 -- "${SWEEP[@]}"
refused "--cpus 2000" "--cpus 2000: expected a whole number from 1 to 1024" --cpus 2000 -- "${SWEEP[@]}"
refused "--time 2h" "--time 2h" --time 2h -- "${SWEEP[@]}"
refused "--logs without a value" "--logs needs a value" --logs
touch "$T/afile"
refused "--logs naming a file" "not a folder" --logs "$T/afile" -- "${SWEEP[@]}"
refused "a run command" "run: does not take --shard" -- run --scenario S1 --agent dae --out r
refused "an unknown command" "sweeep: does not take --shard" -- sweeep --out r
refused "a sweep without --out" "needs --out" -- sweep --plan "$REPO/reproduce/figures.toml"
refused "a missing plan" "nothing.toml: no such file" -- sweep --plan "$T/nothing.toml" --out results
refused "--plan=missing" "nothing.toml: no such file" -- sweep --plan="$T/nothing.toml" --out results
refused "a missing --spec folder" "no such folder" -- "${SWEEP[@]}" --spec "$T/nothing"
refused "the command carrying --shard" "must not carry --shard" -- "${SWEEP[@]}" --shard 0/2
refused "--sbatch '*'" "expected sbatch flags" --sbatch '*' -- "${SWEEP[@]}"
refused "--sbatch setting --array" "sets this flag itself" --sbatch "--array=0-3" -- "${SWEEP[@]}"
refused "--claims for a study" "for a sweep's finishing claims" --claims "$REPO/spec/claims.toml" -- "${STUDY[@]}"
refused "a missing --claims file" "nothing.toml: no such file" --claims "$T/nothing.toml" -- "${SWEEP[@]}"
refused "a missing binary" "not an executable file" --bin "$T/nothing" -- "${SWEEP[@]}"
refused "no command" "no command after --" --shards 2 --

# A good submission: two sbatch calls, the second after the first; the extra flags as words.
if submit 0 --shards 3 --cpus 4 --time 1:00:00 --sbatch "--comment=* -p short" -- "${STUDY[@]}"; then
  log=$(cat "$D/sbatch.log")
  first=$(sed -n 1p "$D/sbatch.log") second=$(sed -n 2p "$D/sbatch.log")
  if [ "$(wc -l <"$D/sbatch.log")" -ne 2 ]; then fail "a good submission: not two sbatch calls: $log"
  elif [[ $first != *"[--cpus-per-task=4][--time=1:00:00][--comment=*][-p][short][--array=0-2]"* ]]; then
    fail "a good submission: the array's flags: $first"
  elif [[ $second != *"[--dependency=afterok:101]"*"[sensitivity]"* ]]; then fail "a good submission: the finishing job: $second"
  elif [ ! -d "$D/slurm-logs" ] || [ "$(cat "$D/out")" != "$(printf 'shards 101\nfinish 102')" ]; then
    fail "a good submission: logs or job ids: $(cat "$D/out")"
  else ok "a good submission: an array of 3 and its finishing job, '*' passed as one word"; fi
fi
# sbatch refuses the array: nothing left behind, exit 1.
if FAKE_FAIL=1 submit 1 -- "${SWEEP[@]}"; then
  if [ -e "$D/slurm-logs" ]; then fail "a refused array left the log folder"
  elif [ "$(wc -l <"$D/err")" -ne 2 ]; then fail "a refused array: not sbatch's line and one of ours: $ERR"
  else ok "a refused array leaves no log folder"; fi
fi
# sbatch refuses the finishing job: the array is cancelled.
if FAKE_FAIL=2 submit 1 -- "${SWEEP[@]}"; then
  if ! grep -qx "scancel 101" "$D/sbatch.log"; then fail "a refused finishing job: the array was not cancelled"
  else ok "a refused finishing job cancels the array: $(tail -1 "$D/err")"; fi
fi

[ "$fails" -eq 0 ] && echo "all passed" && exit 0
echo "$fails failed"
exit 1
