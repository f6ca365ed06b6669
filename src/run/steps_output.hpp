#pragma once
// O9 (spec/algorithms.md): steps.csv, what a run under the time-step budget (P5) writes instead
// of epochs.csv: the textbook's figure data, one row per seed and time step.
#include <string>
#include <string_view>

#include "config/spec.hpp"
#include "run/sweep.hpp"

namespace twofacets {

inline constexpr const char* kStepsHeader = "scenario,agent,seed,step,cumulative_reward";

// A run of `seeds` x `budget` rows must give a steps.csv the suite can read back
// (kResultsFileLimit, 16 GiB): a row is at least 10 bytes, so more rows than that allows are
// refused before any is computed, naming the flag.
void requireStepsFit(const SeedRange& seeds, long long budget, const std::string& flag);

// One seed's rows: steps 1..budget, cumulative_reward the goals reached up to and including
// that step (a goal counts at the step that enters it).
std::string stepsCsvLines(const Scenario& scenario, const AgentParams& agent, const SeedResult& result);
// The header and every seed's rows, each seed formatted by the thread that ran it.
std::string runStepsCsv(const Scenario& scenario, const AgentParams& agent, std::uint64_t rootSeed,
                        SeedRange seeds, int threads, const ProgressFn& progress = {});

// The header and the rows of seeds already run (an external agent's, P6).
std::string stepsCsv(const Scenario& scenario, const AgentParams& agent, const std::vector<SeedResult>& results);

// The manifest of such a run: manifestJson's document with steps.csv under "outputs" (O9).
std::string stepsManifestJson(const RunConfig& config, SeedRange seeds, int threads,
                              const std::vector<std::string>& argv, std::string_view sealedSteps);

}  // namespace twofacets
