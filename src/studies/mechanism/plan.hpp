#pragma once
// reproduce/mechanism.toml (issue 13 item 3; spec/algorithms.md Y4): the mechanism study's grid
// over the temperature floor and gamma, as data.
#include <cstdint>
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "studies/point.hpp"
#include "studies/plan_fields.hpp"

namespace twofacets::study {

struct MechanismPlan {
  std::string file, sha256;
  std::vector<GridValue> floors;  // temperature.floor of floorAgents, increasing
  std::vector<GridValue> gammas;  // learning.gamma of every agent, increasing
  std::vector<std::string> floorAgents;  // the agents whose floor the grid varies
  EpochRange pre, post;                  // the probe's windows: before and after the change
  std::uint64_t probeSeeds = 0;          // the probe runs on the first probeSeeds of the range
  std::uint64_t bootstrap = 0;           // the claims' bootstrap replicates at every point
  std::size_t powerReplicates = 0;       // and their power replicates (not shown by the study)
  SeedRange confirmSeeds, confirmTestSeeds;
  std::string confirmWhere;  // file:line:col of [confirm]
};

// Reads and checks the plan: unknown keys; a floor outside (0, 9] or a gamma outside (0, 1);
// values not strictly increasing; a floor agent the figures plan does not run, or named twice;
// windows outside 1..epoch.count of a scenario; replicates out of range; overlapping confirm
// ranges; and every (floor, gamma) is resolved for every pair: InputErrors naming file:line:col.
MechanismPlan loadMechanismPlan(const std::string& path, const StudyContext& ctx);

// The point id of (floor, gamma): "f<floor>-g<gamma>" with the values' texts.
std::string gridPointId(const GridValue& floor, const GridValue& gamma);

// The --set overrides of a point: gamma for every pair, the floor for the floor agents.
std::vector<std::string> gridSets(const GridValue& gamma);
std::vector<std::pair<std::string, std::vector<std::string>>> gridAgentSets(const MechanismPlan& plan,
                                                                            const GridValue& floor);

// The claims file of every point: the family's bootstrap replaced by the plan's.
claims::ClaimsFile withBootstrap(claims::ClaimsFile file, std::uint64_t bootstrap);

}  // namespace twofacets::study
