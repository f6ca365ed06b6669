#include "studies/stochastic/premises.hpp"

#include <map>

#include "config/spec.hpp"

namespace twofacets::study {

std::string twinDifference(const StudyContext& ctx, const std::string& agent, const std::string& twin) {
  std::string scenario;
  for (const auto& p : ctx.plan.pairs())
    if (p.agent == agent && scenario.empty()) scenario = p.scenario;
  if (scenario.empty()) return "";  // the reader refuses an agent no pair runs
  auto keys = [&](const std::string& name) {
    std::map<std::string, std::string> out;
    for (auto& [k, v] : resolveRun(ctx.specDir, scenario, name, {}).agentLayer.settings.resolved())
      if (k.rfind("detector.", 0) != 0) out.emplace(k, v);
    return out;
  };
  const auto a = keys(agent), t = keys(twin);
  for (const auto& [k, v] : a) {
    const auto it = t.find(k);
    const std::string other = it == t.end() ? "(unset)" : it->second;
    if (other != v) return k + ": " + v + " for " + agent + ", " + other + " for " + twin;
  }
  for (const auto& [k, v] : t)
    if (a.count(k) == 0) return k + ": (unset) for " + agent + ", " + v + " for " + twin;
  return "";
}

}  // namespace twofacets::study
