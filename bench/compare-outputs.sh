#!/usr/bin/env bash
# bench/compare-outputs.sh BEFORE AFTER WORK: runs both binaries on every check the performance
# work was held to and cmp's every epochs.csv (docs/performance.md): S1 and S2, every preset,
# seeds 0-299, and the --set readings below (56 runs). Exit status 1 on the first difference.
set -eu
before=$1; after=$2; work=$3
runs=()
for sc in S1 S2; do
  for a in q_tmin0.05 q_tmin1.5 q_tmin2 rbe dae rbdae; do runs+=("$sc|$a|"); done
  for a in dae rbdae; do runs+=("$sc|$a|detector.test=as-printed"); done
  for a in rbe rbdae; do runs+=("$sc|$a|recency.scope=state"); done
  for a in rbe rbdae; do runs+=("$sc|$a|recency.weight=0.1"); done
  runs+=("$sc|rbe|recency.weight=0.1 recency.scope=state")
  for a in q_tmin0.05 rbe dae rbdae; do
    runs+=("$sc|$a|temperature.reset=episode")
    runs+=("$sc|$a|learning.rate_decay=0.99 learning.rate_floor=0.1")
  done
  runs+=("$sc|rbdae|detector.clear=all" "$sc|dae|detector.clear=none" "$sc|rbdae|detector.when=always" "$sc|dae|detector.when=always")
  runs+=("$sc|dae|detector.zero_variance=never detector.reset_rate=false")
  runs+=("$sc|rbdae|detector.test=as-printed detector.clear=all temperature.reset=episode")
  runs+=("$sc|rbdae|detector.test=as-printed recency.weight=0.1 recency.scope=state detector.when=always")
done
n=0
for r in "${runs[@]}"; do
  IFS='|' read -r sc a sets <<<"$r"
  args=(run --scenario "$sc" --agent "$a" --seeds 0-299 --threads 0)
  for kv in $sets; do args+=(--set "$kv"); done
  n=$((n + 1))
  "$before" "${args[@]}" --out "$work/before/$n" >/dev/null 2>&1
  "$after" "${args[@]}" --out "$work/after/$n" >/dev/null 2>&1
  cmp "$work/before/$n/epochs.csv" "$work/after/$n/epochs.csv" || { echo "differs: $sc $a $sets"; exit 1; }
done
echo "$n epochs.csv files identical"
