#!/usr/bin/env bash
# The Slurm scripts end to end (ctest label "slurm", issue 16): a one-node cluster of its own
# (munged, slurmctld, slurmd in a temporary folder, never /etc/slurm), a sweep and the
# sensitivity study submitted with reproduce/slurm/submit.sh as job arrays with the dependent
# merge / finishing job, every result file compared byte for byte with the same commands run on
# one machine; then a study shard killed mid-way (SIGKILL while suspended, then cancelled), its finishing job
# cancelled by --kill-on-invalid-dep, the submission repeated, and again nothing differs;
# a third submission of the finished work changes no byte. Stops the daemons it started, by PID.
# Usage: slurm_test.sh TWOFACETS REPO_DIR
# Exit 77 (ctest SKIP_RETURN_CODE) only where the Slurm daemons are not installed and cannot be
# (not root): `make -f Makefile.paper test` installs them (scripts/install-deps.sh slurm).
set -u
BIN=$(realpath "$1") REPO=$(realpath "$2")
START=$SECONDS
fails=0
ok() { echo "ok: $*"; }
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
die() { echo "FAIL: $*"; exit 1; }

for tool in slurmctld slurmd munged sbatch squeue scontrol scancel sinfo; do
  command -v "$tool" >/dev/null 2>&1 || PATH=$PATH:/usr/sbin command -v "$tool" >/dev/null 2>&1 || {
    echo "SKIP: $tool is not installed (scripts/install-deps.sh slurm installs slurm-wlm and munge, as root)"
    exit 77
  }
done
PATH=$PATH:/usr/sbin
[ "$(id -u)" -eq 0 ] || { echo "SKIP: the test cluster's slurmd and munged (as the munge user) need root"; exit 77; }
id munge >/dev/null 2>&1 || die "munge is installed but there is no munge user"

T=$(mktemp -d /tmp/twofacets-slurm.XXXXXX) || die "mktemp"
chmod 0711 "$T"  # munged (user munge) must reach its folder inside
PIDS=()
cleanup() {
  # Our jobs first (the daemons must be up to cancel them), then the daemons, newest first.
  if [ -f "$T/slurm.conf" ]; then
    SLURM_CONF=$T/slurm.conf timeout 10 scancel --user=root --full --signal=KILL >/dev/null 2>&1
    SLURM_CONF=$T/slurm.conf timeout 10 scancel --user=root >/dev/null 2>&1
    for _ in $(seq 50); do [ -z "$(SLURM_CONF=$T/slurm.conf squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
  fi
  for ((k = ${#PIDS[@]} - 1; k >= 0; k--)); do kill "${PIDS[k]}" 2>/dev/null; done
  for p in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  # Anything our cluster started and left (a job step whose slurmd is gone) works in our folder.
  for d in /proc/[0-9]*; do
    case $(readlink "$d/cwd" 2>/dev/null) in "$T" | "$T"/*) kill -9 "${d#/proc/}" 2>/dev/null ;; esac
  done
  if [ "$fails" -ne 0 ] || [ -n "${KEEP:-}" ]; then echo "kept $T (logs in $T/log, job logs in $T/*/logs)"
  else rm -rf "$T"; fi
}
trap cleanup EXIT
trap 'exit 1' TERM INT  # ctest's timeout: the EXIT trap still stops the daemons

# --- the cluster: munged with a key of its own, slurmctld and slurmd in the foreground --------
M=$T/munge
mkdir -p "$M" "$T/log" "$T/state" "$T/spool"
chown munge:munge "$M" && chmod 0711 "$M"
runuser -u munge -- mungekey --create --keyfile="$M/munge.key" 2>/dev/null ||
  runuser -u munge -- dd if=/dev/urandom of="$M/munge.key" bs=128 count=1 status=none || die "cannot make a munge key"
chmod 0400 "$M/munge.key"
runuser -u munge -- munged --key-file="$M/munge.key" --socket="$M/munge.socket" --pid-file="$M/munged.pid" \
  --log-file="$M/munged.log" --seed-file="$M/munged.seed" || die "munged did not start: $(tail -2 "$M/munged.log")"
for _ in $(seq 50); do [ -s "$M/munged.pid" ] && break; sleep 0.1; done
PIDS+=("$(cat "$M/munged.pid")")  # munged forks: its pid file, not $!, holds the daemon's PID

free_port() {  # a port nothing listens on, away from Slurm's defaults (6817, 6818)
  local p
  while :; do
    p=$((20000 + RANDOM % 20000))
    (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return; }
  done
}
HOST=$(hostname -s)
CTLD_PORT=$(free_port) SLURMD_PORT=$(free_port)
while [ "$SLURMD_PORT" = "$CTLD_PORT" ]; do SLURMD_PORT=$(free_port); done
cat >"$T/slurm.conf" <<EOF
ClusterName=twofacets-test
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$M/munge.socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
ReturnToService=2
MinJobAge=600
KillWait=5
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$T/slurm.conf
slurmctld -D -f "$SLURM_CONF" >"$T/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" >"$T/log/slurmd.out" 2>&1 &
PIDS+=($!)
state=
for _ in $(seq 150); do
  state=$(sinfo -h -n "$HOST" -o %T 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || die "the node is '$state', not idle, 30 s after start: $(tail -3 "$T/log/slurmctld.log")"
ok "one-node cluster up ($HOST, slurmctld :$CTLD_PORT, slurmd :$SLURMD_PORT) after $((SECONDS - START)) s"

# --- the work: the same relative paths in every tree, so that the manifests' records match ----
tree() {
  mkdir -p "$T/$1" && ln -s "$REPO/spec" "$REPO/reproduce" "$REPO/tests" "$T/$1/" && ln -s "$BIN" "$T/$1/twofacets"
}
SWEEP=(sweep --plan reproduce/figures.toml --out results/sweep --seeds test --threads 1)
CLAIMS_FLAGS="--family paper --power-replicates 50 --no-mde"
SENS=(sensitivity run --plan tests/data/plans/tiny_sensitivity.toml --figures reproduce/figures.toml
      --claims spec/claims.toml --out results/sensitivity --seeds 0-4 --power-replicates 50 --threads 1)

tree local
(
  cd "$T/local" || exit 1
  ./twofacets "${SWEEP[@]}" 2>/dev/null &&
    ./twofacets merge --plan reproduce/figures.toml --out results/sweep --seeds test 2>/dev/null &&
    # shellcheck disable=SC2086
    ./twofacets claims --results results/sweep --claims spec/claims.toml --out results/sweep/claims.csv \
      --threads 1 $CLAIMS_FLAGS &&
    ./twofacets "${SENS[@]}" >/dev/null 2>&1
) || die "the local run failed"
LOCAL_S=$((SECONDS - START))
ok "local run: sweep, merge, claims and the sensitivity study"

# Waits for jobs to leave the queue; prints each one's final state.
wait_jobs() {
  local deadline=$((SECONDS + 120)) j s
  while [ -n "$(squeue -h -j "$(IFS=,; echo "$*")" 2>/dev/null)" ]; do
    [ $SECONDS -lt $deadline ] || { echo "timeout"; return 1; }
    sleep 0.5
  done
  for j in "$@"; do
    s=$(scontrol -o show job "$j" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort -u | paste -sd' ')
    echo "$j ${s:-unknown}"
  done
}
submit() {  # TREE SHARDS COMMAND...: submit.sh's two ids as "ARRAY FINISH"
  local t=$1 n=$2 extra=()
  shift 2
  [ "$1" = sweep ] && extra=(--claims spec/claims.toml --claims-flags "$CLAIMS_FLAGS")
  (cd "$T/$t" && reproduce/slurm/submit.sh --shards "$n" --cpus 1 --logs logs --bin ./twofacets "${extra[@]}" -- "$@" \
    2>>"$T/log/submit.err") | awk '{print $2}' | paste -sd' '
}
compare() {  # TREE: every file under results/ equal to the local run's, byte for byte
  local d
  d=$(diff -r --exclude='.twofacets-*.lock' "$T/local/results" "$T/$1/results" 2>&1)
  [ -z "$d" ] && ok "$1: every file under results/ equals the local run's byte for byte ($(find "$T/$1/results" -type f \
    ! -name '.twofacets-*.lock' | wc -l) files)" || fail "$1 differs from the local run: $(echo "$d" | head -5)"
}

# --- submitted: 3 shards each, the dependent jobs merge / finish ------------------------------
tree cluster
CLUSTER_START=$SECONDS
read -r sw_array sw_finish < <(submit cluster 3 "${SWEEP[@]}")
read -r se_array se_finish < <(submit cluster 3 "${SENS[@]}")
[ -n "$sw_finish" ] && [ -n "$se_finish" ] || die "submit.sh printed no job ids: $(tail -3 "$T/log/submit.err")"
states=$(wait_jobs "$sw_array" "$sw_finish" "$se_array" "$se_finish") || die "jobs still queued after 120 s"
CLUSTER_S=$((SECONDS - CLUSTER_START))
[ "$(echo "$states" | grep -vc 'JobState=COMPLETED$')" -eq 0 ] && ok "every job completed: $(echo "$states" | paste -sd';')" ||
  fail "job states: $(echo "$states" | paste -sd';')"
# afterok: the merge started only once every shard had ended (the array may be over before a
# look at the pending job's Dependency field, so the record's times are compared).
last_end=$(scontrol -o show job "$sw_array" | grep -o 'EndTime=[^ ]*' | cut -d= -f2 | sort | tail -1)
merge_start=$(scontrol -o show job "$sw_finish" | grep -o 'StartTime=[^ ]*' | cut -d= -f2)
[ -n "$last_end" ] && [ "$(printf '%s\n' "$last_end" "$merge_start" | sort | tail -1)" = "$merge_start" ] &&
  ok "the merge job started ($merge_start) after the last shard ended ($last_end)" ||
  fail "merge started $merge_start, last shard ended $last_end"
for k in 0 1 2; do
  [ -s "$T/cluster/logs/twofacets-shard-${sw_array}_$k.out" ] || fail "no log twofacets-shard-${sw_array}_$k.out"
done
[ -s "$T/cluster/logs/twofacets-finish-$sw_finish.out" ] && ok "log names carry the array and task ids (%A_%a)" ||
  fail "no log twofacets-finish-$sw_finish.out: $(ls "$T/cluster/logs")"
# The shards did the work: each sensitivity shard computed points, and the finishing job found
# the default and the three readings complete instead of computing them.
computed=$(cat "$T"/cluster/logs/twofacets-shard-"${se_array}"_*.out | grep -c 'computed in')
found=$(grep -c 'found in' "$T/cluster/logs/twofacets-finish-$se_finish.out")
for k in 0 1 2; do
  grep -q 'points: ' "$T/cluster/logs/twofacets-shard-${se_array}_$k.out" ||
    fail "sensitivity shard $k did not end with its summary line"
done
# (A shard that finds every earlier point complete goes on past the study's wait, O11, so the
# shards may compute more than the 4.)
[ "$computed" -ge 4 ] && [ "$found" -ge 4 ] && ok "sensitivity: the shards computed $computed points (the 4 one-at-a-time ones at least), the finishing job found $found" ||
  fail "sensitivity: $computed points computed by shards (expected >= 4), $found found by the finishing job"
compare cluster

# --- a shard stopped by the scheduler mid-way, resubmitted --------------------------------
# 2 shards: shard 0 computes points 0 and 2 (default, A4-w0.1). Once the first is complete the
# task is suspended (so the check below is not a race), checked to be mid-way, then cancelled.
tree kill
read -r k_array k_finish < <(submit kill 2 "${SENS[@]}")
S=$T/kill/results/sensitivity
deadline=$((SECONDS + 60))
until [ -s "$S/default/manifest.json" ]; do
  [ $SECONDS -lt $deadline ] || die "shard 0 wrote no point in 60 s"
  sleep 0.05
done
# The task's process (shard.sbatch execs twofacets): the one working in this tree as shard 0/2.
shard_pid() {
  local d
  for d in /proc/[0-9]*; do
    [ "$(readlink "$d/cwd" 2>/dev/null)" = "$T/kill" ] || continue
    tr '\0' ' ' <"$d/cmdline" 2>/dev/null | grep -q -- '--shard 0/2' && echo "${d#/proc/}"
  done
}
scontrol suspend "${k_array}_0" || fail "scontrol suspend ${k_array}_0"
pid= pstate=
for _ in $(seq 100); do  # suspend acts on the node a moment after scontrol returns
  pid=$(shard_pid | head -1)
  [ -n "$pid" ] && pstate=$(awk '{print $3}' "/proc/$pid/stat" 2>/dev/null) && [ "$pstate" = T ] && break
  sleep 0.05
done
[ "$pstate" = T ] || die "shard 0's process (pid '$pid') is not stopped after scontrol suspend (state '$pstate')"
dep=$(scontrol -o show job "$k_finish" | grep -o 'Dependency=[^ ]*')
case $dep in *"afterok:${k_array}_*"*) ok "the finishing job waits on the array: $dep" ;;
  *) fail "the finishing job's dependency while a shard runs: '$dep'" ;; esac
[ ! -e "$S/A4-w0.1/manifest.json" ] && ok "shard 0 stopped mid-way (its first point complete, its second not)" ||
  fail "shard 0 had finished before it was stopped; the test did not kill it mid-way"
# SIGKILL, as the scheduler sends at a time limit once KillWait is over or as a lost node does;
# Slurm does not deliver signals to a suspended task, so the test sends it, then resumes and
# cancels the task so that the scheduler records it as ended.
kill -9 "$pid"
scontrol resume "${k_array}_0" 2>/dev/null
scancel "${k_array}_0"
states=$(wait_jobs "$k_array" "$k_finish") || die "jobs still queued 120 s after the cancel"
# The job is gone from the queue before its process is (KillWait); its shard lock says when.
gone=0
for _ in $(seq 200); do flock -n "$S/.twofacets-study-shard-0-of-2.lock" true && { gone=1; break; }; sleep 0.1; done
[ $gone -eq 1 ] && ok "the cancelled task's process ended (its shard lock is free)" ||
  fail "the cancelled task's process still holds its shard lock 20 s after the cancel"
echo "$states" | grep -q "^$k_finish JobState=CANCELLED" && ok "the finishing job was cancelled with the shard (--kill-on-invalid-dep)" ||
  fail "finishing job after the cancelled shard: $(echo "$states" | paste -sd';')"
[ -e "$S/readings.csv" ] && fail "the study's tables were written although a shard was cancelled"
read -r k_array2 k_finish2 < <(submit kill 2 "${SENS[@]}")
states=$(wait_jobs "$k_array2" "$k_finish2") || die "resubmitted jobs still queued after 120 s"
[ "$(echo "$states" | grep -vc 'JobState=COMPLETED$')" -eq 0 ] || fail "resubmitted: $(echo "$states" | paste -sd';')"
grep -q "default: .*found in" "$T"/kill/logs/twofacets-shard-"${k_array2}"_*.out &&
  ok "the resubmitted shards kept the point finished before the cancel" || fail "the resubmitted shards recomputed the default point"
rm -rf "$T/kill/results/sweep" && cp -a "$T/local/results/sweep" "$T/kill/results/"  # only the study runs here
compare kill

# --- the finished work submitted again: nothing changes ------------------------------------
before=$(cd "$T/cluster/results" && find . -type f ! -name '.twofacets-*.lock' -print0 | sort -z | xargs -0 sha256sum)
AGAIN_START=$SECONDS
read -r a1 f1 < <(submit cluster 3 "${SWEEP[@]}")
read -r a2 f2 < <(submit cluster 3 "${SENS[@]}")
states=$(wait_jobs "$a1" "$f1" "$a2" "$f2") || die "jobs still queued after 120 s"
AGAIN_S=$((SECONDS - AGAIN_START))
[ "$(echo "$states" | grep -vc 'JobState=COMPLETED$')" -eq 0 ] || fail "again: $(echo "$states" | paste -sd';')"
after=$(cd "$T/cluster/results" && find . -type f ! -name '.twofacets-*.lock' -print0 | sort -z | xargs -0 sha256sum)
[ "$before" = "$after" ] && ok "submitted again: no file changed ($AGAIN_S s for both, shards skipping complete work)" ||
  fail "submitted again, files changed: $(diff <(echo "$before") <(echo "$after") | head -4)"
grep -q 'computed in' "$T"/cluster/logs/twofacets-shard-"${a2}"_*.out && fail "a resubmitted shard recomputed a complete point"

echo "times: local run ${LOCAL_S}s (with the cluster's start), cluster run ${CLUSTER_S}s, resubmission ${AGAIN_S}s, total $((SECONDS - START))s"
[ "$fails" -eq 0 ] && echo "slurm_test: all passed" || echo "slurm_test: $fails failed"
[ "$fails" -eq 0 ]
