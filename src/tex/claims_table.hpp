#pragma once
// The report's claims table: the verdicts of `twofacets claims` (claims.csv) joined with the
// pre-registered claims (spec/claims.toml: the paper's sentence, section, figure, direction,
// minimum effect) and, if given, the A-vs-A calibration of each claim's test (aa.csv).
#include <string>

#include "claims/claim.hpp"
#include "tex/csv_table.hpp"

namespace twofacets::tex {

struct ClaimsTex {
  std::string defs;   // \tfdef{verdict}{C1}{...}, effect, interval, p, power, alternative, mde, paper, informative, counts
  std::string table;  // the longtable rows, two per claim (numbers, then the sentences)
  std::string aa;     // the A-vs-A table rows ("" without aa.csv)
};

// Every claim of `claims` must have exactly one row in `verdicts` and no row may name another
// claim (InputError otherwise): the table can then not silently drop or invent a claim.
ClaimsTex claimsTex(const claims::ClaimsFile& claims, const CsvTable& verdicts, const CsvTable* aa);

// "reproduced" -> "reproduced", "not_reproduced" -> "not reproduced": the words the PDF shows.
std::string verdictWords(const std::string& verdict);

}  // namespace twofacets::tex
