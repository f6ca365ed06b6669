#!/usr/bin/env bash
# Submits a sweep or a study to Slurm: a job array of N shards and, after it, the job that
# merges (sweep: merge, then claims) or finishes the study. Prints the two job ids.
#   reproduce/slurm/submit.sh [options] -- COMMAND ARGS...
#     COMMAND ARGS  a `twofacets` command as it runs on one machine, without --shard:
#                   sweep --plan reproduce/figures.toml --out results
#                   sensitivity --plan reproduce/sensitivity.toml --figures reproduce/figures.toml \
#                     --claims spec/claims.toml --out results/sensitivity
#   --shards N         array tasks (default 8); resubmit with the same N (README.md, "Running on a cluster")
#   --cpus C           CPUs per task, the --threads of each task unless ARGS sets it (default 2)
#   --time T           time limit of each task (sbatch --time; default: the partition's)
#   --logs DIR         log folder (default slurm-logs); names carry the job and task ids:
#                      DIR/twofacets-shard-<array job>_<task>.out, DIR/twofacets-finish-<job>.out
#   --bin PATH         the twofacets binary, on a path every node sees (default build/twofacets)
#   --claims FILE|-    sweep only: the claims file of the finishing `claims` (default spec/claims.toml; - for none)
#   --claims-flags S   sweep only: more flags for it, e.g. "--family paper --no-mde"
#   --sbatch S         more sbatch flags for both jobs, e.g. "--partition=short --account=lab"
# Jobs run in the current folder (sbatch's default), so relative paths mean the same on the
# nodes as here; the folder must be on a file system the nodes share.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
shards=8 cpus=2 time= logs=slurm-logs bin=build/twofacets claims=spec/claims.toml claims_flags= extra=
usage() { sed -n '2,22p' "$0" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case $1 in
    --shards) shards=$2; shift 2 ;;
    --cpus) cpus=$2; shift 2 ;;
    --time) time=$2; shift 2 ;;
    --logs) logs=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --claims) claims=$2; shift 2 ;;
    --claims-flags) claims_flags=$2; shift 2 ;;
    --sbatch) extra=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "submit.sh: unknown option $1 (the command goes after --)" >&2; usage ;;
  esac
done
[ $# -ge 1 ] || usage
case $shards in '' | *[!0-9]* | 0*) echo "submit.sh: --shards $shards: expected a whole number >= 1" >&2; exit 2 ;; esac
case $cpus in '' | *[!0-9]* | 0*) echo "submit.sh: --cpus $cpus: expected a whole number >= 1" >&2; exit 2 ;; esac
case " $* " in *" --shard "* | *" --shard="*) echo "submit.sh: the command must not carry --shard (each task adds its own)" >&2; exit 2 ;; esac
[ -x "$bin" ] || { echo "submit.sh: $bin is not an executable (build it, or give --bin)" >&2; exit 2; }
mkdir -p "$logs"
common=(--parsable --cpus-per-task="$cpus")
[ -n "$time" ] && common+=(--time="$time")
# shellcheck disable=SC2206  # extra sbatch flags are words
[ -n "$extra" ] && common+=($extra)
array=$(sbatch "${common[@]}" --array="0-$((shards - 1))" --output="$logs/%x-%A_%a.out" \
  "$here/shard.sbatch" "$shards" "$bin" "$@")
array=${array%%;*}
finish=$(TWOFACETS_CLAIMS=$claims TWOFACETS_CLAIMS_FLAGS=$claims_flags \
  sbatch "${common[@]}" --dependency="afterok:$array" --kill-on-invalid-dep=yes --output="$logs/%x-%j.out" \
  "$here/finish.sbatch" "$bin" "$@")
finish=${finish%%;*}
echo "shards $array"
echo "finish $finish"
echo "submit.sh: $1 in $shards shards (job array $array, logs $logs/twofacets-shard-${array}_<task>.out), then job $finish" \
  "($logs/twofacets-finish-$finish.out); watch with: squeue -j $array,$finish" >&2
