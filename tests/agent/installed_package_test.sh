#!/usr/bin/env bash
# Issue 24 item 5: twofacets as an installed CMake package. `cmake --install` of this build into a
# scratch prefix; an outside project (examples/agents/cpp) configured against it with
# find_package(twofacets) and built; the agent it makes plays S1 through the installed
# command line, and the rows are read back (verify).
# Usage: installed_package_test.sh TWOFACETS SPEC_DIR SOURCE_DIR BUILD_DIR PYTHON3 (TWOFACETS: this
# build's command line, which the installed one must be)
source "$(dirname "$0")/../cli/cli_script_lib.sh"
src=${3:?usage: installed_package_test.sh TWOFACETS SPEC_DIR SOURCE_DIR BUILD_DIR PYTHON3}
build=${4:?usage: installed_package_test.sh TWOFACETS SPEC_DIR SOURCE_DIR BUILD_DIR PYTHON3}
python=${5:?usage: installed_package_test.sh TWOFACETS SPEC_DIR SOURCE_DIR BUILD_DIR PYTHON3}
prefix=$tmp/prefix

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log" >&2; fail "cmake --install"; }
for f in bin/twofacets lib/libtwofacets_core.a lib/cmake/twofacets/twofacetsConfig.cmake \
         lib/cmake/twofacets/twofacetsTargets.cmake include/twofacets/agent/endpoint.hpp \
         include/twofacets/core/rng.hpp include/twofacets/twofacets/version_info.hpp; do
  [ -e "$prefix/$f" ] || fail "the package lacks $f"
done
# Nothing of the build or source tree in the exported targets: the package stands on its own.
if grep -n "$build\|$src/src" "$prefix"/lib/cmake/twofacets/*.cmake >&2; then fail "the package names the build or source tree"; fi

# The outside project, with no path into this tree but the prefix.
cmake -S "$src/examples/agents/cpp" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log" >&2; fail "configuring the consumer"; }
cmake --build "$tmp/consumer" -j2 >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log" >&2; fail "building the consumer"; }
agent=$tmp/consumer/boltzmann_q_agent
[ -x "$agent" ] || { fail "no agent was built"; finish; }
[ "$("$prefix/bin/twofacets" --version)" = "$("$bin" --version)" ] || fail "the installed twofacets is not this build's"

out=$tmp/run
"$prefix/bin/twofacets" run --scenario S1 --agent-cmd "$agent" --seeds 0-3 --threads 2 \
  --set epoch.count=10 --set maze.change_epoch=6 --set epoch.cap=1000 --out "$out" \
  2>"$tmp/run.err" || fail "the installed twofacets with the consumer's agent: $(cat "$tmp/run.err")"
"$prefix/bin/twofacets" verify "$out" >/dev/null || fail "verify refused the agent's results"
rows=$(grep -vc '^#' "$out/epochs.csv")
[ "$rows" -eq $((1 + 4 * 10)) ] || fail "epochs.csv has $rows lines, expected the header and 40 rows"
# The agent reports its values (every estimation_error is there), its temperature and rate, not
# detections (that column is empty); each seed ends at T's floor.
grep -v '^#' "$out/epochs.csv" | awk -F, 'NR > 1 && ($8 == "" || $9 != "" || $11 != "1") { bad = 1 } END { exit bad }' ||
  fail "the C++ agent's rows lack values or hold detections"
[ "$(grep -Ec '^S1,boltzmann_q_agent,[0-3],10,M2,[0-9]+,[01],[0-9.e+-]+,,0.05,1$' "$out/epochs.csv")" -eq 4 ] ||
  fail "the last rows are not at T = 0.05 on M2: $(grep ',boltzmann_q_agent,[0-3],10,' "$out/epochs.csv")"
"$python" -c 'import json,sys; m=json.load(open(sys.argv[1])); x=m["external_agent"]; assert x["identity"]=="<agent-file>" and x["file"]==sys.argv[2], x' \
  "$out/manifest.json" "$agent" 2>&1 || fail "the manifest's external_agent"

finish
