#pragma once
// A claim's per-seed summary: the one number per seed (the run is the unit) that the claim's
// test and effect are computed on.
#include <vector>

#include "claims/claim.hpp"
#include "claims/epochs_table.hpp"
#include "run/steps_table.hpp"

namespace twofacets::claims {

// One value per seed, in table.seeds order:
//   mean:             the mean of the metric over the window's epochs;
//   change:           mean over window 2 minus mean over window 1;
//   adaptation_epoch: the first epoch e of the window such that the epochs e .. e+run_length-1
//                     all lie in the window and all have steps <= tolerance * optimal_steps;
//                     window end + 1 if there is none (the seed never adapted).
// A window beyond the table's epochs is an InputError naming the claim and the file.
std::vector<double> perSeedSummaries(const EpochTable& table, const Claim& claim);

// The same for a claim on time steps (metric goals, steps.csv), windows in time steps:
//   total:  the goals reached in the window (cumulative at its last step minus cumulative
//           before its first);
//   mean:   that count over the window's length (goals per time step);
//   change: mean over window 2 minus mean over window 1.
// A window beyond the budget, or a claim on epochs, is an InputError naming the claim and file.
std::vector<double> perSeedSummaries(const StepTable& table, const Claim& claim);

double windowMean(const EpochTable& table, Metric metric, std::size_t seedIndex, EpochWindow w);
double adaptationEpoch(const EpochTable& table, std::size_t seedIndex, EpochWindow w, double limit, int runLength);

}  // namespace twofacets::claims
