#!/usr/bin/env bash
# bench/naive-cpu-clock.sh [SRC] [OUT]: builds the shared baseline (default
# /work/shared/bench/naive_loop.cpp) the way /work/shared/bench/run-naive-loop does (g++ -O2
# -std=c++17), with one change: its steady_clock is replaced by the process CPU clock, so that on
# a machine shared with other work it reports steps per CPU second like the benchmarks it is
# compared with. Prints the binary's path; run it as the NAIVE of bench/cli-throughput.sh.
set -eu
src=${1:-/work/shared/bench/naive_loop.cpp}
out=${2:-${TMPDIR:-/tmp}/twofacets-naive-loop-cpu}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
{
  echo '#include <ctime>'
  echo 'static double cpuNow() { timespec ts; clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts); return ts.tv_sec + 1e-9 * ts.tv_nsec; }'
  sed -e 's/std::chrono::steady_clock::now()/cpuNow()/g' \
      -e 's/std::chrono::duration<double>(cpuNow() - t0).count()/cpuNow() - t0/' "$src"
} > "$tmp/naive_loop_cpu.cpp"
grep -q 'cpuNow() - t0;' "$tmp/naive_loop_cpu.cpp" || { echo "naive-cpu-clock.sh: the baseline's clock code changed" >&2; exit 1; }
g++ -O2 -std=c++17 -o "$out" "$tmp/naive_loop_cpu.cpp"
echo "$out"
