#include "studies/mechanism/plan.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "run/sweep.hpp"
#include "studies/mechanism/premises.hpp"
#include "studies/plan_fields.hpp"

namespace twofacets::study {

std::string gridPointId(const GridValue& floor, const GridValue& gamma) { return "f" + floor.text + "-g" + gamma.text; }

std::vector<std::string> gridSets(const GridValue& gamma) { return {"learning.gamma=" + gamma.text}; }

std::vector<std::pair<std::string, std::vector<std::string>>> gridAgentSets(const MechanismPlan& plan,
                                                                            const GridValue& floor) {
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  for (const auto& a : plan.floorAgents) out.push_back({a, {"temperature.floor=" + floor.text}});
  return out;
}

claims::ClaimsFile withBootstrap(claims::ClaimsFile file, std::uint64_t bootstrap) {
  file.family.bootstrap = bootstrap;
  return file;
}

MechanismPlan loadMechanismPlan(const std::string& path, const StudyContext& ctx) {
  const toml::value root = parseTomlFile(path, "--plan " + path + ": cannot open file");
  const TomlTable t{root, path, "the mechanism plan"};
  t.allowOnly({"grid", "probe", "claims", "confirm"});
  MechanismPlan plan;
  plan.file = path;
  plan.sha256 = sha256File(path);

  const TomlTable g{t.get("grid"), path, "[grid]"};
  if (!g.value.is_table()) g.fail(g.value, "grid must be a table: [grid] floor = [...], gamma = [...], floor_agents = [...]");
  g.allowOnly({"floor", "gamma", "floor_agents"});
  plan.floors = numberAxis(g, "floor", 0.0, 9.0, false, true, "(0, 9] (above 0; at most T0 = 9)");
  plan.gammas = numberAxis(g, "gamma", 0.0, 1.0, false, false, "(0, 1)");
  std::set<std::string> seen;
  const auto pairs = ctx.plan.pairs();
  for (const auto& [name, at] : g.texts("floor_agents", false)) {
    const std::string agent = name;  // clang 14 cannot capture a structured binding in a lambda
    if (!seen.insert(agent).second) g.fail(*at, "agent '" + agent + "' is named twice");
    if (std::none_of(pairs.begin(), pairs.end(), [&](const PlanPair& p) { return p.agent == agent; }))
      g.fail(*at, "agent '" + agent + "' is run by no pair of " + ctx.plan.file);
    if (const std::string why = floorAgentProblem(ctx, agent, plan.floors); !why.empty()) g.fail(*at, why);
    plan.floorAgents.push_back(agent);
  }

  const TomlTable p{t.get("probe"), path, "[probe]"};
  if (!p.value.is_table()) p.fail(p.value, "probe must be a table: [probe] pre = \"A-B\", post = \"A-B\"");
  p.allowOnly({"pre", "post", "seeds"});
  plan.pre = epochWindow(p, "pre");
  plan.post = epochWindow(p, "post");
  plan.probeSeeds = static_cast<std::uint64_t>(p.integer("seeds", 1, static_cast<std::int64_t>(kMaxSeeds)));

  const TomlTable c{t.get("claims"), path, "[claims]"};
  if (!c.value.is_table()) c.fail(c.value, "claims must be a table: [claims] bootstrap = N, power_replicates = N");
  c.allowOnly({"bootstrap", "power_replicates"});
  plan.bootstrap = static_cast<std::uint64_t>(c.integer("bootstrap", 100, 1'000'000));
  plan.powerReplicates = static_cast<std::size_t>(c.integer("power_replicates", 1, 1'000'000));

  const TomlTable f{t.get("confirm"), path, "[confirm]"};
  if (!f.value.is_table()) f.fail(f.value, "confirm must be a table: [confirm] seeds = \"A-B\", test_seeds = \"A-B\"");
  f.allowOnly({"seeds", "test_seeds"});
  plan.confirmSeeds = f.seedRange("seeds");
  plan.confirmTestSeeds = f.seedRange("test_seeds");
  plan.confirmWhere = tomlWhere(f.value, path);
  if (plan.confirmSeeds.first <= plan.confirmTestSeeds.last && plan.confirmTestSeeds.first <= plan.confirmSeeds.last)
    f.fail(f.get("test_seeds"), "test_seeds overlaps seeds; keep them apart so neither reuses the other's streams");

  // Every point resolves for every pair (a floor above an agent's T0, a maze that fails), and
  // the windows fit every scenario.
  for (const auto& gamma : plan.gammas)
    for (const auto& floor : plan.floors) {
      try {
        checkSets(ctx, gridSets(gamma), gridAgentSets(plan, floor));
      } catch (const InputError& e) {
        g.fail(g.get("floor"), "point " + gridPointId(floor, gamma) + ": " + e.what());
      }
    }
  for (const auto& pair : pairs) {
    const RunConfig config = resolveRun(ctx.specDir, pair.scenario, pair.agent, {});
    for (const auto& [key, w] : {std::pair{"pre", plan.pre}, std::pair{"post", plan.post}})
      if (w.last > config.scenario.epochs)
        p.fail(p.get(key), std::string(key) + " ends after epoch " + std::to_string(config.scenario.epochs) + " of " +
                               pair.scenario);
  }
  return plan;
}

}  // namespace twofacets::study
