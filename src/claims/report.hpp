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
    "claim,statement,verdict,statistic,p_value,p_adjusted,effect,ci_low,ci_high,n_seeds,power,alternative,mde,"
    "paper_effect,informative,family";
// family: the claim's family (Holm runs within it). power: at the stated alternative; alternative, mde and paper_effect are true effects on the
// effect's scale (signed, from 0); informative: yes / no (MDE below the paper's effect) for a
// claim not reproduced or inconclusive, n/a for a reproduced one (spec/claims.md).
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
    "claim,agent,test,direction,n_per_half,repeats,alpha,rejections,rejection_rate,se,bound,within_bound,"
    "cp_low,cp_high";
// Sealed with `inputs` (aa_command.cpp: the claims file, root seed, repeats and epochs.csv hashes).
std::string aaCsv(const std::vector<AaRow>& rows, double alpha, const std::string& inputs);

// "x.csv" -> "x.json"; any other name gets ".json" appended.
std::string sidecarPath(const std::string& csvPath);

}  // namespace twofacets::claims
