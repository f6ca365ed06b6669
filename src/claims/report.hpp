#pragma once
// What `twofacets claims` and `twofacets aa` write: a CSV (one row per claim) and, for claims,
// a JSON sidecar with everything the verdict rests on. Numbers use the shortest text that reads
// back to the same double, and nothing depends on the time or the thread count, so the files
// are byte-identical between runs.
#include <string>
#include <vector>

#include "claims/aa.hpp"
#include "claims/evaluate.hpp"

namespace twofacets::claims {

inline constexpr const char* kClaimsHeader =
    "claim,statement,family,role,estimand,unit,pairing,test,verdict,reason,p_value,p_adjusted,p_short_adjusted,"
    "p_opposite_adjusted,effect,ci_low,ci_high,ci_level_claimed,ci_level_other,n_seeds,event_share_a,event_share_b,"
    "power,alternative,mde,paper_effect,informative,previous_verdict,previous_test,previous_p_adjusted,"
    "previous_effect,previous_ci_low,previous_ci_high";
// One row per claim (spec/claims.md "Verdicts"): family (Holm runs within it); role
// (confirmatory or exploratory); estimand, unit,
// pairing, test; verdict (reproduced, below_margin, contradicted, inconclusive, not_estimable)
// and reason (why not estimable); p_value: the margin test's (H1 beyond the margin in the
// claimed direction), p_adjusted its Holm-adjusted value, p_short_adjusted and
// p_opposite_adjusted the other two tests'; effect and its interval [ci_low, ci_high], whose
// claimed-direction end is the one-sided bound at confidence ci_level_claimed and the other end
// at ci_level_other (Holm's levels of the two margin tests); n_seeds: the first group's units;
// event_share_a/_b: estimand rmst, the share of units with the event by the horizon; power: of
// the whole rule at `alternative` (the paper's effect, or the stated alternative where the paper
// gives none: paper_effect is the same number), mde: the whole rule's minimal detectable effect,
// both blank when not computed (not estimable); informative: yes / no (MDE below the paper's
// effect) for a claim neither reproduced nor not estimable, n/a otherwise; previous_*: the
// previous rule's verdict on the same data (blank when not computed).
// Both sealed (core/seal.hpp, core/json_seal.hpp) with evaluationInputs: the files as written.
std::string claimsCsv(const Evaluation& ev);
std::string claimsJson(const Evaluation& ev);
// The hash of what the verdicts rest on: the claims file (and the families kept, if not all),
// the root seed, the power replicates and the SHA-256 of every epochs.csv and steps.csv read
// (by content, not by path).
std::string evaluationInputs(const Evaluation& ev);

struct AaRow {
  const Claim* claim;
  std::string agent;
  AaOutcome outcome;
};
inline constexpr const char* kAaHeader =
    "claim,agent,estimand,test,direction,boundary,n_per_half,repeats,alpha,rejections,not_estimable,rejection_rate,"
    "cp_low,cp_high,p_exact,flag";
// The A-vs-A check of each claim through its rule (aa.hpp): the test of its two-sample form,
// the split moved to `boundary` (the margin), false reproductions at alpha, the Clopper-Pearson
// 95% interval of their rate, the exact two-sided binomial p against alpha, and the flag (ok,
// liberal, conservative, cannot_reject).
// Sealed with `inputs` (aa_command.cpp: the claims file, root seed, repeats and epochs.csv hashes).
std::string aaCsv(const std::vector<AaRow>& rows, double alpha, const std::string& inputs);

// "x.csv" -> "x.json"; any other name gets ".json" appended.
std::string sidecarPath(const std::string& csvPath);

}  // namespace twofacets::claims
