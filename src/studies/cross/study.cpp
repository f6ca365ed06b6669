#include "studies/cross/study.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <set>

#include "claims/verdict.hpp"
#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "studies/plan_fields.hpp"
#include "io/latex.hpp"

namespace twofacets::study {

namespace {

// Names of spec files under specDir/folder ("agents": presets, "scenarios").
std::vector<std::string> specNames(const TomlTable& t, const std::string& key, const std::string& specDir,
                                   const std::string& folder, const char* what) {
  std::vector<std::string> out;
  for (const auto& [name, at] : t.texts(key, false)) {
    if (std::find(out.begin(), out.end(), name) != out.end()) t.fail(*at, "'" + name + "' is named twice");
    if (!std::filesystem::is_regular_file(specDir + "/" + folder + "/" + name + ".toml") || name == "base")
      t.fail(*at, std::string("unknown ") + what + " '" + name + "' (not in " + specDir + "/" + folder + ")");
    out.push_back(name);
  }
  return out;
}

std::string swapId(const std::string& claim, const std::string& from, const std::string& to) {
  return claim + ":" + from + "=" + to;
}

const char* verdictMark(const std::string& v) {
  if (v == "reproduced") return "\\textbf{R}";
  if (claims::threeWayClass(v) == "not_reproduced") return "N";
  return "?";
}

}  // namespace

CrossPlan loadCrossPlan(const std::string& path, const std::string& specDir) {
  const toml::value root = parseTomlFile(path, "--plan " + path + ": cannot open file");
  const TomlTable t{root, path, "the cross-comparison plan"};
  t.allowOnly({"scenarios", "learners", "stand_for"});
  CrossPlan p;
  p.file = path;
  p.sha256 = sha256File(path, kSpecFileLimit);
  p.scenarios = specNames(t, "scenarios", specDir, "scenarios", "scenario");
  p.learners = specNames(t, "learners", specDir, "agents", "agent preset");
  p.standFor = specNames(t, "stand_for", specDir, "agents", "agent preset");
  for (const auto& l : p.learners)
    if (std::find(p.standFor.begin(), p.standFor.end(), l) != p.standFor.end())
      t.fail(t.get("learners"), "'" + l + "' is both a learner and an agent it stands in for");
  return p;
}

claims::ClaimsFile crossClaims(const claims::ClaimsFile& paper, const CrossPlan& plan) {
  claims::ClaimsFile out;
  out.path = paper.path;
  out.sha256 = paper.sha256;
  out.family = paper.family;
  for (const auto& c : paper.claims) {
    if (std::find(plan.scenarios.begin(), plan.scenarios.end(), c.scenario) == plan.scenarios.end()) continue;
    for (std::size_t slot = 0; slot < c.agents.size(); ++slot) {
      const std::string& from = c.agents[slot];
      if (std::find(plan.standFor.begin(), plan.standFor.end(), from) == plan.standFor.end()) continue;
      for (const auto& learner : plan.learners) {
        claims::Claim x = c;
        x.agents[slot] = learner;
        x.id = swapId(c.id, from, learner);
        x.statement = "[" + from + " -> " + learner + "] " + c.statement;
        x.paperEffect.reset();  // the paper says nothing about the learner
        out.claims.push_back(std::move(x));
      }
    }
  }
  if (out.claims.empty())
    throw InputError(plan.file + ": no claim of " + paper.path + " on a scenario of the plan names an agent of stand_for");
  return out;
}

std::string crossTableTex(const CrossPlan& plan, const twofacets::CsvTable& paper, const twofacets::CsvTable& cross) {
  std::map<std::string, std::size_t> paperRow, crossRow;
  for (std::size_t i = 0; i < paper.rows.size(); ++i) paperRow[paper.text(i, "claim")] = i;
  for (std::size_t i = 0; i < cross.rows.size(); ++i) crossRow[cross.text(i, "claim")] = i;
  // The slots in cross.csv's order: "C7:dae=dynaq_plus" -> (C7, dae).
  std::vector<std::pair<std::string, std::string>> slots;
  std::set<std::pair<std::string, std::string>> seen;
  for (std::size_t i = 0; i < cross.rows.size(); ++i) {
    const std::string id = cross.text(i, "claim");
    const auto colon = id.find(':'), eq = id.find('=');
    if (colon == std::string::npos || eq == std::string::npos || eq < colon)
      throw InputError(cross.where(i) + ": claim '" + id + "' is not a cross-comparison id (C:agent=learner)");
    std::pair<std::string, std::string> slot{id.substr(0, colon), id.substr(colon + 1, eq - colon - 1)};
    if (seen.insert(slot).second) slots.push_back(slot);
  }
  auto cell = [&](const twofacets::CsvTable& t, std::size_t row) {
    return std::string(verdictMark(t.text(row, "verdict"))) + " " + tex::number(t.number(row, "effect"), 2);
  };
  // The counts the text quotes, per learner, from cross.csv.
  std::map<std::string, std::array<int, 3>> counts;  // learner -> reproduced, not reproduced, inconclusive
  for (std::size_t i = 0; i < cross.rows.size(); ++i) {
    const std::string id = cross.text(i, "claim");
    const std::string v = cross.text(i, "verdict");
    auto& c = counts[id.substr(id.find('=') + 1)];
    ++c[v == "reproduced" ? 0 : claims::threeWayClass(v) == "not_reproduced" ? 1 : 2];
  }
  std::string s = "% generated by twofacets cross from " + paper.path + " and " + cross.path + "\n";
  s += "Of the " + std::to_string(cross.rows.size()) + " substituted claims (" + std::to_string(slots.size()) +
       " places where a claim names RBE, DAE or RB-DAE, times " + std::to_string(plan.learners.size()) +
       " learners): ";
  for (std::size_t k = 0; k < plan.learners.size(); ++k) {
    const auto& c = counts[plan.learners[k]];
    s += (k == 0 ? "" : k + 1 == plan.learners.size() ? "; and " : "; ") + std::string("\\texttt{") +
         tex::escape(plan.learners[k]) + "}: " + std::to_string(c[0]) + " reproduced, " + std::to_string(c[1]) +
         " not reproduced, " + std::to_string(c[2]) + " inconclusive";
  }
  s += ".\n\n\\begin{table}[htbp]\n\\centering\\small\n";
  s += "\\begin{tabular}{ll" + std::string(1 + plan.learners.size(), 'r') + "}\n\\toprule\n";
  s += "claim & agent & paper's agent";
  for (const auto& l : plan.learners) s += " & \\texttt{" + tex::escape(l) + "}";
  s += " \\\\\n\\midrule\n";
  for (const auto& [claim, agent] : slots) {
    s += tex::escape(claim) + " & \\texttt{" + tex::escape(agent) + "} & ";
    const auto p = paperRow.find(claim);
    if (p == paperRow.end()) throw InputError(paper.path + ": no row for claim " + claim + " (named by " + cross.path + ")");
    s += cell(paper, p->second);
    for (const auto& l : plan.learners) {
      const auto c = crossRow.find(swapId(claim, agent, l));
      if (c == crossRow.end()) throw InputError(cross.path + ": no row for " + swapId(claim, agent, l));
      s += " & " + cell(cross, c->second);
    }
    s += " \\\\\n";
  }
  s += "\\bottomrule\n\\end{tabular}\n";
  s += "\\caption{The cross-comparison (\\texttt{reproduce/cross.toml}, exploratory): each row a claim of the "
       "paper on S1 or S2 and the agent it names, the paper agent's verdict (pre-registered family) and the verdict "
       "with each textbook learner in that agent's place (one family, Holm over it). \\textbf{R} reproduced, N not "
       "reproduced, ? inconclusive; the number is the effect in the claim's units (location minus threshold, or A "
       "minus B).}\n\\label{tab:cross}\n\\end{table}\n";
  return s;
}

}  // namespace twofacets::study
