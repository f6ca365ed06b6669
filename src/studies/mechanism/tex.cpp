#include "studies/mechanism/tex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include "core/error.hpp"
#include "io/gnuplot.hpp"
#include "io/latex.hpp"

namespace twofacets::tex {
namespace {

struct Range {
  double low = std::numeric_limits<double>::infinity(), high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isnan(v)) return;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  std::string text(int digits = 2) const {
    if (low > high) return "--";
    const std::string a = number(low, digits), b = number(high, digits);
    return a == b ? a : a + "--" + b;
  }
};

// The rows of `pairs` for one point and window whose agent's floor is the point's (the floor
// agents), as (scenario, agent) -> row index.
std::map<std::pair<std::string, std::string>, std::size_t> floorAgentRows(const CsvTable& pairs, const std::string& point,
                                                                         const std::string& window) {
  std::map<std::pair<std::string, std::string>, std::size_t> out;
  for (std::size_t r = 0; r < pairs.rows.size(); ++r)
    if (pairs.text(r, "point") == point && pairs.text(r, "window") == window &&
        pairs.number(r, "agent_floor") == pairs.number(r, "floor"))
      out[{pairs.text(r, "scenario"), pairs.text(r, "agent")}] = r;
  return out;
}

std::size_t onlyRow(const CsvTable& grid, const std::string& column, const std::string& what) {
  std::size_t found = grid.rows.size(), n = 0;
  for (std::size_t r = 0; r < grid.rows.size(); ++r)
    if (grid.text(r, column) == "true" && grid.text(r, "verdicts") == "exploratory") found = r, ++n;
  if (n != 1) throw InputError(grid.path + ": expected exactly one " + what + " point, found " + std::to_string(n));
  return found;
}

}  // namespace

MechanismTex mechanismTex(const CsvTable& grid, const CsvTable& pairs) {
  MechanismTex out;
  std::vector<std::string> floors, gammas;  // axis texts in first-seen order (the plan's)
  std::size_t confirm = grid.rows.size();
  for (std::size_t r = 0; r < grid.rows.size(); ++r) {
    if (grid.text(r, "verdicts") == "confirmatory") {
      confirm = r;
      continue;
    }
    if (std::find(floors.begin(), floors.end(), grid.text(r, "floor")) == floors.end()) floors.push_back(grid.text(r, "floor"));
    if (std::find(gammas.begin(), gammas.end(), grid.text(r, "gamma")) == gammas.end()) gammas.push_back(grid.text(r, "gamma"));
  }
  if (confirm == grid.rows.size()) throw InputError(grid.path + ": no confirmatory row");
  const std::size_t best = onlyRow(grid, "paper_like", "most paper-like");
  const std::size_t defaults = onlyRow(grid, "defaults", "defaults'");
  auto at = [](const std::vector<std::string>& axis, const std::string& v) {
    return static_cast<std::size_t>(std::find(axis.begin(), axis.end(), v) - axis.begin());
  };

  // Macros: the grid, the three points the text names, and their counts.
  std::size_t claims = 0;
  for (const char* c : {"reproduced", "not_reproduced", "inconclusive"}) claims += static_cast<std::size_t>(grid.number(0, c));
  out.defs += define("mech", "points", std::to_string(grid.rows.size() - 1));
  out.defs += define("mech", "claims", std::to_string(claims));
  out.defs += define("mech", "floors", escape([&] {
                       std::string s;
                       for (const auto& f : floors) s += (s.empty() ? "" : ", ") + f;
                       return s;
                     }()));
  out.defs += define("mech", "gammas", escape([&] {
                       std::string s;
                       for (const auto& g : gammas) s += (s.empty() ? "" : ", ") + g;
                       return s;
                     }()));
  for (const auto& [name, r] : {std::pair{"default", defaults}, std::pair{"best", best}, std::pair{"confirm", confirm}}) {
    const std::string n = name;
    out.defs += define("mech", n + "-floor", grid.text(r, "floor"));
    out.defs += define("mech", n + "-gamma", grid.text(r, "gamma"));
    out.defs += define("mech", n + "-seeds", grid.text(r, "seeds"));
    for (const char* c : {"reproduced", "not_reproduced", "inconclusive"}) out.defs += define("mech", n + "-" + c, grid.text(r, c));
  }

  // The probe at the defaults and at the most paper-like point, post change, floor agents.
  struct Summary {
    Range steps, ratio, pGreedy, greedy, spread, gap, gapOverFloor;
    std::map<std::pair<std::string, std::string>, double> pGreedyOf;
    std::string first, last;
  };
  auto summarise = [&](std::size_t r) {
    Summary s;
    for (const auto& [key, row] : floorAgentRows(pairs, grid.text(r, "point"), "post")) {
      s.steps.add(pairs.number(row, "steps_mean"));
      s.ratio.add(pairs.number(row, "steps_over_shortest"));
      s.pGreedy.add(pairs.number(row, "p_greedy"));
      s.greedy.add(pairs.number(row, "greedy_share"));
      s.spread.add(pairs.number(row, "spread"));
      s.gap.add(pairs.number(row, "gap"));
      s.gapOverFloor.add(pairs.number(row, "gap_over_floor"));
      s.pGreedyOf[key] = pairs.number(row, "p_greedy");
      s.first = pairs.text(row, "first");
      s.last = pairs.text(row, "last");
    }
    if (s.pGreedyOf.empty()) throw InputError(pairs.path + ": no post-change rows of the floor agents for " + grid.text(r, "point"));
    return s;
  };
  const Summary d = summarise(defaults), b = summarise(best);
  out.defs += define("mech", "post-epochs", d.first + "--" + d.last);
  for (const auto& [name, s] : {std::pair{"default", &d}, std::pair{"best", &b}}) {
    const std::string n = name;
    out.defs += define("mech", n + "-steps", s->steps.text(3));
    out.defs += define("mech", n + "-ratio", s->ratio.text());
    out.defs += define("mech", n + "-pgreedy", s->pGreedy.text());
    out.defs += define("mech", n + "-greedy", s->greedy.text());
    out.defs += define("mech", n + "-spread", s->spread.text());
    out.defs += define("mech", n + "-gap", s->gap.text());
    out.defs += define("mech", n + "-gap-over-floor", s->gapOverFloor.text());
  }

  // Y4's reading of the explanation, per (scenario, floor agent): it holds where, after the
  // change at the defaults, the greedy probability at the floor is below 0.9 (far from greedy)
  // and at the most paper-like point it is higher.
  std::vector<std::string> holds;
  for (const auto& [key, p] : d.pGreedyOf) {
    const auto it = b.pGreedyOf.find(key);
    if (best != defaults && p < 0.9 && it != b.pGreedyOf.end() && it->second > p)
      holds.push_back(key.first + " " + key.second);
  }
  out.defs += define("mech", "holds", std::to_string(holds.size()));
  out.defs += define("mech", "pairs", std::to_string(d.pGreedyOf.size()));
  std::string p;
  p += "At the defaults (floor " + grid.text(defaults, "floor") + ", $\\gamma = " + grid.text(defaults, "gamma") +
       "$), after the change (epochs " + d.first + "--" + d.last + "), the agents whose floor the grid varies take " +
       d.steps.text(3) + " steps an epoch, " + d.ratio.text() + " times the new maze's shortest path. On their choices "
       "at the floor the greedy action's Boltzmann probability is " + d.pGreedy.text() + " (taken on " + d.greedy.text() +
       " of those steps; a choice uniform between two moves gives 0.5, a greedy one 1); the two best moves that do not "
       "bump are " + d.gap.text() + " apart, " + d.gapOverFloor.text() + " times the temperature (their probability "
       "ratio is $e$ to that power), and the values of all non-bumping moves span " + d.spread.text() +
       " (max minus min). ";
  p += "Over the " + std::to_string(grid.rows.size() - 1) + " points of the grid the most paper-like (rule Y4) is floor " +
       grid.text(best, "floor") + ", $\\gamma = " + grid.text(best, "gamma") + "$, with " + grid.text(best, "reproduced") +
       " of " + std::to_string(claims) + " claims reproduced against " + grid.text(defaults, "reproduced") +
       " at the defaults (exploratory, seeds " + grid.text(best, "seeds") + ")";
  if (best != defaults)
    p += "; there the greedy probability is " + b.pGreedy.text() + " and the agents take " + b.ratio.text() +
         " times the shortest path after the change";
  p += ". On the fresh seeds " + grid.text(confirm, "seeds") + ", declared in the plan before the study ran, the same point "
       "reproduces " + grid.text(confirm, "reproduced") + " (confirmatory). ";
  p += "By rule Y4 (greedy probability below 0.9 at the defaults, higher at the most paper-like point) the "
       "explanation holds for " + std::to_string(holds.size()) + " of the " + std::to_string(d.pGreedyOf.size()) +
       " (scenario, agent) pairs whose floor the grid varies";
  if (!holds.empty()) {
    std::string list;
    for (std::size_t i = 0; i < holds.size(); ++i) list += (i ? ", " : "") + holds[i];
    p += " (" + escape(list) + ")";
  }
  p += ".";
  out.defs += define("mech", "paragraph", p);

  // The heat maps: panel 1 the reproduced claims; then one per (scenario, floor agent), the
  // post-change steps over the shortest path.
  struct Panel {
    std::string title;
    std::map<std::string, std::size_t> rowOfPoint;  // point -> pairs row (empty: the grid counts)
  };
  std::vector<Panel> panels{{"claims reproduced", {}}};
  const auto firstPoint = grid.text(0, "point");
  for (const auto& [key, row] : floorAgentRows(pairs, firstPoint, "post")) {
    (void)row;
    Panel panel{key.first + " " + key.second, {}};
    for (std::size_t g = 0; g < grid.rows.size(); ++g) {
      if (g == confirm) continue;
      const auto rows = floorAgentRows(pairs, grid.text(g, "point"), "post");
      const auto it = rows.find(key);
      if (it == rows.end()) throw InputError(pairs.path + ": no row for " + key.first + " " + key.second + " at " + grid.text(g, "point"));
      panel.rowOfPoint[grid.text(g, "point")] = it->second;
    }
    panels.push_back(std::move(panel));
  }
  out.heatmap = "panel,x,y,value\n";
  for (std::size_t k = 0; k < panels.size(); ++k)
    for (std::size_t g = 0; g < grid.rows.size(); ++g) {
      if (g == confirm) continue;
      const double v = k == 0 ? grid.number(g, "reproduced")
                              : pairs.number(panels[k].rowOfPoint.at(grid.text(g, "point")), "steps_over_shortest");
      out.heatmap += std::to_string(k + 1) + "," + std::to_string(at(floors, grid.text(g, "floor"))) + "," +
                     std::to_string(at(gammas, grid.text(g, "gamma"))) + "," + number(v, 3) + "\n";
    }
  std::string gp = "# Written by `twofacets mechanism tex`: the heat maps' panels and axes.\n";
  gp += "npanels = " + std::to_string(panels.size()) + "\nnfloors = " + std::to_string(floors.size()) +
        "\nngammas = " + std::to_string(gammas.size()) + "\narray ptitle[" + std::to_string(panels.size()) + "]\n";
  for (std::size_t k = 0; k < panels.size(); ++k) gp += "ptitle[" + std::to_string(k + 1) + "] = " + gnuplotString(escape(panels[k].title)) + "\n";
  gp += "set xtics (";
  for (std::size_t i = 0; i < floors.size(); ++i) gp += (i ? ", " : "") + std::string("'") + floors[i] + "' " + std::to_string(i);
  gp += ")\nset ytics (";
  for (std::size_t i = 0; i < gammas.size(); ++i) gp += (i ? ", " : "") + std::string("'") + gammas[i] + "' " + std::to_string(i);
  gp += ")\nclaims_max = " + std::to_string(claims) + "\n";
  out.panels = gp;
  return out;
}

}  // namespace twofacets::tex
