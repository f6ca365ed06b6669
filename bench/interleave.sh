#!/usr/bin/env bash
# bench/interleave.sh FILTER BENCH_BINARY... : runs each twofacets_bench binary on the benchmarks
# matching FILTER, in turn, REPS times (default 3), and prints for each (binary, benchmark) the
# best items_per_second in M/s. Interleaving and the best of several runs are what make two
# binaries comparable on a machine whose speed drifts (docs/performance.md).
set -eu
filter=$1
shift
for _ in $(seq "${REPS:-3}"); do
  for b in "$@"; do
    "$b" --benchmark_filter="$filter" --benchmark_min_time=0.5 2>/dev/null |
      awk -v b="$b" '/items_per_second/ { for (i = 1; i <= NF; i++) if ($i ~ /^items_per_second=/) {
        v = $i; sub("items_per_second=", "", v); sub("M/s", "", v); print b, $1, v } }'
  done
done | awk '{ k = $1 " " $2; if (!(k in best) || $3 + 0 > best[k]) best[k] = $3 + 0 }
            END { for (k in best) printf "%s %.2f\n", k, best[k] }' | sort -k2,2 -k1,1
