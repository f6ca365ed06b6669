#!/usr/bin/env bash
# bench/textbook-speed.sh [BENCH] [REPS]: environment steps per CPU second of the textbook's
# learners on the blocking maze (twofacets_bench's textbook/blocking/*, runSeed over seeds 0-99,
# 3,000 time steps each), REPS repetitions (default 5), the median of each. Two ratios:
# - to the shared naive loop (naive/q, the in-bench copy of /work/shared/bench/naive_loop.cpp),
#   MEASURED in the same run, so that the figure carries over to another machine or load;
# - to the public Python reproduction's figures, QUOTED from bench/data/python-reference.csv
#   (not measured here: that code is not run), where the file has one.
# Prints a Markdown table (docs/performance.md, "The textbook's learners").
set -eu
bench=${1:-build-perf/twofacets_bench}
reps=${2:-5}
here=$(cd "$(dirname "$0")" && pwd)
quoted=$here/data/python-reference.csv
[ -x "$bench" ] || { echo "textbook-speed.sh: $bench: not an executable (build the twofacets_bench target)" >&2; exit 2; }
[ -f "$quoted" ] || { echo "textbook-speed.sh: $quoted: missing" >&2; exit 2; }
csv=$("$bench" --benchmark_filter='^(textbook/|naive/q$)' --benchmark_format=csv --benchmark_repetitions="$reps" \
  --benchmark_report_aggregates_only=true 2>/dev/null)
echo "$csv" | awk -F, -v quoted="$quoted" -v reps="$reps" '
  BEGIN {
    while ((getline line < quoted) > 0) {
      if (line ~ /^#/ || line ~ /^benchmark,/) continue
      split(line, f, ","); py[f[1]] = f[2]; what[f[1]] = f[3]
    }
  }
  $1 ~ /_(median|cv)"?$/ {
    name = $1; gsub(/"/, "", name)
    stat = name; sub(/.*_/, "", stat); sub(/_(median|cv)$/, "", name); sub(/\/min_time:.*/, "", name)
    # items_per_second is column 7; for the cv row it is a fraction
    if (stat == "median") { rate[name] = $7; if (!(name in seen)) { order[++n] = name; seen[name] = 1 } }
    else cv[name] = $7
  }
  END {
    if (!("naive/q" in rate)) { print "textbook-speed.sh: no naive/q in the run" > "/dev/stderr"; exit 1 }
    base = rate["naive/q"]
    printf "| benchmark | steps/s (median of %d, CPU) | cv | / naive/q, measured in this run (%.1f M/s) | Python, QUOTED (steps/s) | / Python (quoted) |\n", reps, base / 1e6
    print "|---|---|---|---|---|---|"
    for (i = 1; i <= n; i++) {
      b = order[i]; if (b == "naive/q") continue
      r = rate[b]
      q = (b in py) ? sprintf("%d (%s)", py[b], what[b]) : "-"
      x = (b in py) ? sprintf("%.0fx", r / py[b]) : "-"
      printf "| %s | %.3g M | %.1f %% | %.4f | %s | %s |\n", b, r / 1e6, 100 * cv[b], r / base, q, x
    }
    for (b in py) if (!(b in rate)) { print "textbook-speed.sh: " b " (quoted) was not measured" > "/dev/stderr"; exit 1 }
  }'
