#!/usr/bin/env bash
# One task of the job array: shard $SLURM_ARRAY_TASK_ID of N of a sweep or a study.
#   sbatch --array=0-$((N-1)) reproduce/slurm/shard.sbatch N TWOFACETS COMMAND ARGS...
# COMMAND is `sweep` or a study's run (sensitivity run, robustness run, ...). N is given,
# not read from $SLURM_ARRAY_TASK_COUNT, so that resubmitting some indices (--array=3,7) still
# runs shard 3 of N. The task's threads are its CPUs unless ARGS sets --threads. Each task is
# resumable (docs/slurm.md, spec/algorithms.md O8, O11): killed by the scheduler, it
# loses only the chunk or point it was computing; rerun, it checks what is there and goes on.
#SBATCH --job-name=twofacets-shard
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: shard.sbatch N TWOFACETS COMMAND ARGS..." >&2; exit 2; }
shards=$1 bin=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?shard.sbatch runs as a task of a job array (sbatch --array=0-$((shards - 1)))}"
threads=()
case " $* " in *" --threads "* | *" --threads="*) ;; *) threads=(--threads "${SLURM_CPUS_PER_TASK:-1}") ;; esac
echo "twofacets shard $SLURM_ARRAY_TASK_ID/$shards on $(hostname -s): $bin $* ${threads[*]}" >&2
exec "$bin" "$@" --shard "$SLURM_ARRAY_TASK_ID/$shards" "${threads[@]}"
