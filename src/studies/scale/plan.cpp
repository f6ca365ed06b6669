#include "studies/scale/plan.hpp"

#include <algorithm>

#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "maze/generate.hpp"
#include "run/output.hpp"
#include "studies/plan_fields.hpp"

namespace twofacets::study {
namespace {

// round(x * side^power / reference^power), halves up; every value fits: 63^2 * 5000 < 2^63.
std::int64_t scaled(std::int64_t x, std::int64_t side, std::int64_t reference, int power) {
  std::int64_t num = x, den = 1;
  for (int i = 0; i < power; ++i) {
    num *= side;
    den *= reference;
  }
  return (2 * num + den) / (2 * den);
}

ScaleSize readSize(const TomlTable& t) {
  t.allowOnly({"side", "mazes", "seeds", "test_mazes", "test_seeds"});
  ScaleSize s;
  s.side = static_cast<int>(t.integer("side", kMinFrameSide, kMaxFrameSide));
  (void)squareFrame(s.side, tomlWhere(t.get("side"), t.file));  // G4: odd sides only
  s.mazes = static_cast<std::uint64_t>(t.integer("mazes", 1, 1000));
  s.testMazes = static_cast<std::uint64_t>(t.integer("test_mazes", 1, 1000));
  s.seeds = t.seedRange("seeds");
  s.testSeeds = t.seedRange("test_seeds");
  return s;
}

ScaleClaim readClaim(const TomlTable& t, const Plan& figures, const std::vector<ScaleSize>& sizes,
                     const std::vector<std::pair<std::string, std::string>>& afterStems) {
  t.allowOnly({"id", "scenario", "agents", "measure", "direction", "test", "sides", "statement", "reason"});
  ScaleClaim c;
  c.where = tomlWhere(t.value, t.file);
  c.id = t.text("id");
  if (!isFileNameSafe(c.id)) t.fail(t.get("id"), "claim id '" + c.id + "' must be letters, digits, '.', '_' or '-'");
  c.statement = t.text("statement");
  c.reason = t.text("reason");
  c.scenario = t.text("scenario");
  for (const auto& [agent, at] : t.texts("agents", false)) {
    bool runs = false;
    for (const auto& p : figures.pairs()) runs = runs || (p.scenario == c.scenario && p.agent == agent);
    if (!runs) t.fail(*at, "(" + c.scenario + ", " + agent + ") is not a pair of " + figures.file);
    c.agents.push_back(agent);
  }
  if (c.agents.size() != 2) t.fail(t.get("agents"), "a claim compares exactly two agents");
  if (c.agents[0] == c.agents[1])
    t.fail(t.get("agents"), "a claim compares two different agents ('" + c.agents[0] + "' with itself is no comparison)");
  const std::string measure = t.text("measure");
  if (measure == "readapt_epochs") c.measure = ScaleMeasure::readaptEpochs;
  else if (measure == "shortcut_epochs") c.measure = ScaleMeasure::shortcutEpochs;
  else t.fail(t.get("measure"), "measure must be readapt_epochs or shortcut_epochs, not '" + measure + "'");
  std::string after;
  for (const auto& [scenario, stem] : afterStems)
    if (scenario == c.scenario) after = stem;
  const char* wanted = c.measure == ScaleMeasure::readaptEpochs ? "M2" : "M3";
  if (after != wanted)
    t.fail(t.get("measure"), measure + " is measured on the scenario that changes to " + wanted + "; " + c.scenario +
                                 (after.empty() ? " is not a scenario of the plan" : " changes to " + after));
  const std::string direction = t.text("direction");
  if (direction != "less" && direction != "greater") t.fail(t.get("direction"), "direction must be less or greater");
  c.direction = direction == "less" ? claims::Direction::less : claims::Direction::greater;
  // Issue 21 item 9: the unit is the maze (the maze decides the outcome, so its seeds are not
  // independent replicates); the two agents ran on the same triples, so the mazes are pairs.
  const std::string test = t.text("test");
  if (test != "paired_t")
    t.fail(t.get("test"), "test must be paired_t (the per-maze restricted means of the two agents, paired by maze), not '" +
                              test + "'");
  c.test = claims::Test::pairedT;
  const auto& sides = t.get("sides");
  if (!sides.is_array() || sides.as_array().empty()) t.fail(sides, "key 'sides' must be a non-empty array of sides");
  for (const auto& v : sides.as_array()) {
    const bool known = v.is_integer() && std::any_of(sizes.begin(), sizes.end(), [&](const ScaleSize& s) {
                         return s.side == v.as_integer();
                       });
    if (!known) t.fail(v, "each side must be the side of a [[size]]");
    const int side = static_cast<int>(v.as_integer());
    if (std::find(c.sides.begin(), c.sides.end(), side) != c.sides.end()) t.fail(v, "side listed twice");
    c.sides.push_back(side);
  }
  return c;
}

// A claim compares the two agents over a side's mazes (the unit): it needs at least two mazes,
// under the plan's set and under its test set, checked here so that a plan that cannot be
// judged is refused before any point is computed.
void requireRunsForClaim(const ScaleClaim& c, const std::vector<ScaleSize>& sizes,
                         const std::vector<const toml::value*>& sizeTables, const std::string& path) {
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const ScaleSize& s = sizes[i];
    if (std::find(c.sides.begin(), c.sides.end(), s.side) == c.sides.end()) continue;
    const TomlTable st{*sizeTables.at(i), path, "[[size]]"};
    const std::pair<const char*, std::uint64_t> sets[] = {{"mazes", s.mazes}, {"test_mazes", s.testMazes}};
    for (const auto& [key, mazes] : sets)
      if (mazes < 2)
        st.fail(st.get(key), "side " + std::to_string(s.side) + " gives claim " + c.id + " one maze under " + key +
                                 "; its unit is the maze, and a paired comparison needs at least 2");
  }
}

}  // namespace

ScaledProtocol scaledProtocol(const ScaleScaling& s, int side) {
  ScaledProtocol p;
  p.cap = scaled(s.cap, side, s.referenceSide, s.capPower);
  p.epochs = scaled(s.epochs, side, s.referenceSide, s.epochsPower);
  p.changeEpoch = scaled(s.changeAfter, side, s.referenceSide, s.epochsPower) + 1;
  return p;
}

const char* scaleMeasureName(ScaleMeasure m) {
  return m == ScaleMeasure::readaptEpochs ? "readapt_epochs" : "shortcut_epochs";
}

std::int64_t finalWindowFirst(const ScaleMeasures& m, std::int64_t epochs) {
  const std::int64_t length = std::max<std::int64_t>(1, epochs * m.finalPercent / 100);
  return epochs - length + 1;
}

ScalePlan loadScalePlan(const std::string& path, const Plan& figures,
                        const std::vector<std::pair<std::string, std::string>>& afterStems) {
  ScalePlan plan;
  plan.file = path;
  const toml::value root = parseTomlFile(path, path + ": cannot open the scale plan");
  const TomlTable t{root, path, "the scale plan"};
  t.allowOnly({"generator_seed", "scaling", "measures", "size", "claim"});
  plan.sha256 = sha256File(path);
  plan.generatorSeed = static_cast<std::uint64_t>(t.integer("generator_seed", 0, INT64_MAX));

  const TomlTable scaling{t.get("scaling"), path, "[scaling]"};
  if (!scaling.value.is_table()) t.fail(scaling.value, "[scaling] must be a table");
  scaling.allowOnly({"reference_side", "cap", "cap_power", "epochs", "epochs_power", "change_after"});
  plan.scaling.referenceSide = scaling.integer("reference_side", 1, kMaxFrameSide);
  plan.scaling.cap = scaling.integer("cap", 1, 1'000'000);
  plan.scaling.capPower = static_cast<int>(scaling.integer("cap_power", 0, 2));
  plan.scaling.epochs = scaling.integer("epochs", 2, 10'000);
  plan.scaling.epochsPower = static_cast<int>(scaling.integer("epochs_power", 0, 2));
  plan.scaling.changeAfter = scaling.integer("change_after", 1, plan.scaling.epochs - 1);

  const TomlTable measures{t.get("measures"), path, "[measures]"};
  if (!measures.value.is_table()) t.fail(measures.value, "[measures] must be a table");
  measures.allowOnly({"tolerance", "run_length", "final_epochs_percent"});
  plan.measures.tolerance = measures.number("tolerance", 1.0, 100.0);
  plan.measures.runLength = static_cast<int>(measures.integer("run_length", 1, 100));
  plan.measures.finalPercent = static_cast<int>(measures.integer("final_epochs_percent", 1, 100));

  for (const toml::value* v : t.tables("size")) {
    const TomlTable st{*v, path, "[[size]]"};
    ScaleSize s = readSize(st);
    for (const auto& other : plan.sizes)
      if (other.side == s.side) st.fail(st.get("side"), "side " + std::to_string(s.side) + " listed twice");
    plan.sizes.push_back(s);
  }
  if (plan.sizes.empty()) t.fail(root, "the scale plan needs at least one [[size]]");
  for (const auto& s : plan.sizes) {
    const ScaledProtocol p = scaledProtocol(plan.scaling, s.side);
    if (p.cap > 100'000'000 || p.epochs > 1'000'000 || p.changeEpoch > p.epochs)
      t.fail(t.get("scaling"), "side " + std::to_string(s.side) + " scales the protocol out of range (cap " +
                                   std::to_string(p.cap) + ", epochs " + std::to_string(p.epochs) + ", change epoch " +
                                   std::to_string(p.changeEpoch) + ")");
  }
  for (const toml::value* v : t.tables("claim")) {
    const TomlTable ct{*v, path, "[[claim]]"};
    ScaleClaim c = readClaim(ct, figures, plan.sizes, afterStems);
    for (const auto& other : plan.claims)
      if (other.id == c.id) ct.fail(ct.get("id"), "claim " + c.id + " listed twice");
    requireRunsForClaim(c, plan.sizes, t.tables("size"), path);
    plan.claims.push_back(std::move(c));
  }
  return plan;
}

}  // namespace twofacets::study
