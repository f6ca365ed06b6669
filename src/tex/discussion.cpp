#include "tex/discussion.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "claims/verdict.hpp"
#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "io/toml_table.hpp"
#include "tex/claims_table.hpp"
#include "io/latex.hpp"

namespace twofacets::tex {
namespace {

bool alphanumeric(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) != 0; });
}

// claim -> verdict of the rows of `t` whose `readingColumn` is `reading` (all rows if empty).
std::map<std::string, std::string> verdictsOf(const CsvTable& t, const std::string& verdictColumn,
                                              const std::string& reading = "") {
  std::map<std::string, std::string> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (reading.empty() || t.text(r, "reading") == reading) out[t.text(r, "claim")] = t.text(r, verdictColumn);
  return out;
}

std::string mark(const std::map<std::string, std::string>& verdicts, const std::string& claim, const std::string& file) {
  const auto it = verdicts.find(claim);
  if (it == verdicts.end()) throw InputError(file + ": no verdict for claim " + claim);
  const std::string& v = it->second;
  const std::string three = claims::threeWayClass(v);  // the five-way verdicts, as the facets count them
  const char* letter = three == "reproduced" ? "R" : three == "not_reproduced" ? "N" : three == "inconclusive" ? "I" : nullptr;
  if (!letter) throw InputError(file + ": claim " + claim + ": verdict '" + v + "'");
  return "\\tfverdict{" + v + "}{" + letter + "}";
}

}  // namespace

std::vector<Facet> readFacets(const std::string& path) {
  const toml::value root = parseTomlFile(path, path + ": cannot open facets file");
  const TomlTable t{root, path, "the facets file"};
  t.allowOnly({"facet"});
  std::vector<Facet> out;
  std::set<std::string> ids, seen;
  for (const auto* v : t.tables("facet")) {
    const TomlTable f{*v, path, "[[facet]]"};
    f.allowOnly({"id", "title", "thesis", "claims"});
    Facet x{f.text("id"), f.text("title"), f.text("thesis"), {}};
    if (!alphanumeric(x.id)) f.fail(f.get("id"), "facet id '" + x.id + "' must be letters and digits");
    if (!ids.insert(x.id).second) f.fail(f.get("id"), "facet id '" + x.id + "' is used twice");
    for (const auto& [claim, at] : f.texts("claims", false)) {
      if (!seen.insert(claim).second) f.fail(*at, "claim " + claim + " is in two facets");
      x.claims.push_back(claim);
    }
    out.push_back(std::move(x));
  }
  if (out.empty()) t.fail(root, "the facets file needs at least one [[facet]]");
  return out;
}

DiscussionTex discussionTex(const std::vector<Facet>& facets, const std::string& facetsFile, const CsvTable& allClaims,
                            const std::optional<CsvTable>& confirm, const std::optional<CsvTable>& shares) {
  // The facets are those of the paper's thesis: the paper's family of claims only.
  const CsvTable claims = familyRows(allClaims, twofacets::claims::kPaperFamily);
  const auto atDefaults = verdictsOf(claims, "verdict");
  std::set<std::string> grouped;
  for (const auto& f : facets) grouped.insert(f.claims.begin(), f.claims.end());
  for (const auto& [claim, verdict] : atDefaults)
    if (!grouped.count(claim)) throw InputError(facetsFile + ": claim " + claim + " of " + claims.path + " is in no facet");
  std::map<std::string, std::string> fresh, best;
  if (confirm) {
    fresh = verdictsOf(*confirm, "confirmatory", "default");
    best = verdictsOf(*confirm, "confirmatory", "best");
  }
  std::map<std::string, double> share;
  if (shares)
    for (std::size_t r = 0; r < shares->rows.size(); ++r) share[shares->text(r, "claim")] = shares->number(r, "share");

  DiscussionTex out;
  struct Counts {
    int claims = 0, atDefaults = 0, notReproduced = 0, fresh = 0, best = 0;
    double shareSum = 0;
  } total;
  for (const auto& f : facets) {
    Counts c;
    out.table += "\\multicolumn{5}{@{}l}{\\textit{" + escape(f.title) + "}}\\\\\n";
    for (const auto& claim : f.claims) {
      if (!atDefaults.count(claim)) throw InputError(facetsFile + ": claim " + claim + " is not in " + claims.path);
      ++c.claims;
      c.atDefaults += atDefaults.at(claim) == "reproduced";
      c.notReproduced += atDefaults.at(claim) == "not_reproduced";
      std::string row = escape(claim) + " & " + mark(atDefaults, claim, claims.path);
      if (confirm) {
        row += " & " + mark(fresh, claim, confirm->path) + " & " + mark(best, claim, confirm->path);
        c.fresh += fresh.at(claim) == "reproduced";
        c.best += best.at(claim) == "reproduced";
      } else {
        row += " & -- & --";
      }
      if (shares) {
        if (!share.count(claim)) throw InputError(shares->path + ": no share for claim " + claim);
        row += " & " + number(share.at(claim), 2);
        c.shareSum += share.at(claim);
      } else {
        row += " & --";
      }
      out.table += row + "\\\\\n";
    }
    const std::string p = f.id + "-";
    out.defs += define("disc", p + "title", escape(f.title)) + define("disc", p + "thesis", escape(f.thesis)) +
                define("disc", p + "claims", std::to_string(c.claims)) +
                define("disc", p + "default", std::to_string(c.atDefaults)) +
                define("disc", p + "notrep", std::to_string(c.notReproduced));
    if (confirm)
      out.defs += define("disc", p + "fresh", std::to_string(c.fresh)) + define("disc", p + "best", std::to_string(c.best));
    if (shares) out.defs += define("disc", p + "triples", number(c.shareSum / c.claims, 2));
    total.claims += c.claims;
    total.atDefaults += c.atDefaults;
    total.notReproduced += c.notReproduced;
    total.fresh += c.fresh;
    total.best += c.best;
  }
  out.defs += define("disc", "total-claims", std::to_string(total.claims)) +
              define("disc", "total-default", std::to_string(total.atDefaults)) +
              define("disc", "total-notrep", std::to_string(total.notReproduced));
  if (confirm)
    out.defs += define("disc", "total-fresh", std::to_string(total.fresh)) +
                define("disc", "total-best", std::to_string(total.best));
  return out;
}

}  // namespace twofacets::tex
