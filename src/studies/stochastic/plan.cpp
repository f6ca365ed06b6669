#include "studies/stochastic/plan.hpp"

#include <algorithm>
#include <set>

#include "config/spec.hpp"
#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "studies/stochastic/premises.hpp"

namespace twofacets::study {

std::string slipPointId(const GridValue& slip) { return "p" + slip.text; }

std::vector<std::string> slipSets(const GridValue& slip) { return {"dynamics.slip=" + slip.text}; }

StochasticPlan loadStochasticPlan(const std::string& path, const StudyContext& ctx) {
  const toml::value root = parseTomlFile(path, "--plan " + path + ": cannot open file");
  const TomlTable t{root, path, "the stochastic plan"};
  t.allowOnly({"slips", "bootstrap", "power_replicates", "quiet", "alarm", "figure"});
  StochasticPlan plan;
  plan.file = path;
  plan.sha256 = sha256File(path);
  plan.slips = numberAxis(t, "slips", 0.0, 1.0, true, true, "[0, 1]");
  plan.bootstrap = static_cast<std::uint64_t>(t.integer("bootstrap", 100, 1'000'000));
  plan.powerReplicates = static_cast<std::size_t>(t.integer("power_replicates", 1, 1'000'000));
  plan.quiet = epochWindow(t, "quiet");

  const auto pairs = ctx.plan.pairs();
  auto runBy = [&](const std::string& agent) {
    return std::any_of(pairs.begin(), pairs.end(), [&](const PlanPair& p) { return p.agent == agent; });
  };
  auto detects = [&](const std::string& agent) {
    for (const auto& p : pairs)
      if (p.agent == agent) return resolveRun(ctx.specDir, p.scenario, p.agent, {}).agent.detector.enabled;
    return false;
  };
  const auto alarms = t.tables("alarm");
  if (alarms.empty()) t.fail(t.value, "the plan needs at least one [[alarm]] (agent = \"...\", twin = \"...\")");
  std::set<std::string> seen;
  for (const toml::value* a : alarms) {
    const TomlTable at{*a, path, "[[alarm]]"};
    at.allowOnly({"agent", "twin"});
    AlarmPair pair{at.text("agent"), at.text("twin")};
    if (!runBy(pair.agent)) at.fail(at.get("agent"), "agent '" + pair.agent + "' is run by no pair of " + ctx.plan.file);
    if (!runBy(pair.twin)) at.fail(at.get("twin"), "agent '" + pair.twin + "' is run by no pair of " + ctx.plan.file);
    if (!detects(pair.agent)) at.fail(at.get("agent"), "agent '" + pair.agent + "' has no detector (detector.enabled)");
    if (detects(pair.twin)) at.fail(at.get("twin"), "the twin '" + pair.twin + "' has a detector; it must be the agent without one");
    if (!seen.insert(pair.agent).second) at.fail(at.get("agent"), "agent '" + pair.agent + "' is named twice");
    if (const std::string d = twinDifference(ctx, pair.agent, pair.twin); !d.empty())
      at.fail(at.get("twin"), "the twin '" + pair.twin + "' is not '" + pair.agent + "' without its detector (" + d +
                                  "), so agent minus twin would not be the cost of the detector (Y5)");
    plan.alarms.push_back(std::move(pair));
  }

  const TomlTable f{t.get("figure"), path, "[figure]"};
  if (!f.value.is_table()) f.fail(f.value, "figure must be a table: [figure] agents = [...]");
  f.allowOnly({"agents"});
  std::set<std::string> drawn;
  for (const auto& [name, at] : f.texts("agents", false)) {
    const std::string agent = name;  // clang 14 cannot capture a structured binding in a lambda
    if (!runBy(agent)) f.fail(*at, "agent '" + agent + "' is run by no pair of " + ctx.plan.file);
    if (!drawn.insert(agent).second) f.fail(*at, "agent '" + agent + "' is named twice");
    plan.figureAgents.push_back(agent);
  }

  for (const auto& slip : plan.slips) {
    try {
      checkSets(ctx, slipSets(slip));
    } catch (const InputError& e) {
      t.fail(t.get("slips"), "point " + slipPointId(slip) + ": " + e.what());
    }
  }
  // The quiet epochs must end before any scenario's maze changes.
  for (const auto& pair : pairs) {
    const RunConfig c = resolveRun(ctx.specDir, pair.scenario, pair.agent, {});
    const int change = c.scenario.mazeAfter.empty() ? c.scenario.epochs + 1 : c.scenario.changeEpoch;
    if (plan.quiet.last >= change || plan.quiet.last > c.scenario.epochs)
      t.fail(t.get("quiet"), "quiet must end before epoch " + std::to_string(std::min(change, c.scenario.epochs + 1)) +
                                 " of " + pair.scenario + " (its maze changes, or the run ends, there)");
  }
  return plan;
}

}  // namespace twofacets::study
