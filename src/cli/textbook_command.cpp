// twofacets textbook-plan, textbook-curves, textbook-tex: the report's redrawing of Sutton &
// Barto's Figures 8.4 and 8.5 (issue 14 item 4) from reproduce/textbook.toml, in the three steps
// Makefile.paper runs: the plan's rules, the curves from the runs' steps.csv, the LaTeX.
#include <map>

#include "claims/steps_table.hpp"
#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "io/staged_files.hpp"
#include "tex/figures.hpp"
#include "textbook/curves.hpp"
#include "textbook/plan.hpp"
#include "textbook/tex.hpp"

namespace twofacets::cli {

namespace {

struct TextbookOptions {
  std::string plan = "reproduce/textbook.toml", legends = "report/legends.toml";
  std::string results, curves, out, spec;
};

void addPlanFlag(CLI::App* cmd, TextbookOptions& o) {
  cmd->add_option("--plan", o.plan, "The textbook plan")->capture_default_str();
}

void addLegendsFlag(CLI::App* cmd, TextbookOptions& o) {
  cmd->add_option("--legends", o.legends, "Legend labels per agent preset")->capture_default_str();
}

// The SHA-256 of each agent's steps.csv of `scenario`, in the plan's order: what the curves of
// the scenario are sealed with (textbook::curvesInputs).
std::vector<std::string> stepsHashes(const textbook::TextbookPlan& plan, const std::string& results, const std::string& scenario) {
  std::vector<std::string> out;
  for (const auto& agent : plan.agents) out.push_back(sha256File(claims::stepsPath(results, scenario, agent)));
  return out;
}

}  // namespace

Action addTextbookPlan(CLI::App& app) {
  auto o = std::make_shared<TextbookOptions>();
  auto* cmd = app.add_subcommand("textbook-plan", "textbook.mk and fig/textbook-*.gp from the textbook plan (Makefile.paper's rules)");
  addPlanFlag(cmd, *o);
  addLegendsFlag(cmd, *o);
  addSpecFlag(cmd, o->spec);
  cmd->add_option("--out", o->out, "Output folder (the report's gen/)")->required();
  return [o]() -> int {
    const auto plan = textbook::loadTextbookPlan(o->plan, specDir(o->spec));
    writeFiles(o->out, textbook::textbookPlanFiles(plan, tex::readLegends(o->legends), o->legends));
    return 0;
  };
}

Action addTextbookCurves(CLI::App& app) {
  auto o = std::make_shared<TextbookOptions>();
  auto* cmd = app.add_subcommand("textbook-curves",
                                 "Per scenario of the textbook plan, the mean cumulative reward per time step with a 95% band "
                                 "over seeds: <out>/<scenario>.csv");
  addPlanFlag(cmd, *o);
  cmd->add_option("--results", o->results, "Results folder: <scenario>/<agent>/steps.csv of every pair of the plan")->required();
  cmd->add_option("--out", o->out, "Output folder (created if missing)")->required();
  addSpecFlag(cmd, o->spec);
  return [o]() -> int {
    const auto plan = textbook::loadTextbookPlan(o->plan, specDir(o->spec));
    textbook::Files files;
    for (const auto& scenario : plan.scenarios) {
      std::vector<textbook::TextbookCurve> curves;
      std::vector<std::string> hashes;
      for (const auto& agent : plan.agents) {
        const auto table = claims::readStepTable(claims::stepsPath(o->results, scenario.name, agent), scenario.name, agent);
        if (table.steps != scenario.budget)
          throw InputError(table.path + ": " + std::to_string(table.steps) + " steps, the scenario's budget is " +
                           std::to_string(scenario.budget) + " (run with another spec?)");
        curves.push_back(textbook::computeTextbookCurve(table, plan.every));
        hashes.push_back(table.sha256);
      }
      files[textbook::curvesFileName(scenario.name)] =
          textbook::textbookCurvesCsv(curves, textbook::curvesInputs(plan, scenario.name, hashes));
    }
    writeFiles(o->out, files);
    return 0;
  };
}

Action addTextbookTex(CLI::App& app) {
  auto o = std::make_shared<TextbookOptions>();
  auto* cmd = app.add_subcommand("textbook-tex", "textbook.tex and textbook-figure-<k>.tex from the textbook plan's curves");
  addPlanFlag(cmd, *o);
  addLegendsFlag(cmd, *o);
  cmd->add_option("--results", o->results, "Results folder the curves were made from (their steps.csv are checked)")->required();
  cmd->add_option("--curves", o->curves, "Output folder of textbook-curves (default: <results>/textbook)");
  cmd->add_option("--out", o->out, "Output folder (the report's gen/)")->required();
  addSpecFlag(cmd, o->spec);
  return [o]() -> int {
    const auto plan = textbook::loadTextbookPlan(o->plan, specDir(o->spec));
    const std::string dir = o->curves.empty() ? o->results + "/textbook" : o->curves;
    std::map<std::string, std::vector<textbook::TextbookCurve>> curves;
    for (const auto& s : plan.scenarios)
      curves[s.name] = textbook::readTextbookCurves(dir + "/" + textbook::curvesFileName(s.name),
                                                    textbook::curvesInputs(plan, s.name, stepsHashes(plan, o->results, s.name)),
                                                    plan, s.name);
    writeFiles(o->out, textbook::textbookTex(plan, curves, tex::readLegends(o->legends), o->legends));
    return 0;
  };
}

}  // namespace twofacets::cli
