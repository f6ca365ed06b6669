#!/usr/bin/env bash
# The job that runs once every shard has finished (sbatch --dependency=afterok:ARRAY
# --kill-on-invalid-dep=yes, so that a failed shard cancels it instead of leaving it pending):
#   sbatch reproduce/slurm/finish.sbatch TWOFACETS COMMAND ARGS...
# For `sweep`: `merge` with the sweep's --plan, --out, --seeds and --spec, then, unless
# TWOFACETS_CLAIMS is "-", `claims --results OUT --claims TWOFACETS_CLAIMS (default
# spec/claims.toml) --out OUT/claims.csv TWOFACETS_CLAIMS_FLAGS`. For a study: the same command
# without --shard, which reuses every point the shards computed, computes the points that
# needed their results and writes the study's tables (spec/algorithms.md O11).
#SBATCH --job-name=twofacets-finish
#SBATCH --output=%x-%j.out
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: finish.sbatch TWOFACETS COMMAND ARGS..." >&2; exit 2; }
bin=$1 command=$2
shift 2
threads=()
case " $* " in *" --threads "* | *" --threads="*) ;; *) threads=(--threads "${SLURM_CPUS_PER_TASK:-1}") ;; esac
if [ "$command" != sweep ]; then
  echo "twofacets finish: $bin $command $* ${threads[*]}" >&2
  exec "$bin" "$command" "$@" "${threads[@]}"
fi
# The sweep's flags that merge and claims need (merge reads the rest from the manifests).
merge=() spec=() out=
while [ $# -gt 0 ]; do
  case $1 in
    --plan | --seeds) merge+=("$1" "$2"); shift ;;
    --spec) spec=("$1" "$2"); shift ;;
    --out) out=$2; shift ;;
    --plan=* | --seeds=*) merge+=("$1") ;;
    --spec=*) spec=("$1") ;;
    --out=*) out=${1#--out=} ;;
  esac
  shift
done
[ -n "$out" ] || { echo "finish.sbatch: the sweep has no --out" >&2; exit 2; }
echo "twofacets finish: merge ${merge[*]} --out $out" >&2
"$bin" merge "${merge[@]}" "${spec[@]}" --out "$out"
claims=${TWOFACETS_CLAIMS:-spec/claims.toml}
[ "$claims" = - ] && exit 0
# The flags are words, never patterns (a '*' is not expanded to the node's file names).
read -r -a flags <<<"${TWOFACETS_CLAIMS_FLAGS:-}" || true
"$bin" claims --results "$out" --claims "$claims" --out "$out/claims.csv" "${spec[@]}" "${threads[@]}" \
  ${flags[@]+"${flags[@]}"}
