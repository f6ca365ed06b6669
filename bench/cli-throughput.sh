#!/usr/bin/env bash
# bench/cli-throughput.sh NAIVE BIN... : environment steps per CPU second of whole
# `twofacets run --threads 1` commands (spec loading, every seed, epochs.csv and manifest.json
# written), for every preset on S1 and S2, next to the shared naive loop (NAIVE: a build of
# /work/shared/bench/naive_loop.cpp that prints "q N" and "rbe N") run in the same round.
# CPU seconds (user + sys), not wall: the ratio holds on a machine shared with other work.
set -eu
naive=$1; shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
seeds() {  # about one CPU second per command at the current speed
  case "$1/$2" in
    S1/q_tmin0.05) echo 0-59 ;; S2/q_tmin0.05) echo 0-149 ;;
    S1/q_tmin1.5) echo 0-499 ;; S2/q_tmin1.5) echo 0-999 ;;
    S1/q_tmin2) echo 0-799 ;; S2/q_tmin2) echo 0-999 ;;
    S1/*) echo 0-499 ;; *) echo 0-999 ;;
  esac
}
printf '%-14s' run; "$naive" | awk '{printf "  naive_%s", $1}'; for b in "$@"; do printf '  %s' "$(basename "$b")"; done; echo
for sc in S1 S2; do
  for a in q_tmin0.05 q_tmin1.5 q_tmin2 rbe dae rbdae; do
    line=$(printf '%-14s' "$sc/$a")
    line+=$("$naive" | awk '{printf "  %.1fM", $2 / 1e6}')
    for b in "$@"; do
      /usr/bin/time -f "%U %S" -o "$tmp/time" "$b" run --scenario "$sc" --agent "$a" --seeds "$(seeds "$sc" "$a")" \
        --threads 1 --out "$tmp/out" >/dev/null 2>&1
      steps=$(awk -F, 'NR > 1 { s += $6 } END { print s }' "$tmp/out/epochs.csv")
      line+=$(awk -v n="$steps" '{ printf "  %.1fM", n / ($1 + $2) / 1e6 }' "$tmp/time")
    done
    echo "$line"
  done
done
