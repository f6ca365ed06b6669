#!/usr/bin/env bash
# E3 at p = 0 is the deterministic maze, bit for bit (issue 15 item 1): the results files of
# runs with `--set dynamics.slip=0` against fingerprints of the same runs written by the
# binary of 66e3159, the commit before the slip existed (tests/data/slip/pre-e3.sha256: the
# SHA-256 of each epochs.csv or steps.csv without its seal line, whose parameter hash now
# includes the new key). The runs cover the six paper presets on S1 and S2 in the fast loop, two
# textbook learners in the composed loop, a time-step budget and two readings of the register.
# Then the same runs at p = 0.1 must differ from every fingerprint (a check that cannot tell a
# slip from none proves nothing).
# Usage: slip_cli_test.sh TWOFACETS SPEC_DIR DATA_DIR
source "$(dirname "$0")/cli_script_lib.sh"
data=${3:?usage: $script PATH_TO_TWOFACETS SPEC_DIR DATA_DIR}
checked=0
while read -r scenario agent seeds file digest sets; do
  case $scenario in ''|'#'*) continue ;; esac
  args=()
  for kv in ${sets//;/ }; do [ "$kv" = "-" ] || args+=(--set "$kv"); done
  for p in 0 0.1; do
    out=$tmp/$scenario-$agent-$checked-$p
    if ! "$bin" run --scenario "$scenario" --agent "$agent" --seeds "$seeds" "${args[@]}" --set dynamics.slip=$p \
         --out "$out" >/dev/null 2>"$tmp/err"; then
      fail "$scenario $agent ${sets}: run at p = $p: $(cat "$tmp/err")"
      continue
    fi
    got=$(grep -v '^# twofacets-seal ' "$out/$file" | sha256sum | cut -d' ' -f1)
    if [ "$p" = 0 ] && [ "$got" != "$digest" ]; then fail "$scenario $agent $seeds ${sets}: p = 0 differs from 66e3159's $file"; fi
    if [ "$p" != 0 ] && [ "$got" = "$digest" ]; then fail "$scenario $agent $seeds ${sets}: p = 0.1 gives the deterministic $file"; fi
    rm -rf "$out"
  done
  checked=$((checked + 1))
done < "$data/slip/pre-e3.sha256"
[ "$checked" -ge 16 ] || fail "only $checked fingerprints checked"
echo "$script: $checked runs at p = 0 identical to 66e3159's, and different at p = 0.1"
finish
