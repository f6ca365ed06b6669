#include "studies/textbook/plan.hpp"

#include <algorithm>
#include <set>

#include "config/spec.hpp"
#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "io/toml_table.hpp"

namespace twofacets::textbook {
namespace {


bool isPictureName(const std::string& s) {
  if (s.empty() || s.size() > 40) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-';
  });
}

// Names from `key`, each one of `known` and none twice.
std::vector<std::string> names(const TomlTable& t, const std::string& key, const std::vector<std::string>& known,
                               const std::string& what, const std::string& where) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& [name, at] : t.texts(key, false)) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      t.fail(*at, "unknown " + what + " '" + name + "' (" + where + ": " + list + ")");
    }
    if (!seen.insert(name).second) t.fail(*at, what + " '" + name + "' is named twice");
    out.push_back(name);
  }
  return out;
}

}  // namespace

const TextbookScenario& TextbookPlan::scenario(const std::string& name) const {
  for (const auto& s : scenarios)
    if (s.name == name) return s;
  throw InputError(file + ": no scenario '" + name + "' in the plan");
}

std::vector<std::pair<std::string, std::string>> textbookPairs(const TextbookPlan& plan) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& s : plan.scenarios)
    for (const auto& a : plan.agents) out.emplace_back(s.name, a);
  return out;
}

TextbookPlan loadTextbookPlan(const std::string& path, const std::string& specDir) {
  const toml::value root = parseTomlFile(path, "--plan " + path + ": cannot open file");
  const TomlTable t{root, path, "the textbook plan"};
  t.allowOnly({"seeds", "test_seeds", "every", "scenarios", "agents", "figure"});
  TextbookPlan plan;
  plan.file = path;
  plan.sha256 = sha256File(path, kSpecFileLimit);
  plan.seeds = t.seedRange("seeds");
  plan.testSeeds = t.seedRange("test_seeds");
  // Two seeds at least: the bands are t intervals over seeds.
  if (plan.seeds.count() < 2) t.fail(t.get("seeds"), "seeds must hold at least 2 seeds (the bands are over seeds)");
  if (plan.testSeeds.count() < 2) t.fail(t.get("test_seeds"), "test_seeds must hold at least 2 seeds (the bands are over seeds)");
  plan.every = t.integer("every", 1, 1'000'000);

  const auto scenarioNames = names(t, "scenarios", knownNames(specDir + "/scenarios"), "scenario", "spec/scenarios holds");
  plan.agents = names(t, "agents", knownNames(specDir + "/agents"), "agent", "spec/agents holds");
  const auto scenarioValues = t.texts("scenarios", false);
  for (std::size_t i = 0; i < scenarioNames.size(); ++i) {
    const toml::value& at = *scenarioValues[i].second;
    TextbookScenario s{scenarioNames[i], 0, 0};
    try {
      // Every pair resolves (a preset's key the scenario overlays wrongly fails here, not in make).
      for (const auto& agent : plan.agents) {
        const RunConfig config = resolveRun(specDir, s.name, agent, {});
        s.budget = config.scenario.budgetSteps;
        s.changeAfter = config.scenario.mazeAfter.empty() ? 0 : config.scenario.changeAfterSteps;
      }
    } catch (const InputError& e) {
      t.fail(at, "scenario '" + s.name + "': " + e.what());
    }
    if (s.budget <= 0)
      t.fail(at, "scenario '" + s.name + "' has no time-step budget (budget.steps = 0: the paper's epoch protocol, "
                 "which writes epochs.csv, not steps.csv)");
    if (s.budget % plan.every != 0 || s.changeAfter % plan.every != 0)
      t.fail(t.get("every"), "every = " + std::to_string(plan.every) + " must divide the budget (" + std::to_string(s.budget) +
                                 ") and the change step (" + std::to_string(s.changeAfter) + ") of scenario '" + s.name + "'");
    plan.scenarios.push_back(s);
  }

  std::set<std::string> figureNames;
  const auto figures = t.tables("figure");
  if (figures.empty()) t.fail(root, "the textbook plan has no [[figure]]");
  for (const toml::value* fv : figures) {
    const TomlTable f{*fv, path, "[[figure]]"};
    f.allowOnly({"name", "id", "source", "caption", "scenario", "panel"});
    TextbookFigure fig;
    fig.name = f.text("name");
    if (!isPictureName(fig.name)) f.fail(f.get("name"), "name '" + fig.name + "' must be 1-40 letters, digits or '-'");
    if (!figureNames.insert(fig.name).second) f.fail(f.get("name"), "figure name '" + fig.name + "' is used twice");
    fig.id = f.text("id");
    fig.source = f.text("source");
    fig.caption = f.text("caption");
    fig.scenario = f.text("scenario");
    if (std::find(scenarioNames.begin(), scenarioNames.end(), fig.scenario) == scenarioNames.end())
      f.fail(f.get("scenario"), "scenario '" + fig.scenario + "' is not one of the plan's scenarios");
    const auto panels = f.tables("panel");
    if (panels.empty()) f.fail(*fv, "figure '" + fig.name + "' has no [[figure.panel]]");
    if (panels.size() > 26) f.fail(*fv, "figure '" + fig.name + "' has more than 26 panels");
    for (const toml::value* pv : panels) {
      const TomlTable p{*pv, path, "[[figure.panel]]"};
      p.allowOnly({"title", "agents"});
      TextbookPanel panel{p.text("title"), names(p, "agents", plan.agents, "agent", "the plan runs")};
      // report/style.gp has four line styles: a panel draws at most four agents.
      if (panel.agents.size() > 4) p.fail(p.get("agents"), "a panel draws at most 4 agents (report/style.gp's line styles)");
      fig.panels.push_back(std::move(panel));
    }
    plan.figures.push_back(std::move(fig));
  }
  return plan;
}

}  // namespace twofacets::textbook
