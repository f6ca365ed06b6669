#include "claims/views_tex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "claims/verdict.hpp"
#include "core/error.hpp"
#include "io/json_seal.hpp"
#include "io/latex.hpp"
#include "io/number.hpp"

namespace twofacets::claims {
namespace {

using nlohmann::ordered_json;
using tex::escape;

double cellOrNan(const CsvTable& t, std::size_t r, const char* column) {
  return t.text(r, column).empty() ? std::numeric_limits<double>::quiet_NaN() : t.number(r, column);
}

double jsonNumber(const ordered_json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string estimandWords(const std::string& estimand) {
  if (estimand == "rmst") return "restricted mean time";
  if (estimand == "share") return "mean share";
  return "mean";
}

// The previous rule's effect, named by its test: a median or Hodges-Lehmann-type location for the
// rank tests, the mean for welch and t (claim.hpp previousEffect).
std::string previousStatisticWords(const std::string& test) {
  return test == "mann-whitney" || test == "wilcoxon" ? "median" : "mean";
}

// A string for a gnuplot single-quoted literal (which knows no escapes but '' for ').
std::string gnuplotQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string verdictChangeReason(const CsvTable& verdicts, std::size_t r, double margin) {
  const std::string test = verdicts.text(r, "test"), previousTest = verdicts.text(r, "previous_test");
  const std::string verdict = verdicts.text(r, "verdict");
  const std::string effect = tex::number(cellOrNan(verdicts, r, "effect"));
  const std::string before = tex::number(cellOrNan(verdicts, r, "previous_effect"));
  std::string why;
  if (test != previousTest)
    why = "tested on the " + estimandWords(verdicts.text(r, "estimand")) + " by " + escape(test) + " (was the " +
          previousStatisticWords(previousTest) + " by " + escape(previousTest) + "): effect " + before + " $\\to$ " +
          effect;
  else
    why = "same statistic (" + escape(test) + "), effect " + effect;
  why += "; ";
  const std::string m = tex::number(margin);
  const std::string pBeyond = tex::pValue(verdicts.number(r, "p_adjusted"));
  if (verdict == "not_estimable") {
    why += "not estimable: " + escape(verdicts.text(r, "reason"));
  } else if (verdict == "reproduced") {
    why += "beyond the margin " + m + " at $p_\\text{adj}$ = " + pBeyond;
    if (verdicts.text(r, "previous_verdict") == "not_reproduced")
      why += " (the previous 95\\% interval [" + tex::number(cellOrNan(verdicts, r, "previous_ci_low")) + ", " +
             tex::number(cellOrNan(verdicts, r, "previous_ci_high")) + "] did not clear it)";
  } else if (verdict == "below_margin") {
    why += "short of the margin " + m + " at $p_\\text{adj}$ = " + tex::pValue(verdicts.number(r, "p_short_adjusted"));
  } else if (verdict == "contradicted") {
    why += "the opposite direction at $p_\\text{adj}$ = " + tex::pValue(verdicts.number(r, "p_opposite_adjusted"));
  } else {
    why += "no adjusted test rejects (margin " + m + ": beyond " + pBeyond + ", short " +
           tex::pValue(verdicts.number(r, "p_short_adjusted")) + ")";
  }
  if (verdicts.text(r, "previous_verdict") == "reproduced" && verdict != "reproduced")
    why += "; before, the zero null at $p_\\text{adj}$ = " + tex::pValue(verdicts.number(r, "previous_p_adjusted")) +
           " and an unadjusted 95\\% interval [" + tex::number(cellOrNan(verdicts, r, "previous_ci_low")) + ", " +
           tex::number(cellOrNan(verdicts, r, "previous_ci_high")) + "] against the margin";
  return why;
}

ViewsTex claimsViewsTex(const ClaimsFile& claims, const CsvTable& verdicts, std::string_view csvInputs,
                        std::string_view json, const std::string& jsonPath) {
  const ordered_json doc = unsealJson(json, jsonPath);
  if (!doc.contains("inputs_sha256") || !doc.at("inputs_sha256").is_string() ||
      doc.at("inputs_sha256").get<std::string>() != csvInputs)
    throw InputError(jsonPath + ": not the sidecar of " + verdicts.path +
                     " (its inputs_sha256 differs from the CSV seal's inputs: made by another evaluation)");
  std::map<std::string, double> margins;
  for (const auto& c : claims.claims) margins[c.id] = c.minEffect;

  ViewsTex out;
  // The verdict-change table: a change is a change of class (reproduced, not reproduced,
  // inconclusive: the previous rule's three words; below_margin and contradicted are classes of
  // not reproduced, not_estimable of inconclusive), so a refinement of a word is not listed as one.
  int changed = 0, kept = 0;
  std::map<std::string, int> moves;
  for (std::size_t r = 0; r < verdicts.rows.size(); ++r) {
    const std::string id = verdicts.text(r, "claim"), previous = verdicts.text(r, "previous_verdict");
    if (previous.empty())
      throw InputError(verdicts.where(r) + ": claim " + id +
                       " has no previous verdict (claims run without the previous rule): the report's table of changed "
                       "verdicts needs it");
    const auto margin = margins.find(id);
    if (margin == margins.end()) throw InputError(verdicts.where(r) + ": claim " + id + " is not in " + claims.path);
    const std::string verdict = verdicts.text(r, "verdict");
    if (threeWayClass(verdict) == previous) {
      ++kept;
      continue;
    }
    ++changed;
    ++moves[previous + "-" + verdict];
    auto words = [](std::string v) {
      for (char& c : v)
        if (c == '_') c = ' ';
      return v;
    };
    out.changes += escape(id) + " & " + escape(verdicts.text(r, "family")) + " & " + words(previous) + " & " +
                   words(verdict) + " & " + verdictChangeReason(verdicts, r, margin->second) + " \\\\\n";
  }
  out.defs += tex::define("changes", "changed", std::to_string(changed));
  out.defs += tex::define("changes", "kept", std::to_string(kept));
  out.defs += tex::define("changes", "claims", std::to_string(changed + kept));

  // The panels: one per claim with aggregate views, in claims.json's order.
  if (!doc.contains("claims") || !doc.at("claims").is_array()) throw InputError(jsonPath + ": no claims array");
  std::string data = "panel,group,x,y\n";
  std::string titles, kinds, groups, labels, thresholds, ranges;
  int panel = 0;
  for (const auto& c : doc.at("claims")) {
    if (!c.contains("aggregate_views")) continue;
    const auto& v = c.at("aggregate_views");
    ++panel;
    const std::string k = std::to_string(panel);
    const std::string id = c.at("id").get<std::string>();
    const bool km = v.contains("kaplan_meier");
    const auto& g = c.at("groups");
    titles += "ptitle[" + k + "] = " + gnuplotQuoted(escape(id)) + "\n";
    kinds += "pkind[" + k + "] = " + (km ? "1" : "2") + "\n";
    groups += "pgroups[" + k + "] = " + std::to_string(g.size()) + "\n";
    const double threshold = c.contains("threshold") ? jsonNumber(c.at("threshold")) : std::nan("");
    thresholds += "pthreshold[" + k + "] = " + (std::isfinite(threshold) ? formatDouble(threshold) : "NaN") + "\n";
    for (std::size_t i = 0; i < g.size() && i < 2; ++i)
      labels += "glabel[" + std::to_string(2 * (panel - 1) + static_cast<int>(i) + 1) +
                "] = " + gnuplotQuoted(escape(g[i].at("agent").get<std::string>())) + "\n";
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
    auto row = [&](std::size_t group, double x, double y) {
      data += k + "," + std::to_string(group + 1) + "," + formatFinite(x) + "," + formatFinite(y) + "\n";
      if (std::isfinite(x)) xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    };
    if (km) {
      // S(t) from the window's first epoch (no seed adapts before it) to the horizon, drawn as steps.
      const double start = jsonNumber(c.at("windows").at(0).at(0)), horizon = jsonNumber(c.at("horizon"));
      const auto& curves = v.at("kaplan_meier");
      for (std::size_t i = 0; i < curves.size(); ++i) {
        double s = 1.0;
        row(i, start, s);
        for (const auto& p : curves[i].at("points")) {
          s = jsonNumber(p.at(3));
          row(i, jsonNumber(p.at(0)), s);
        }
        row(i, horizon, s);
      }
    } else {
      const auto& quantiles = v.at("quantiles").at("values");
      for (std::size_t i = 0; i < quantiles.size(); ++i) {
        const auto& q = quantiles[i];
        for (std::size_t j = 0; j < q.size(); ++j)
          row(i, jsonNumber(q[j]), static_cast<double>(j) / static_cast<double>(q.size() - 1));
      }
    }
    if (std::isfinite(threshold)) xmin = std::min(xmin, threshold), xmax = std::max(xmax, threshold);
    if (!(xmax > xmin)) {  // a point mass (or no value): a unit-wide range around it
      const double at = std::isfinite(xmin) ? xmin : 0.0;
      xmin = at - 0.5, xmax = at + 0.5;
    }
    ranges += "pxmin[" + k + "] = " + formatDouble(xmin) + "\npxmax[" + k + "] = " + formatDouble(xmax) + "\n";
  }
  if (panel == 0)
    throw InputError(jsonPath + ": no claim has aggregate views (claims run with --no-mde): the report's panels need them");
  const std::string n = std::to_string(panel);
  out.panels = "# Written by twofacets tex claims from " + jsonPath + ": one panel per claim.\n";
  out.panels += "npanels = " + n + "\narray ptitle[" + n + "]\narray pkind[" + n + "]\narray pgroups[" + n +
                "]\narray pthreshold[" + n + "]\narray pxmin[" + n + "]\narray pxmax[" + n + "]\narray glabel[" + std::to_string(2 * panel) + "]\n";
  out.panels += titles + kinds + groups + thresholds + ranges + labels;
  out.data = std::move(data);
  out.defs += tex::define("changes", "panels", n);
  return out;
}

}  // namespace twofacets::claims
