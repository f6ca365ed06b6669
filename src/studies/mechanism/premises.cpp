#include "studies/mechanism/premises.hpp"

#include <algorithm>

#include "config/spec.hpp"
#include "io/number.hpp"

namespace twofacets::study {

std::string floorAgentProblem(const StudyContext& ctx, const std::string& agent, const std::vector<GridValue>& floors) {
  for (const auto& p : ctx.plan.pairs()) {
    if (p.agent != agent) continue;
    const double own = resolveRun(ctx.specDir, p.scenario, agent, {}).agent.temperature.floor;
    if (std::any_of(floors.begin(), floors.end(), [&](const GridValue& f) { return f.value == own; })) return "";
    return "agent '" + agent + "' is defined with the floor " + formatDouble(own) +
           ", which is not on the grid: a baseline defined by its floor keeps it (only gamma applies to it); "
           "the floor axis varies the agents whose own floor is one of its values";
  }
  return "";  // the reader refuses an agent no pair runs
}

}  // namespace twofacets::study
