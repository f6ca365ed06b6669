#include "studies/scale/tex.hpp"

#include <limits>

#include "core/error.hpp"
#include "io/csv_table.hpp"
#include "io/gnuplot.hpp"
#include "io/latex.hpp"
#include "io/number.hpp"
#include "studies/manifest.hpp"
#include "tex/claims_table.hpp"

namespace twofacets::study {

Files scaleTex(const ScalePlan& plan, const Plan& figures, const std::map<std::string, std::string>& legends,
               const std::string& legendsFile, const std::string& study) {
  const auto verdicts = readStudyTable(study, "claims.csv");
  const auto summary = readStudyTable(study, "summary.csv");

  std::string defs, table;
  std::vector<std::string> all;
  for (std::size_t r = 0; r < verdicts.rows.size(); ++r) {
    const std::string id = verdicts.text(r, "claim"), verdict = verdicts.text(r, "verdict");
    all.push_back(verdict);
    // Blank cells (not computed: a claim that is not estimable) print as "--".
    auto opt = [&](const char* column) {
      return verdicts.text(r, column).empty() ? std::numeric_limits<double>::quiet_NaN() : verdicts.number(r, column);
    };
    const std::string effect = tex::number(opt("effect")) + " [" + tex::number(opt("ci_low")) + ", " +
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
  defs += tex::verdictCountDefs("scale", all);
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
  std::string panels = "# The scale figure's agents, labels and data (twofacets scale tex, from " + study +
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
      if (it == legends.end()) throw InputError(legendsFile + ": no legend label for " + agents[i]);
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
  Files files;
  files["scale.tex"] = tex::header("Scale study", study) + defs;
  files["scale-table.tex"] = tex::header("Rows of the scale claims table", study + "/claims.csv") + table;
  files["fig/scale-panels.gp"] = panels;
  return files;
}

}  // namespace twofacets::study
