#!/usr/bin/env bash
# Submits a sweep or a study to Slurm: a job array of N shards and, after it, the job that
# merges (sweep: merge, then claims) or finishes the study. Prints the two job ids.
#   reproduce/slurm/submit.sh [options] -- COMMAND ARGS...
#     COMMAND ARGS  a `twofacets` command as it runs on one machine, without --shard:
#                   sweep --plan reproduce/figures.toml --out results
#                   sensitivity run --plan reproduce/sensitivity.toml --figures reproduce/figures.toml \
#                     --claims spec/claims.toml --out results/sensitivity
#   --shards N         array tasks, 1-4000000 (default 8); resubmit with the same N (docs/slurm.md)
#   --cpus C           CPUs per task, 1-1024, the --threads of each task unless ARGS sets it (default 2)
#   --time T           time limit of each task (sbatch --time: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S; default: the partition's)
#   --logs DIR         log folder (default slurm-logs); names carry the job and task ids:
#                      DIR/twofacets-shard-<array job>_<task>.out, DIR/twofacets-finish-<job>.out
#   --bin PATH         the twofacets binary, on a path every node sees (default build/twofacets)
#   --claims FILE|-    sweep only: the claims file of the finishing `claims` (default spec/claims.toml; - for none)
#   --claims-flags S   sweep only: more flags for it, e.g. "--family paper --no-mde"
#   --sbatch S         more sbatch flags for both jobs, e.g. "--partition=short --account=lab"
# Jobs run in the current folder (sbatch's default), so relative paths mean the same on the
# nodes as here; the folder must be on a file system the nodes share. Every argument is checked
# before anything is created or submitted (a bad one: one line, exit 2): COMMAND must be one
# that takes --shard (sweep or a study), ARGS must give --out, and the files ARGS name with
# --plan, --figures, --claims and --spec must be there.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
shards=8 cpus=2 time= logs=slurm-logs bin=build/twofacets claims=spec/claims.toml claims_flags= extra=
claims_given=
usage() { sed -n '2,/^set /{/^set /d;p;}' "$0" >&2; exit "$1"; }
bad() { echo "submit.sh: $*" >&2; exit 2; }
# value OPTION ARGC VALUE: an option's value must be there and must not be the next option.
value() {
  [ "$2" -ge 2 ] || bad "$1 needs a value"
  case $1 in
    --sbatch | --claims-flags) ;;
    --claims) [ "$3" = - ] || case $3 in -*) bad "$1 $3: expected a file (or - for none), not an option" ;; esac ;;
    *) case $3 in -*) bad "$1 $3: expected a value, not an option" ;; esac ;;
  esac
}
[ $# -gt 0 ] || usage 2
while [ $# -gt 0 ]; do
  case $1 in
    -h | --help) usage 0 ;;
    --shards | --cpus | --time | --logs | --bin | --claims | --claims-flags | --sbatch)
      value "$1" $# "${2-}" ;;&
    --shards) shards=$2; shift 2 ;;
    --cpus) cpus=$2; shift 2 ;;
    --time) time=$2; shift 2 ;;
    --logs) logs=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --claims) claims=$2 claims_given=1; shift 2 ;;
    --claims-flags) claims_flags=$2 claims_given=1; shift 2 ;;
    --sbatch) extra=$2; shift 2 ;;
    --) shift; break ;;
    *) bad "unknown option $1 (the command goes after --; --help lists the options)" ;;
  esac
done
[ $# -ge 1 ] || bad "no command after -- (reproduce/slurm/submit.sh [options] -- COMMAND ARGS...)"

# whole NAME VALUE MAX: a whole number 1..MAX, compared as text first so that no digit string
# overflows the shell's arithmetic.
whole() {
  case $2 in '' | *[!0-9]* | 0*) bad "$1 $2: expected a whole number from 1 to $3" ;; esac
  [ ${#2} -le ${#3} ] && [ "$2" -le "$3" ] || bad "$1 $2: expected a whole number from 1 to $3"
}
# Slurm's largest job array (MaxArraySize at most 4000001: indices 0-4000000); a cluster's own
# limit is usually lower and is sbatch's to refuse, before anything is submitted.
whole --shards "$shards" 4000000
whole --cpus "$cpus" 1024  # the --threads bound of every command
if [ -n "$time" ]; then
  d='[0-9]+'
  [[ $time =~ ^($d|$d:$d|$d:$d:$d|$d-$d|$d-$d:$d|$d-$d:$d:$d|UNLIMITED|INFINITE)$ ]] ||
    bad "--time $time: expected M, M:S, H:M:S, D-H, D-H:M or D-H:M:S (sbatch --time)"
fi
[ -e "$logs" ] && [ ! -d "$logs" ] && bad "--logs $logs: exists and is not a folder"
# The extra flags as words, never as patterns: '*' stays '*'.
read -r -a extra_words <<<"$extra" || true
prev_takes_value=
for w in ${extra_words[@]+"${extra_words[@]}"}; do
  case $w in
    --array* | --dependency* | --kill-on-invalid-dep* | --output* | --error* | --cpus-per-task* | --parsable* | -a* | -d* | -o* | -e* | -c*)
      bad "--sbatch: $w: submit.sh sets this flag itself" ;;
    -*=* | -?) prev_takes_value= ; [ ${#w} -eq 2 ] && prev_takes_value=1 ;;
    -*) prev_takes_value=1 ;;
    *) [ -n "$prev_takes_value" ] || bad "--sbatch: $w: expected sbatch flags and their values, not a script or a file"
       prev_takes_value= ;;
  esac
done
read -r -a claims_words <<<"$claims_flags" || true

[ -f "$bin" ] && [ -x "$bin" ] || bad "--bin $bin: not an executable file (build it, or give --bin)"
command=$1
case $command in -*) bad "$command: the command goes first after -- (sweep or a study command)" ;; esac
# A command that shards says so in its help; `run`, `claims`, a typo cannot be split in tasks. A
# study's is `STUDY run` (twofacets sensitivity run ...).
words=("$command")
[ "$command" != sweep ] && [ "${2-}" = run ] && words+=(run)
help=$("$bin" "${words[@]}" --help 2>/dev/null) || bad "${words[*]}: not a twofacets command ($bin ${words[*]} --help fails)"
grep -q -- '--shard' <<<"$help" || bad "${words[*]}: does not take --shard (sweep, or a study's run: sensitivity run, robustness run, mechanism run, stochastic run, scale run)"
if [ "$command" != sweep ] && [ -n "$claims_given" ]; then
  bad "--claims and --claims-flags are for a sweep's finishing claims; a study takes --claims in its own arguments"
fi
[ "$command" = sweep ] && [ "$claims" != - ] && { [ -f "$claims" ] || bad "--claims $claims: no such file"; }
out=
args=("$@")
for ((i = 1; i < ${#args[@]}; i++)); do
  a=${args[i]} next=${args[i + 1]-}
  case $a in
    --shard | --shard=*) bad "the command must not carry --shard (each task adds its own)" ;;
    --out) out=$next ;;
    --out=*) out=${a#--out=} ;;
  esac
  case $a in
    --plan | --figures | --claims) [ -f "$next" ] || bad "$command $a ${next}: no such file" ;;
    --plan=* | --figures=* | --claims=*) [ -f "${a#*=}" ] || bad "$command ${a}: no such file" ;;
    --spec) [ -d "$next" ] || bad "$command $a ${next}: no such folder" ;;
    --spec=*) [ -d "${a#*=}" ] || bad "$command ${a}: no such folder" ;;
  esac
done
[ -n "$out" ] || bad "$command: the command needs --out (the folder the tasks and the finishing job share)"
command -v sbatch >/dev/null 2>&1 || { echo "submit.sh: sbatch is not on PATH (run this on a Slurm login node)" >&2; exit 1; }

made_logs=
[ -d "$logs" ] || { mkdir -p "$logs" && made_logs=1; }
common=(--parsable --cpus-per-task="$cpus")
[ -n "$time" ] && common+=(--time="$time")
common+=(${extra_words[@]+"${extra_words[@]}"})
if ! array=$(sbatch "${common[@]}" --array="0-$((shards - 1))" --output="$logs/%x-%A_%a.out" \
  "$here/shard.sbatch" "$shards" "$bin" "$@"); then
  [ -n "$made_logs" ] && rmdir "$logs" 2>/dev/null
  echo "submit.sh: sbatch refused the job array; nothing was submitted" >&2
  exit 1
fi
array=${array%%;*}
if ! finish=$(TWOFACETS_CLAIMS=$claims TWOFACETS_CLAIMS_FLAGS=${claims_words[*]-} \
  sbatch "${common[@]}" --dependency="afterok:$array" --kill-on-invalid-dep=yes --output="$logs/%x-%j.out" \
  "$here/finish.sbatch" "$bin" "$@"); then
  # Shards without their finishing job would compute for nothing: take the array back.
  scancel "$array" 2>/dev/null || true
  echo "submit.sh: sbatch refused the finishing job; cancelled the job array $array" >&2
  exit 1
fi
finish=${finish%%;*}
echo "shards $array"
echo "finish $finish"
echo "submit.sh: $1 in $shards shards (job array $array, logs $logs/twofacets-shard-${array}_<task>.out), then job $finish" \
  "($logs/twofacets-finish-$finish.out); watch with: squeue -j $array,$finish" >&2
