#include "tex/claims_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "claims/verdict.hpp"
#include "core/error.hpp"
#include "io/latex.hpp"

namespace twofacets::tex {

std::string verdictWords(const std::string& verdict) {
  if (verdict == "reproduced" || verdict == "inconclusive" || verdict == "contradicted") return verdict;
  if (verdict == "not_reproduced") return "not reproduced";
  if (verdict == "below_margin") return "below margin";
  if (verdict == "not_estimable") return "not estimable";
  throw InputError(std::string("verdict '") + verdict +
                   "': expected reproduced, below_margin, contradicted, inconclusive, not_estimable or not_reproduced");
}

std::string verdictCountDefs(const std::string& group, const std::vector<std::string>& verdicts) {
  std::map<std::string, int> counts{{"reproduced", 0},   {"below_margin", 0},  {"contradicted", 0},
                                    {"inconclusive", 0}, {"not_estimable", 0}};
  for (const auto& v : verdicts) {
    const auto it = counts.find(v);
    if (it == counts.end()) throw InputError("verdict '" + v + "': expected one of the five verdicts");
    ++it->second;
  }
  std::string out;
  for (const auto& [verdict, n] : counts) out += define(group, verdict, std::to_string(n));
  out += define(group, "not_reproduced", std::to_string(counts["below_margin"] + counts["contradicted"]));
  out += define(group, "claims", std::to_string(verdicts.size()));
  return out;
}

namespace {

// The verdict with its colour (report.tex defines \tfverdict{word}{text}).
std::string verdictCell(const std::string& verdict) {
  return std::string("\\tfverdict{") + verdict + "}{" + verdictWords(verdict) + "}";
}

std::map<std::string, std::size_t> rowsById(const CsvTable& t, const std::string& idColumn) {
  std::map<std::string, std::size_t> rows;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (!rows.emplace(t.text(r, idColumn), r).second)
      throw InputError(t.where(r) + ": claim " + t.text(r, idColumn) + " appears twice");
  return rows;
}

// The alternative hypothesis in words: "effect > 1.3" or "effect < -0.9".
std::string hypothesis(const claims::Claim& c) {
  const double bound = c.direction == claims::Direction::greater ? c.minEffect : -c.minEffect;
  return std::string(c.direction == claims::Direction::greater ? "$>$ " : "$<$ ") + number(bound);
}

// claims.csv's informative column in the table's words: yes, no, "--" for a reproduced claim.
std::string informativeWords(const std::string& where, const std::string& value) {
  if (value == "yes" || value == "no") return value;
  if (value == "n/a") return "--";
  if (value == "not computed") return "?";
  throw InputError(where + ": informative '" + value + "': expected yes, no, n/a or not computed");
}

ClaimsTex claimsTexFrom(const claims::ClaimsFile& claims, const CsvTable& verdicts, const CsvTable* aa,
                        const std::string& source);

}  // namespace

CsvTable familyRows(const CsvTable& verdicts, const std::string& family) {
  CsvTable out = verdicts;
  out.rows.clear();
  const bool hasColumn = std::find(verdicts.header.begin(), verdicts.header.end(), "family") != verdicts.header.end();
  if (!hasColumn) {
    if (family == claims::kPaperFamily) out.rows = verdicts.rows;
    return out;
  }
  // Line numbers in messages stay those of the file: where() counts rows, so keep a map.
  for (std::size_t r = 0; r < verdicts.rows.size(); ++r)
    if (verdicts.text(r, "family") == family) out.rows.push_back(verdicts.rows[r]);
  return out;
}

std::string textbookTableTex(const claims::ClaimsFile& textbook, const CsvTable& verdicts) {
  const CsvTable rows = familyRows(verdicts, claims::kTextbookFamily);
  if (rows.rows.empty())
    return "\\multicolumn{10}{@{}p{\\linewidth}@{}}{\\small\\emph{The textbook's claims were not evaluated: " +
           escape(verdicts.path) + " holds no row of the family " + claims::kTextbookFamily + ".}}\\\\\n";
  return claimsTexFrom(textbook, rows, nullptr, "Textbook").table;
}

ClaimsTex claimsTex(const claims::ClaimsFile& claims, const CsvTable& verdicts, const CsvTable* aa) {
  return claimsTexFrom(claims, verdicts, aa, "Paper");
}

namespace {

ClaimsTex claimsTexFrom(const claims::ClaimsFile& claims, const CsvTable& verdicts, const CsvTable* aa,
                        const std::string& source) {
  const auto byId = rowsById(verdicts, "claim");
  for (const auto& [id, row] : byId) {
    bool known = false;
    for (const auto& c : claims.claims) known = known || c.id == id;
    if (!known) throw InputError(verdicts.where(row) + ": claim " + id + " is not in " + claims.path);
  }
  ClaimsTex out;
  std::map<std::string, int> counts{{"reproduced", 0},   {"below_margin", 0},  {"contradicted", 0},
                                    {"inconclusive", 0}, {"not_estimable", 0}, {"not_reproduced", 0}};
  std::size_t seedsMin = 0, seedsMax = 0;
  int informativeCount = 0, uninformativeCount = 0;
  for (const auto& c : claims.claims) {
    const auto it = byId.find(c.id);
    if (it == byId.end()) throw InputError(verdicts.path + ": no row for claim " + c.id + " of " + claims.path);
    const std::size_t r = it->second;
    const std::string verdict = verdicts.text(r, "verdict");
    verdictWords(verdict);  // rejects an unknown verdict
    ++counts[verdict];
    if (claims::threeWayClass(verdict) == "not_reproduced" && verdict != "not_reproduced") ++counts["not_reproduced"];
    const auto seeds = static_cast<std::size_t>(verdicts.number(r, "n_seeds"));
    seedsMin = seedsMin == 0 ? seeds : std::min(seedsMin, seeds);
    seedsMax = std::max(seedsMax, seeds);
    auto blankOr = [&](const char* column) {
      return verdicts.text(r, column).empty() ? std::numeric_limits<double>::quiet_NaN() : verdicts.number(r, column);
    };
    const std::string effect = number(blankOr("effect"));
    const std::string interval = std::string("[") + number(blankOr("ci_low")) + ", " + number(blankOr("ci_high")) + "]";
    const std::string p = pValue(verdicts.number(r, "p_adjusted"));
    // Blank when not computed (a claim that is not estimable has no power and no MDE).
    auto optional = [&](const char* column) {
      return verdicts.text(r, column).empty() ? std::numeric_limits<double>::quiet_NaN() : verdicts.number(r, column);
    };
    const std::string power = number(optional("power"), 2);
    const double mdeValue = optional("mde");
    const std::string mde = std::isinf(mdeValue) ? "none" : number(mdeValue);
    // The paper's effect, marked where the paper gives only a direction and the stated
    // alternative stands in for it (spec/claims.md).
    const std::string paper = number(verdicts.number(r, "paper_effect")) + (c.paperEffect ? "" : "$^\\dagger$");
    const std::string informative = informativeWords(verdicts.where(r), verdicts.text(r, "informative"));
    // The report's sentence counts among the claims not reproduced (below the margin or contradicted).
    if (claims::threeWayClass(verdict) == "not_reproduced") {
      if (informative == "yes") ++informativeCount;
      if (informative == "no") ++uninformativeCount;
    }
    out.defs += define("verdict", c.id, verdictWords(verdict));
    out.defs += define("effect", c.id, effect + " " + interval);
    out.defs += define("padj", c.id, p);
    out.defs += define("power", c.id, power);
    out.defs += define("alternative", c.id, number(verdicts.number(r, "alternative")));
    out.defs += define("mde", c.id, mde);
    out.defs += define("paper", c.id, paper);
    out.defs += define("informative", c.id, informative);
    out.defs += define("statement", c.id, escape(verdicts.text(r, "statement")));
    out.table += c.id + " & " + escape(c.figure) + " & " + verdictCell(verdict) + " & " + effect + " " +
                 interval + " & " + hypothesis(c) + " & " + p + " & " + power + " & " + mde + " & " + paper + " & " +
                 informative + " \\\\*\n";
    out.table += std::string("\\multicolumn{10}{@{}p{\\linewidth}@{}}{\\small\\emph{") + source + ", section " + escape(c.section) +
                 ":} ``" + escapeQuote(c.quote) + "'' \\emph{Tested (" + escape(claims::testName(c.test)) +
                 "):} " + escape(verdicts.text(r, "statement")) + "}\\\\[2pt]\n";
  }
  for (const auto& [verdict, n] : counts) out.defs += define("count", verdict, std::to_string(n));
  out.defs += define("count", "informative", std::to_string(informativeCount));
  out.defs += define("count", "uninformative", std::to_string(uninformativeCount));
  out.defs += define("count", "claims", std::to_string(claims.claims.size()));
  out.defs += define("claims", "seeds", seedsMin == seedsMax ? std::to_string(seedsMin)
                                                             : std::to_string(seedsMin) + "--" + std::to_string(seedsMax));
  out.defs += define("claims", "alpha", number(claims.family.alpha));
  out.defs += define("claims", "bootstrap", std::to_string(claims.family.bootstrap));
  out.defs += define("claims", "confidence", number(100 * claims.family.confidence) + "\\%");
  if (aa != nullptr) {
    int within = 0;
    double worst = 0.0;
    for (std::size_t r = 0; r < aa->rows.size(); ++r) {
      const std::string flag = aa->text(r, "flag");  // ok, liberal, conservative, cannot_reject
      const bool ok = flag == "ok";
      within += ok ? 1 : 0;
      worst = std::max(worst, aa->number(r, "rejection_rate"));
      out.aa += aa->text(r, "claim") + " & " + escape(aa->text(r, "agent")) + " & " + escape(aa->text(r, "test")) +
                " & " + aa->text(r, "n_per_half") + " & " + number(aa->number(r, "rejection_rate")) + " [" +
                number(aa->number(r, "cp_low")) + ", " + number(aa->number(r, "cp_high")) + "] & " +
                pValue(aa->number(r, "p_exact")) + " & " + (ok ? "ok" : "\\textbf{" + escape(flag) + "}") + " \\\\\n";
    }
    out.defs += define("aa", "claims", std::to_string(aa->rows.size()));
    out.defs += define("aa", "within", std::to_string(within));
    out.defs += define("aa", "worst", number(worst));
    if (!aa->rows.empty()) {
      out.defs += define("aa", "repeats", aa->text(0, "repeats"));
      out.defs += define("aa", "alpha", number(aa->number(0, "alpha")));
    }
  }
  return out;
}

}  // namespace

}  // namespace twofacets::tex
