#pragma once
// The report's parts that show what the claims engine did to each claim (issue 21): the table of
// verdicts the new rule changed against the previous rule's on the same data (claims.csv's
// previous_* columns: the previous rule is kept as a function, claims/evaluate.hpp PreviousRule,
// and run on the same per-seed values), and the per-claim panels of the per-seed distributions:
// Kaplan-Meier curves for every censored time (estimand rmst), empirical distribution functions
// for the others (claims.json's aggregate_views).
#include <string>
#include <string_view>

#include "claims/claims_file.hpp"
#include "io/csv_table.hpp"

namespace twofacets::claims {

struct ViewsTex {
  std::string defs;     // \tfdef{changes}{...}: counts of changed and kept verdicts, the panels' count
  std::string changes;  // rows of the verdict-change table: claim & family & old & new & why
  std::string data;     // fig/claims-views.csv body: panel,group,x,y (sealed by the caller)
  std::string panels;   // fig/claims-views-panels.gp: npanels, ptitle[k], pkind[k], pgroups[k], pthreshold[k],
                        // pxmin[k], pxmax[k], glabel[2(k-1)+g]
};

// `verdicts` is claims.csv (every family it holds); `json` the text of its sidecar claims.json,
// whose inputs_sha256 must equal `csvInputs` (the CSV seal's inputs: both from one evaluation).
// The claims file gives the margins quoted in the reasons. A claims.csv without the previous
// rule's columns filled, or a claims.json without aggregate views, is an InputError naming the
// file: the report promises both.
ViewsTex claimsViewsTex(const ClaimsFile& claims, const CsvTable& verdicts, std::string_view csvInputs,
                        std::string_view json, const std::string& jsonPath);

// Why a verdict changed, in one line: the statistic (estimand and test, before and now, and the
// effect) and the decision of the new rule (which adjusted test rejected, or why none could).
// Cells of claims.csv by name; `margin` the claim's min_effect.
std::string verdictChangeReason(const CsvTable& verdicts, std::size_t row, double margin);

}  // namespace twofacets::claims
