#pragma once
// reproduce/stochastic.toml (issue 15 item 1; spec/algorithms.md Y5): the slip probabilities,
// the quiet epochs and the detecting agents whose false alarms are counted, as data.
#include <cstdint>
#include <string>
#include <vector>

#include "studies/point.hpp"
#include "studies/plan_fields.hpp"

namespace twofacets::study {

struct AlarmPair {
  std::string agent;  // a detecting agent of the figures plan
  std::string twin;   // the same preset without the detector
};

struct StochasticPlan {
  std::string file, sha256;
  std::vector<GridValue> slips;  // dynamics.slip of every pair, increasing, in [0, 1]
  std::uint64_t bootstrap = 0;
  std::size_t powerReplicates = 0;
  EpochRange quiet;              // Y5: epochs with no change
  std::vector<AlarmPair> alarms;
  std::vector<std::string> figureAgents;
};

// Reads and checks the plan: unknown keys; a slip outside [0, 1] or not increasing; a quiet
// window that reaches the change (or the end) of a scenario; an alarm agent without a detector,
// a twin with one, either not run by the figures plan; figure agents not run; and every slip
// resolves for every pair: InputErrors naming file:line:col.
StochasticPlan loadStochasticPlan(const std::string& path, const StudyContext& ctx);

// The point id of a slip ("p0.05") and its --set overrides.
std::string slipPointId(const GridValue& slip);
std::vector<std::string> slipSets(const GridValue& slip);

}  // namespace twofacets::study
