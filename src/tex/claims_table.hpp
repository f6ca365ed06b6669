#pragma once
// The report's claims table: the verdicts of `twofacets claims` (claims.csv) joined with the
// pre-registered claims (spec/claims.toml: the paper's sentence, section, figure, direction,
// minimum effect) and, if given, the A-vs-A calibration of each claim's test (aa.csv).
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "io/csv_table.hpp"

namespace twofacets::tex {

struct ClaimsTex {
  std::string defs;   // \tfdef{verdict}{C1}{...}, effect, interval, p, power, alternative, mde, paper, informative, counts
  std::string table;  // the longtable rows, two per claim (numbers, then the sentences)
  std::string aa;     // the A-vs-A table rows ("" without aa.csv)
};

// Every claim of `claims` must have exactly one row in `verdicts` and no row may name another
// claim (InputError otherwise): the table can then not silently drop or invent a claim.
ClaimsTex claimsTex(const claims::ClaimsFile& claims, const CsvTable& verdicts, const CsvTable* aa);

// The rows of claims.csv of one family (its family column); a table without that column (older
// claims.csv, hand-made tables) holds the paper's family only.
CsvTable familyRows(const CsvTable& verdicts, const std::string& family);

// The rows of the textbook family's table (GEN/claims-textbook-table.tex): per claim of
// `textbook` (a ClaimsFile of that family), its numbers as in the paper's table, then the
// textbook's statement. `verdicts` must hold every one of them, or none (then one row says the
// family was not evaluated); a row of the family that is not in `textbook` is an InputError.
std::string textbookTableTex(const claims::ClaimsFile& textbook, const CsvTable& verdicts);

// "reproduced" -> "reproduced", "not_reproduced" -> "not reproduced": the words the PDF shows.
std::string verdictWords(const std::string& verdict);

// \tfdef{<group>}{<v>}{count} for each of the five verdicts (reproduced, below_margin,
// contradicted, inconclusive, not_estimable), {<group>}{not_reproduced} (below_margin plus
// contradicted) and {<group>}{claims}: the counts every study's text uses (issue 21 item 2). An
// unknown verdict is an InputError.
std::string verdictCountDefs(const std::string& group, const std::vector<std::string>& verdicts);

}  // namespace twofacets::tex
