// twofacets scale: the figures plan's agents on generated N x N mazes with the protocol scaled
// to the side, and the pre-registered claims at scale (reproduce/scale.toml, issue 15 item 3);
// twofacets scale-tex: the report's section from the study's tables.
#include <chrono>
#include <cstdio>

#include <limits>

#include "claims/claims_file.hpp"
#include "claims/verdict.hpp"
#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "cli/study_flags.hpp"
#include "core/error.hpp"
#include "io/staged_files.hpp"
#include "io/number.hpp"
#include "run/plan.hpp"
#include "study/robustness.hpp"
#include "study/scale.hpp"
#include "io/gnuplot.hpp"
#include "tex/claims_table.hpp"
#include "io/csv_table.hpp"
#include "tex/figures.hpp"
#include "io/latex.hpp"

namespace twofacets::cli {
namespace {

std::vector<std::pair<std::string, std::string>> afterStems(const study::StudyContext& ctx) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& s : study::scenarioMazes(ctx)) out.emplace_back(s.scenario, s.after);
  return out;
}

}  // namespace

Action addScale(CLI::App& app, const std::vector<std::string>& argv) {
  auto f = std::make_shared<StudyFlags>();
  auto* cmd = app.add_subcommand("scale", "Run the figures plan's agents on generated N x N mazes (reproduce/scale.toml)");
  addStudyFlags(cmd, *f, "Scale plan, e.g. reproduce/scale.toml");
  return [f, argv]() -> int {
    // Each side has its own seeds in the plan; only the small set may be asked for instead.
    if (!f->seeds.empty() && f->seeds != "test")
      throw InputError("--seeds " + f->seeds + ": the scale study takes its seeds per side from the plan; only --seeds test");
    study::StudyContext ctx = studyContext(*f, argv);
    const auto family = claims::readClaimsFile(f->claims).family;  // alpha, bootstrap, confidence
    const auto plan = study::loadScalePlan(f->plan, ctx.plan, afterStems(ctx));
    const auto generator = study::loadGeneratorSpec(ctx.specDir);
    const auto start = std::chrono::steady_clock::now();
    const auto r = study::runScale(ctx, plan, generator, family, f->seeds == "test", f->out, studyReporter());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "scale: %zu runs in %.1f s; tables in %s\n", r.runs.size(), seconds, f->out.c_str());
    return 0;
  };
}

Action addScaleTex(CLI::App& app) {
  struct Flags {
    std::string plan, study, figures, legends, spec, out;
  };
  auto f = std::make_shared<Flags>();
  auto* cmd = app.add_subcommand("scale-tex", "scale.tex, scale-table.tex and fig/scale-panels.gp from a scale study");
  cmd->add_option("--plan", f->plan, "Scale plan, e.g. reproduce/scale.toml")->required();
  cmd->add_option("--study", f->study, "Output folder of `twofacets scale`")->required();
  cmd->add_option("--figures", f->figures, "Figures plan, e.g. reproduce/figures.toml")->required();
  cmd->add_option("--legends", f->legends, "Legend labels, e.g. report/legends.toml")->required();
  cmd->add_option("--out", f->out, "Folder of the generated LaTeX, e.g. report/gen")->required();
  addSpecFlag(cmd, f->spec);
  return [f]() -> int {
    const std::string specFolder = specDir(f->spec);
    const Plan figures = loadPlan(f->figures, specFolder);
    study::StudyContext ctx;
    ctx.plan = figures;
    ctx.specDir = specFolder;
    const auto plan = study::loadScalePlan(f->plan, figures, afterStems(ctx));
    const auto legends = tex::readLegends(f->legends);
    const auto verdicts = twofacets::readCsvTable(f->study + "/claims.csv");
    const auto summary = twofacets::readCsvTable(f->study + "/summary.csv");

    std::string defs, table;
    int reproduced = 0, notReproduced = 0, inconclusive = 0;
    for (std::size_t r = 0; r < verdicts.rows.size(); ++r) {
      const std::string id = verdicts.text(r, "claim"), verdict = verdicts.text(r, "verdict");
      const std::string three = claims::threeWayClass(verdict);
      reproduced += three == "reproduced";
      notReproduced += three == "not_reproduced";
      inconclusive += three != "reproduced" && three != "not_reproduced";
      // Blank cells (not computed: a claim that is not estimable) print as "--".
      auto opt = [&](const char* column) {
        return verdicts.text(r, column).empty() ? std::numeric_limits<double>::quiet_NaN() : verdicts.number(r, column);
      };
      const std::string effect = tex::number(opt("effect")) + " [" +
                                 tex::number(opt("ci_low")) + ", " +
                                 tex::number(opt("ci_high")) + "]";
      defs += tex::define("scale", id + "-verdict", tex::verdictWords(verdict));
      defs += tex::define("scale", id + "-effect", effect);
      defs += tex::define("scale", id + "-p", tex::pValue(verdicts.number(r, "p_adjusted")));
      defs += tex::define("scale", id + "-power", tex::number(opt("power"), 2));
      defs += tex::define("scale", id + "-mde", tex::number(opt("mde")));
      table += tex::escape(id) + " & " + tex::escape(verdicts.text(r, "statement")) + " & \\tfverdict{" + verdict + "}{" +
               tex::verdictWords(verdict) + "} & " + effect + " & " + tex::pValue(verdicts.number(r, "p_adjusted")) +
               " & " + tex::number(opt("power"), 2) + " & " + tex::number(opt("mde")) +
               " & " + verdicts.text(r, "n_seeds") + " \\\\\n";
    }
    defs += tex::define("scale", "claims", std::to_string(verdicts.rows.size()));
    defs += tex::define("scale", "reproduced", std::to_string(reproduced));
    defs += tex::define("scale", "not-reproduced", std::to_string(notReproduced));
    defs += tex::define("scale", "inconclusive", std::to_string(inconclusive));
    std::string sides;
    for (const auto& s : plan.sizes) {
      const auto p = study::scaledProtocol(plan.scaling, s.side);
      const std::string n = std::to_string(s.side);
      std::size_t runs = 0;
      for (std::size_t r = 0; r < summary.rows.size(); ++r)
        if (summary.text(r, "side") == n && summary.text(r, "measure") == "found") {
          runs = static_cast<std::size_t>(summary.number(r, "runs"));
          break;
        }
      if (runs == 0) throw InputError(summary.path + ": no runs of side " + n);
      defs += tex::define("scale", n + "-cap", std::to_string(p.cap));
      defs += tex::define("scale", n + "-epochs", std::to_string(p.epochs));
      defs += tex::define("scale", n + "-change", std::to_string(p.changeEpoch));
      defs += tex::define("scale", n + "-runs", std::to_string(runs));
      sides += (sides.empty() ? "" : ", ") + n;
    }
    defs += tex::define("scale", "sides", sides);

    // The figure's panels: per scenario its agents (figures plan order) with their legend labels,
    // and per panel a datablock "side,mean_1,low_1,high_1,mean_2,..." from summary.csv.
    auto value = [&](const std::string& side, const std::string& scenario, const std::string& agent,
                     const std::string& measure) {
      for (std::size_t r = 0; r < summary.rows.size(); ++r)
        if (summary.text(r, "side") == side && summary.text(r, "scenario") == scenario &&
            summary.text(r, "agent") == agent && summary.text(r, "measure") == measure)
          {
            std::string v = formatDouble(summary.number(r, "mean"));
            v += ',';
            v += formatDouble(summary.number(r, "low"));
            v += ',';
            v += formatDouble(summary.number(r, "high"));
            return v;
          }
      throw InputError(summary.path + ": no row for side " + side + ", " + scenario + "/" + agent + ", " + measure);
    };
    std::string panels = "# The scale figure's agents, labels and data (twofacets scale-tex, from " + f->study +
                         "/summary.csv)\n";
    const std::vector<std::pair<std::string, std::string>> panelList{
        {"S1", "epochs_after_change"}, {"S2", "found"},        {"S2", "epochs_after_change"},
        {"S2", "final_error_per_step"}, {"S1", "final_steps_ratio"}, {"S2", "final_steps_ratio"}};
    for (const char* scenario : {"S1", "S2"}) {
      std::vector<std::string> agents;
      for (const auto& pair : figures.pairs())
        if (pair.scenario == scenario) agents.push_back(pair.agent);
      panels += "n_" + std::string(scenario) + " = " + std::to_string(agents.size()) + "\narray labels_" + scenario + "[" +
                std::to_string(agents.size()) + "]\n";
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const auto it = legends.find(agents[i]);
        if (it == legends.end()) throw InputError(f->legends + ": no legend label for " + agents[i]);
        panels += "labels_" + std::string(scenario) + "[" + std::to_string(i + 1) + "] = " + gnuplotString(it->second) + "\n";
      }
      for (std::size_t k = 0; k < panelList.size(); ++k) {
        if (panelList[k].first != scenario) continue;
        panels += "$P" + std::to_string(k + 1) + " << EOD\n";
        for (const auto& size : plan.sizes) {
          const std::string n = std::to_string(size.side);
          panels += n;
          for (const auto& agent : agents) {
            panels += ',';
            panels += value(n, scenario, agent, panelList[k].second);
          }
          panels += "\n";
        }
        panels += "EOD\n";
      }
    }
    tex::Files files;
    files["scale.tex"] = tex::header("Scale study", f->study) + defs;
    files["scale-table.tex"] = tex::header("Rows of the scale claims table", f->study + "/claims.csv") + table;
    files["fig/scale-panels.gp"] = panels;
    writeFiles(f->out, files);
    return 0;
  };
}

}  // namespace twofacets::cli
