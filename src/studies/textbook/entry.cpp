// twofacets textbook: the report's redrawing of Sutton & Barto's Figures 8.4 and 8.5 (issue 14
// item 4) from reproduce/textbook.toml, in the three steps Makefile.paper runs: `plan` (the
// plan's pairs for the make rules, and the panels' scripts), `run` (the curves from the pairs'
// steps.csv, which `twofacets run` makes), `tex` (the report's section).
#include <map>

#include "run/steps_table.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "studies/entry.hpp"
#include "studies/textbook/curves.hpp"
#include "studies/textbook/plan.hpp"
#include "studies/textbook/tex.hpp"
#include "tex/figures.hpp"

namespace twofacets::study {
namespace {

// The SHA-256 of each agent's steps.csv of `scenario`, in the plan's order: what the curves of
// the scenario are sealed with (textbook::curvesInputs).
std::vector<std::string> stepsHashes(const textbook::TextbookPlan& plan, const std::string& results,
                                     const std::string& scenario) {
  std::vector<std::string> out;
  for (const auto& agent : plan.agents) out.push_back(sha256File(twofacets::stepsPath(results, scenario, agent)));
  return out;
}

class Textbook final : public Study {
 public:
  std::string_view name() const override { return "textbook"; }
  std::string_view summary() const override {
    return "The textbook's blocking and shortcut mazes (Sutton & Barto, Figures 8.4 and 8.5): the curves of the "
           "plan's pairs, which `twofacets run` makes, and the report's section";
  }
  unsigned uses() const override { return kUsesResults | kUsesPlanStep; }
  std::vector<StudyOption> options() const override {
    return {{"--agent",
             "Instead of the plan's agents: the curves of this one agent's runs, RESULTS/<scenario>/NAME/steps.csv "
             "(an external agent's, for the report card, reproduce/make/card.mk)"}};
  }

  Files plan(const TexFlags& f) const override {
    const auto plan = textbook::loadTextbookPlan(f.plan, specOf(f.spec));
    return textbook::textbookPlanFiles(plan, tex::readLegends(f.legends), f.legends);
  }

  void run(const RunFlags& f) const override {
    if (f.results.empty()) throw InputError("--results: the textbook study reads the steps.csv of its pairs from it");
    auto plan = textbook::loadTextbookPlan(f.plan, specOf(f.spec));
    if (const auto agent = f.options.find("--agent"); agent != f.options.end()) {
      if (!isFileNameSafe(agent->second)) throw InputError("--agent '" + agent->second + "': not an agent's name (spec/algorithms.md R1)");
      plan.agents = {agent->second};  // the curves file then names it alone (curvesInputs)
    }
    Files files;
    for (const auto& scenario : plan.scenarios) {
      std::vector<textbook::TextbookCurve> curves;
      std::vector<std::string> hashes;
      for (const auto& agent : plan.agents) {
        const auto table = twofacets::readStepTable(twofacets::stepsPath(f.results, scenario.name, agent), scenario.name,
                                                       agent, {specOf(f.spec), {}});  // O6a
        if (table.steps != scenario.budget)
          throw InputError(table.path + ": " + std::to_string(table.steps) + " steps, the scenario's budget is " +
                           std::to_string(scenario.budget) + " (run with another spec?)");
        curves.push_back(textbook::computeTextbookCurve(table, plan.every));
        hashes.push_back(table.sha256);
      }
      files[textbook::curvesFileName(scenario.name)] =
          textbook::textbookCurvesCsv(curves, textbook::curvesInputs(plan, scenario.name, hashes));
    }
    writeFiles(f.out, files);
  }

  Files tex(const TexFlags& f) const override {
    if (f.results.empty()) throw InputError("--results: the textbook's section checks the steps.csv its curves were made from");
    const auto plan = textbook::loadTextbookPlan(f.plan, specOf(f.spec));
    std::map<std::string, std::vector<textbook::TextbookCurve>> curves;
    for (const auto& s : plan.scenarios)
      curves[s.name] = textbook::readTextbookCurves(f.study + "/" + textbook::curvesFileName(s.name),
                                                    textbook::curvesInputs(plan, s.name, stepsHashes(plan, f.results, s.name)),
                                                    plan, s.name);
    return textbook::textbookTex(plan, curves, tex::readLegends(f.legends), f.legends);
  }
};

}  // namespace

const Study& textbookStudy() {
  static const Textbook study;
  return study;
}

}  // namespace twofacets::study
