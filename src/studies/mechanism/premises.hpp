#pragma once
// The premise of the mechanism grid's floor axis (spec/algorithms.md Y4, issue 23): it varies
// the floor of the agents defined with one of its floors (section 3's 0.05); a baseline defined
// by its floor ("inf(T) = 1.5") keeps it, and moving it would make its name and its results
// disagree.
#include <string>
#include <vector>

#include "studies/point.hpp"
#include "studies/plan_fields.hpp"

namespace twofacets::study {

// "" when the preset floor of `agent` (temperature.floor, resolved on the scenario of a pair of
// ctx.plan that runs it) is one of `floors`; else why not.
std::string floorAgentProblem(const StudyContext& ctx, const std::string& agent, const std::vector<GridValue>& floors);

}  // namespace twofacets::study
