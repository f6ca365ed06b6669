#!/usr/bin/env bash
# bench/figures.sh BIN OUT [SEEDS] [THREADS]: the runs behind the five figures, as the project
# makes them (twofacets run, epochs.csv and manifest.json written): S1 with q_tmin0.05,
# q_tmin1.5, dae, rbe, rbdae and S2 with q_tmin0.05, q_tmin2, dae, rbe, rbdae, SEEDS seeds
# (default 0-999) on THREADS threads (default 0: all cores). Time it with
#   hyperfine --runs 3 'bench/figures.sh build/twofacets /tmp/figures'
set -eu
bin=$1; out=$2; seeds=${3:-0-999}; threads=${4:-0}
for run in S1:q_tmin0.05 S1:q_tmin1.5 S1:dae S1:rbe S1:rbdae S2:q_tmin0.05 S2:q_tmin2 S2:dae S2:rbe S2:rbdae; do
  sc=${run%%:*}; agent=${run#*:}
  "$bin" run --scenario "$sc" --agent "$agent" --seeds "$seeds" --threads "$threads" --out "$out/$sc/$agent" 2>/dev/null
done
