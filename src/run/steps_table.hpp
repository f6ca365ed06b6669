#pragma once
// One time-step results file, DIR/<scenario>/<agent>/steps.csv (O9: what `twofacets run` writes
// under the time-step budget, P5; columns in run/steps_output.hpp kStepsHeader), held as one
// dense per-seed, per-step array: the counterpart of claims/epochs_table.hpp.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "run/results_check.hpp"

namespace twofacets {

struct StepTable {
  std::string path, scenario, agent;
  std::string sha256;                // of the file's bytes as read
  std::vector<std::uint64_t> seeds;  // ascending, distinct, exactly the manifest's range
  long long steps = 0;               // the budget: every seed has exactly the steps 1..steps
  // Goals reached up to and including the step. Seed-major: index seedIndex * steps + step - 1.
  std::vector<std::int32_t> cumulative;

  std::size_t index(std::size_t seedIndex, long long step) const {
    return seedIndex * static_cast<std::size_t>(steps) + static_cast<std::size_t>(step - 1);
  }
  // Cumulative reward after `step` (0 for step 0: nothing is reached before the first step).
  std::int32_t at(std::size_t seedIndex, long long step) const { return step == 0 ? 0 : cumulative[index(seedIndex, step)]; }
  // Goals reached in the steps first..last (inclusive), 1 <= first <= last <= steps.
  std::int32_t goals(std::size_t seedIndex, long long first, long long last) const {
    return at(seedIndex, last) - at(seedIndex, first - 1);
  }
};

std::string stepsPath(const std::string& resultsDir, const std::string& scenario, const std::string& agent);

// Reads and checks the file: its seal (O5) and the sealed manifest.json beside it (O6, O9: of
// the same scenario and agent, recording this file's seal, its seeds and its budget), the
// header's columns, every row well formed, scenario and agent columns equal to the expected
// names, rows in the order the writer gives them (seeds ascending, each seed's steps 1..budget
// in order, so that a relabelled or moved row is found even behind a valid seal), exactly the
// manifest's seeds and budget, and cumulative_reward starting at 0 or 1, never decreasing and
// rising by at most 1 a step (one goal at most per step). Throws a one-line InputError
// ("path:line: ..." for a row, "path: ..." or "manifest path: ..." otherwise). Unless `expected`
// is empty, the run must be the one it resolves (O6a, run/results_check.hpp).
StepTable readStepTable(const std::string& path, const std::string& scenario, const std::string& agent,
                        const ExpectedRuns& expected = {});

}  // namespace twofacets
