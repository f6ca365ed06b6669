#include "studies/stochastic/tex.hpp"

#include <map>
#include <vector>

#include "core/error.hpp"
#include "io/latex.hpp"

namespace twofacets::tex {
namespace {

// The verdict matrix's letters, one per five-way verdict (the table's caption in
// report/studies/stochastic.tex names them).
std::string mark(const std::string& verdict, const std::string& where) {
  if (verdict == "reproduced") return "R";
  if (verdict == "below_margin") return "B";
  if (verdict == "contradicted") return "C";
  if (verdict == "inconclusive") return "I";
  if (verdict == "not_estimable") return "E";
  throw InputError(where + ": verdict '" + verdict + "': expected one of the five verdicts");
}

std::string interval(const CsvTable& t, std::size_t r, const std::string& mid, const std::string& low,
                     const std::string& high, int digits) {
  return number(t.number(r, mid), digits) + " [" + number(t.number(r, low), digits) + ", " +
         number(t.number(r, high), digits) + "]";
}

// A list of claim ids for the text ("none" when empty, so that the sentence around it reads).
std::string idList(const std::vector<std::string>& ids) {
  if (ids.empty()) return "none";
  std::string s;
  for (const auto& id : ids) s += (s.empty() ? "" : ", ") + escape(id);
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
  out.defs += define("slip", "claims", std::to_string(verdicts.rows.size()));
  out.defs += define("slip", "seeds", escape(table.text(0, "seeds")));
  std::string listed;  // inside a set, so no "and"
  for (std::size_t k = 1; k < slips.size(); ++k) listed += (listed.empty() ? "" : ", ") + slips[k];
  out.defs += define("slip", "slips", escape(listed));
  out.defs += define("slip", "largest", escape(slips.back()));

  // The verdicts' matrix, its counts per point in the five verdicts, and the claims whose verdict
  // moves: reproduced at p = 0 and at no slip (lost), or not at p = 0 and at some slip (gained).
  std::vector<std::map<std::string, int>> counts(ids.size());
  std::vector<std::string> lost, gained;
  for (std::size_t r = 0; r < verdicts.rows.size(); ++r) {
    const std::string claim = verdicts.text(r, "claim");
    out.verdicts += escape(claim);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::string v = verdicts.text(r, ids[k]);
      out.verdicts += " & " + mark(v, verdicts.where(r));
      ++counts[k][v];
    }
    out.verdicts += "\\\\\n";
    const bool base = verdicts.text(r, ids.front()) == "reproduced";
    bool any = false;
    for (std::size_t k = 1; k < ids.size(); ++k) any = any || verdicts.text(r, ids[k]) == "reproduced";
    if (base && !any) lost.push_back(claim);
    if (!base && any) gained.push_back(claim);
  }
  for (std::size_t k = 0; k < ids.size(); ++k) {
    auto& c = counts[k];
    std::string row = std::string("$") + escape(slips[k]);
    row += "$";
    for (const char* v : {"reproduced", "below_margin", "contradicted", "inconclusive", "not_estimable"})
      row += " & " + std::to_string(c[v]);
    out.counts += row + "\\\\\n";
  }
  out.defs += define("slip", "lost", idList(lost));
  out.defs += define("slip", "gained", idList(gained));
  std::string head = "Claim";
  for (const auto& s : slips) head += " & $p = " + s + "$";
  out.defs += define("slip", "points", std::to_string(ids.size()));  // the matrix's verdict columns
  out.defs += define("slip", "matrix-head", head);

  for (std::size_t r = 0; r < alarms.rows.size(); ++r)
    out.alarms += escape(alarms.text(r, "slip")) + " & " + escape(alarms.text(r, "scenario")) + " & " +
                  escape(alarms.text(r, "agent")) + " & " + interval(alarms, r, "alarm_share", "alarm_low", "alarm_high", 3) +
                  " & " + number(alarms.number(r, "detections_per_epoch"), 3) + " & " +
                  number(alarms.number(r, "steps_agent"), 1) + " & " + number(alarms.number(r, "steps_twin"), 1) + " (" +
                  escape(alarms.text(r, "twin")) + ") & " + interval(alarms, r, "cost", "cost_low", "cost_high", 1) + "\\\\\n";
  return out;
}

}  // namespace twofacets::tex
