#pragma once
// Item 6 of issue 4: the whole claims family under the defaults, under each alternative reading
// of the ambiguity register one at a time, and under the combination of readings that
// reproduces the most claims (a post hoc, exploratory search: docs/studies/sensitivity.md).
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "studies/point.hpp"
#include "studies/sensitivity/plan.hpp"

namespace twofacets::study {

struct ReadingResult {
  std::string id, ambiguity, label;
  std::vector<std::string> sets;
  std::vector<ClaimRow> rows;
  VerdictCounts counts;
};

// One step of the search: the combination tried, its count, whether it was kept.
struct SearchStep {
  std::string added;  // the reading tried on top of the current combination
  std::vector<std::string> sets;
  int reproduced = 0;
  bool kept = false;
  std::string note;   // why it was skipped or kept
};

struct SensitivityResult {
  std::vector<ReadingResult> rows;  // default, the readings in file order, best
  std::vector<SearchStep> search;
  // Y1a: default, the search's candidates (in the search's order), best, each run again on the
  // plan's confirmation seeds; rows[i] of `confirmed` has the id of its exploratory row.
  std::vector<ReadingResult> confirmed;
  SeedRange confirmSeeds;
};

// Runs (or finds) every point under OUT: OUT/default, OUT/<reading>, OUT/search/<k>-<id>,
// OUT/best, OUT/confirm/<id>; then writes OUT/readings.csv, verdicts.csv, table.csv, search.csv,
// confirm.csv, confirm-verdicts.csv, manifest.json.
//
// The search (spec/algorithms.md Y1): candidates are the readings that reproduce more claims
// than the defaults, ordered by that count (more first; ties in file order). The combination
// starts as the first candidate; each further candidate that sets none of the combination's
// keys is added if the combination with it reproduces strictly more claims. "best" is the
// final combination (the defaults if there is no candidate).
//
// The confirmation (Y1a): the defaults, every candidate and "best" are run again on
// `confirmSeeds`, which must not overlap ctx.seeds (InputError otherwise), and evaluated with
// the same claims; only these verdicts test a reading the search singled out.
SensitivityResult runSensitivity(const StudyContext& ctx, const SensitivityPlan& plan, const claims::ClaimsFile& claims,
                                 const std::string& out, const StudyReporter& reporter, SeedRange confirmSeeds);

inline constexpr const char* kReadingsHeader = "reading,ambiguity,label,settings,reproduced,not_reproduced,inconclusive";
inline constexpr const char* kVerdictsHeader = "claim,reading,verdict,effect,ci_low,ci_high,p_adjusted";
inline constexpr const char* kConfirmHeader =
    "reading,settings,seeds,exploratory_reproduced,reproduced,not_reproduced,inconclusive";
inline constexpr const char* kConfirmVerdictsHeader =
    "claim,reading,exploratory,confirmatory,effect,ci_low,ci_high,p_adjusted";
inline constexpr const char* kPostHocNote =
    "The 'best' combination is chosen after seeing the results (post hoc): it is exploratory, not a confirmatory "
    "reproduction; only the 'default' row tests the pre-registered claims as registered, and confirm.csv tests "
    "the readings the search singled out again on seeds disjoint from those that chose them.";

std::string readingsCsv(const SensitivityResult& r);
std::string verdictsCsv(const SensitivityResult& r);
std::string tableCsv(const SensitivityResult& r);
std::string confirmCsv(const SensitivityResult& r);
std::string confirmVerdictsCsv(const SensitivityResult& r);

}  // namespace twofacets::study
