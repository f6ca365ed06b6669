#include "run/plan.hpp"

#include <algorithm>
#include <set>

#include <toml.hpp>

#include "config/spec.hpp"
#include "io/toml_file.hpp"
#include "io/toml_table.hpp"
#include "core/error.hpp"

namespace twofacets {
namespace {

std::string where(const toml::value& v, const std::string& file) { return tomlWhere(v, file); }

// An unknown name is reported where the plan wrote it, with the names the spec knows.
void requireKnown(const std::string& name, const toml::value& at, const std::string& file,
                  const std::string& folder, const char* what) {
  const auto known = knownNames(folder);
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  std::string list;
  for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
  throw InputError(where(at, file) + ": unknown " + what + " '" + name + "' (known: " + list + ")");
}

PlanFigure readFigure(const toml::value& v, const std::string& file, const std::string& specDir) {
  if (!v.is_table()) throw InputError(where(v, file) + ": each figure must be a table [[figure]]");
  const TomlTable t{v, file, "[[figure]]"};
  t.allowOnly({"id", "caption", "section", "scenario", "agents", "metrics", "panels"});
  PlanFigure f;
  f.id = t.text("id");
  if (f.id.empty()) throw InputError(where(t.get("id"), file) + ": key 'id' must not be empty");
  f.caption = t.text("caption");
  f.section = t.text("section");
  f.scenario = t.text("scenario");
  requireKnown(f.scenario, t.get("scenario"), file, specDir + "/scenarios", "scenario");
  // P5: a time-step budget writes steps.csv, not the epochs.csv a figure plan's sweep and
  // curves read; the textbook's plan (reproduce/textbook.toml) runs those scenarios.
  if (scenarioFromSettings(f.scenario, loadScenarioSettings(specDir, f.scenario, "scenario").settings).timeBudget())
    throw InputError(where(t.get("scenario"), file) + ": scenario '" + f.scenario +
                     "' counts time steps (budget.steps > 0, spec/algorithms.md P5) and writes steps.csv; a figure "
                     "plan draws epochs.csv (run it with `twofacets run`, as reproduce/textbook.toml does)");
  for (const auto& [name, at] : t.texts("agents", false)) {
    requireKnown(name, *at, file, specDir + "/agents", "agent preset");
    if (std::find(f.agents.begin(), f.agents.end(), name) != f.agents.end())
      throw InputError(where(*at, file) + ": agent preset '" + name + "' is listed twice");
    f.agents.push_back(name);
  }
  const auto& metrics = plottableMetrics();
  for (const auto& [name, at] : t.texts("metrics", false)) {
    if (std::find(metrics.begin(), metrics.end(), name) == metrics.end()) {
      std::string list;
      for (const auto& n : metrics) list += (list.empty() ? "" : ", ") + n;
      throw InputError(where(*at, file) + ": unknown metric '" + name + "' (known: " + list + ")");
    }
    f.metrics.push_back(name);
  }
  if (t.has("panels")) {
    // A panel's caption may be empty (a figure of one panel has none).
    const auto& panels = t.get("panels");
    if (!panels.is_array() || panels.as_array().empty()) t.fail(panels, "key 'panels' must be a non-empty array of strings");
    for (const auto& p : panels.as_array()) {
      if (!p.is_string()) t.fail(p, "key 'panels' must hold strings");
      f.panels.push_back(p.as_string().str);
    }
    if (f.panels.size() != f.metrics.size())
      throw InputError(where(t.get("panels"), file) + ": 'panels' must have one caption per metric (" +
                       std::to_string(f.metrics.size()) + ")");
  } else {
    f.panels.assign(f.metrics.size(), "");
  }
  return f;
}

}  // namespace

const std::vector<std::string>& plottableMetrics() {
  static const std::vector<std::string> metrics{"steps",      "reached_goal", "estimation_error",
                                                "detections", "temperature",  "learning_rate"};
  return metrics;
}

std::vector<PlanPair> Plan::pairs() const {
  std::vector<PlanPair> out;
  for (const auto& f : figures)
    for (const auto& a : f.agents) {
      const bool seen = std::any_of(out.begin(), out.end(),
                                    [&](const PlanPair& p) { return p.scenario == f.scenario && p.agent == a; });
      if (!seen) out.push_back({f.scenario, a, "figure " + f.id});
    }
  return out;
}

SeedRange planSeeds(const Plan& plan, const std::string& arg, const std::string& flag) {
  if (arg.empty()) return plan.seeds;
  if (arg == "test") return plan.testSeeds;
  return parseSeedRange(arg, flag);
}

Plan loadPlan(const std::string& path, const std::string& specDir) {
  const toml::value root = parseTomlFile(path, "--plan " + path + ": cannot open file");
  const TomlTable t{root, path, "the plan"};
  t.allowOnly({"chunk_seeds", "seeds", "test_seeds", "figure"});
  Plan plan;
  plan.file = path;
  const auto& chunk = t.get("chunk_seeds");
  if (!chunk.is_integer() || chunk.as_integer() < 1 || static_cast<std::uint64_t>(chunk.as_integer()) > kMaxSeeds)
    throw InputError(where(chunk, path) + ": chunk_seeds must be a whole number from 1 to " + std::to_string(kMaxSeeds));
  plan.chunkSeeds = static_cast<std::uint64_t>(chunk.as_integer());
  plan.seeds = t.seedRange("seeds");
  plan.testSeeds = t.seedRange("test_seeds");
  const auto& figs = t.get("figure");
  if (!figs.is_array() || figs.as_array().empty())
    throw InputError(where(figs, path) + ": the plan needs at least one [[figure]]");
  std::set<std::string> ids;
  for (const auto& f : figs.as_array()) {
    plan.figures.push_back(readFigure(f, path, specDir));
    if (!ids.insert(plan.figures.back().id).second)
      throw InputError(where(f.as_table().at("id"), path) + ": figure id '" + plan.figures.back().id +
                       "' is used twice");
  }
  return plan;
}

}  // namespace twofacets
