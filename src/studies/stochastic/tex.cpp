#include "studies/stochastic/tex.hpp"

#include <algorithm>
#include <map>
#include <vector>

#include "claims/verdict.hpp"
#include "core/error.hpp"
#include "io/latex.hpp"

namespace twofacets::tex {
namespace {

std::string mark(const std::string& verdict) {
  if (verdict == "reproduced") return "R";
  if (claims::threeWayClass(verdict) == "not_reproduced") return "N";
  if (verdict == "inconclusive") return "I";
  return escape(verdict);
}

std::string interval(const CsvTable& t, std::size_t r, const std::string& mid, const std::string& low,
                     const std::string& high, int digits) {
  return number(t.number(r, mid), digits) + " [" + number(t.number(r, low), digits) + ", " +
         number(t.number(r, high), digits) + "]";
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i)
    s += (i == 0 ? "" : (i + 1 == items.size() ? (items.size() > 2 ? ", and " : " and ") : ", ")) + items[i];
  return s;
}

}  // namespace

StochasticTex stochasticTex(const CsvTable& table, const CsvTable& verdicts, const CsvTable& alarms) {
  StochasticTex out;
  if (table.rows.empty() || table.number(0, "slip") != 0)
    throw InputError(table.path + ":2: the first point must be the deterministic maze (slip 0)");
  std::vector<std::string> ids, slips;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    ids.push_back(table.text(r, "point"));
    slips.push_back(table.text(r, "slip"));
  }
  std::size_t claims = 0;
  for (const char* c : {"reproduced", "not_reproduced", "inconclusive"}) claims += static_cast<std::size_t>(table.number(0, c));
  out.defs += define("slip", "claims", std::to_string(claims));
  out.defs += define("slip", "seeds", escape(table.text(0, "seeds")));
  std::vector<std::string> positive(slips.begin() + 1, slips.end());
  std::string listed;  // inside a set, so no "and"
  for (const auto& p : positive) listed += (listed.empty() ? "" : ", ") + p;
  out.defs += define("slip", "slips", escape(listed));
  std::string head;
  for (const auto& s : slips) head += " & $p = " + s + "$";

  // The paragraph: the counts at each slip, and the claims whose verdict moves.
  std::vector<std::string> counts;
  for (std::size_t r = 0; r < table.rows.size(); ++r)
    counts.push_back(number(table.number(r, "reproduced"), 0) + " at $p = " + slips[r] + "$");
  std::string text = "Of the " + std::to_string(claims) + " claims, " + joined(counts) + " are reproduced.";
  std::vector<std::string> lost, gained;
  for (std::size_t r = 0; r < verdicts.rows.size(); ++r) {
    const std::string& base = verdicts.text(r, ids.front());
    bool allLost = base == "reproduced", anyGained = false;
    for (std::size_t k = 1; k < ids.size(); ++k) {
      const std::string& v = verdicts.text(r, ids[k]);
      allLost = allLost && v != "reproduced";
      anyGained = anyGained || (base != "reproduced" && v == "reproduced");
    }
    if (allLost) lost.push_back(escape(verdicts.text(r, "claim")));
    if (anyGained) gained.push_back(escape(verdicts.text(r, "claim")));
  }
  text += lost.empty() ? " No claim reproduced in the deterministic mazes is lost at every slip."
                       : " Reproduced in the deterministic mazes but at no slip: " + joined(lost) + ".";
  text += gained.empty() ? " No claim the deterministic mazes do not reproduce is reproduced at any slip."
                         : " Not reproduced in the deterministic mazes but reproduced at some slip: " + joined(gained) + ".";
  out.defs += define("slip", "paragraph", text);

  // The verdicts' table whole: its columns are the plan's slips.
  out.verdicts = "\\begin{longtable}{@{}l " + std::string(ids.size(), 'c') + "@{}}\n"
                 "\\caption{The claims at every slip probability (R reproduced, N not reproduced, I inconclusive; "
                 "exploratory: written for the deterministic mazes).}\\label{tab:stochastic-verdicts}\\\\\n"
                 "\\toprule\nClaim" + head + "\\\\\n\\midrule\\endhead\n";
  for (std::size_t r = 0; r < verdicts.rows.size(); ++r) {
    out.verdicts += escape(verdicts.text(r, "claim"));
    for (const auto& id : ids) out.verdicts += " & " + mark(verdicts.text(r, id));
    out.verdicts += "\\\\\n";
  }
  out.verdicts += "\\bottomrule\n\\end{longtable}\n";

  // The false alarms: per detecting agent, the largest share over scenarios at each slip.
  std::map<std::string, std::map<std::string, double>> worst;  // agent -> slip -> share
  for (std::size_t r = 0; r < alarms.rows.size(); ++r) {
    out.alarms += escape(alarms.text(r, "slip")) + " & " + escape(alarms.text(r, "scenario")) + " & " +
                  escape(alarms.text(r, "agent")) + " & " + interval(alarms, r, "alarm_share", "alarm_low", "alarm_high", 3) +
                  " & " + number(alarms.number(r, "detections_per_epoch"), 3) + " & " +
                  number(alarms.number(r, "steps_agent"), 1) + " & " + number(alarms.number(r, "steps_twin"), 1) + " (" +
                  escape(alarms.text(r, "twin")) + ") & " + interval(alarms, r, "cost", "cost_low", "cost_high", 1) + "\\\\\n";
    double& w = worst[alarms.text(r, "agent")][alarms.text(r, "slip")];
    w = std::max(w, alarms.number(r, "alarm_share"));
  }
  std::vector<std::string> rates;
  for (const auto& [agent, bySlip] : worst) {
    std::vector<std::string> at;
    for (const auto& s : slips)
      if (bySlip.count(s) != 0) at.push_back(number(bySlip.at(s), 3) + " at $p = " + s + "$");
    rates.push_back("\\texttt{" + escape(agent) + "} " + joined(at));
  }
  // The cost at the largest slip, per agent and scenario: fewer steps than the twin is negative.
  std::vector<std::string> costs;
  for (std::size_t r = 0; r < alarms.rows.size(); ++r)
    if (alarms.text(r, "slip") == slips.back())
      costs.push_back("\\texttt{" + escape(alarms.text(r, "agent")) + "} in " + escape(alarms.text(r, "scenario")) + " " +
                      interval(alarms, r, "cost", "cost_low", "cost_high", 1) + " against \\texttt{" +
                      escape(alarms.text(r, "twin")) + "}");
  std::string alarmText = rates.empty() ? std::string("No detecting agent was run.")
                                   : "The share of quiet epochs with a false alarm, in the worse of the two scenarios: ";
  for (std::size_t i = 0; i < rates.size(); ++i) alarmText += (i == 0 ? "" : "; ") + rates[i];
  if (!rates.empty()) alarmText += ".";
  if (!costs.empty())
    alarmText += " What they cost at $p = " + slips.back() + "$, in steps per quiet epoch against the twin (negative: fewer steps): " +
            joined(costs) + ".";
  out.defs += define("slip", "alarm-paragraph", alarmText);
  return out;
}

}  // namespace twofacets::tex
