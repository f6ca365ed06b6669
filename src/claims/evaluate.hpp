#pragma once
// The whole claims evaluation: per-seed summaries from the results folder, each claim's test,
// effect and stratified bootstrap interval, power, Holm over the family, and the verdicts.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "claims/significance.hpp"
#include "claims/epochs_table.hpp"
#include "claims/steps_table.hpp"
#include "claims/power.hpp"
#include "claims/verdict.hpp"
#include "stats/bootstrap.hpp"

namespace twofacets::claims {

// The results files a family reads, each read once: path -> table. A claim on time steps
// (onTimeSteps) reads <scenario>/<agent>/steps.csv, any other <scenario>/<agent>/epochs.csv.
class TableCache {
 public:
  explicit TableCache(std::string resultsDir) : dir_(std::move(resultsDir)) {}
  const EpochTable& get(const std::string& scenario, const std::string& agent);
  const StepTable& getSteps(const std::string& scenario, const std::string& agent);
  // Reads every claim's files not read yet, `threads` at a time (errors: the first claim's).
  void preload(const std::vector<Claim>& claims, int threads);
  std::map<std::string, std::string> hashes() const;  // path -> sha256, of every file read (both kinds)
  // A table computed in memory (src/study), served as if read from dir/<scenario>/<agent>.
  void put(EpochTable table);
  const std::string& dir() const { return dir_; }
 private:
  std::string dir_;
  std::map<std::string, EpochTable> tables_;
  std::map<std::string, StepTable> stepTables_;
};

struct GroupSummary {
  std::string agent;
  std::string file;
  std::vector<std::uint64_t> seeds;
  std::vector<double> values;  // the per-seed summaries, in seed order
  double mean = 0.0, median = 0.0, iqm = 0.0;
};

// The claim's groups (one per agent), with identical seed sets for compare claims: a missing
// file or differing seeds is a one-line InputError.
std::vector<GroupSummary> claimGroups(const Claim& claim, TableCache& cache);

struct ClaimResult {
  Claim claim;
  std::vector<GroupSummary> groups;
  TestOutcome test;
  double effect = 0.0;
  stats::BootstrapInterval ci;
  double pAdjusted = 1.0;
  Verdict verdict = Verdict::inconclusive;
  PowerAnalysis power;  // at the stated alternative, and the MDE (spec/claims.md)
  // The paper's effect on the effect's scale: claim.paperEffect, or the stated alternative
  // where the paper gives only a direction; and whether a claim that is not reproduced is
  // informative about it (MDE strictly below it in the claimed direction).
  double paperEffect = 0.0;
  bool paperEffectStated = false;
};

// "yes" / "no" for a claim not reproduced or inconclusive ("not computed" without an MDE),
// "n/a" for a reproduced one.
const char* informativeText(const ClaimResult& r);

struct EvaluateOptions {
  std::uint64_t rootSeed = 0;
  std::size_t powerReplicates = 2000;
  bool mde = true;  // false: the power at the stated alternative only (one test per replicate)
  int threads = 1;  // claims run in parallel; every claim has its own streams
};

struct Evaluation {
  ClaimsFile file;
  std::string resultsDir;
  EvaluateOptions options;
  std::vector<ClaimResult> results;     // in the file's order
  std::map<std::string, std::string> inputHashes;  // epochs.csv / steps.csv path -> sha256
};

// Holm's adjustment runs within each family of claims (Claim::family), so that a claim of one
// family never changes another family's adjusted p-values or verdicts.
// Streams (src/core/rng.hpp makeStream): the bootstrap of claim X uses
// makeStream(root, "claims", X, 0), its power simulation makeStream(root, "claims", X, 1).
Evaluation evaluateClaims(const ClaimsFile& file, const std::string& resultsDir, const EvaluateOptions& options);
// The same on tables already in (or still to be read into) `cache`; results_dir is cache.dir().
Evaluation evaluateClaims(const ClaimsFile& file, TableCache& cache, const EvaluateOptions& options);

// The family step: Holm's adjustment of the unadjusted p-values within each Claim::family (in
// the results' order) and the verdicts from the adjusted values. evaluateClaims ends with it;
// a study that builds its claims' groups itself (src/studies/scale) calls it the same way.
void adjustWithinFamilies(std::vector<ClaimResult>& results, const Family& family);

// One claim without the family step (pAdjusted = p, verdict from it); used by evaluateClaims.
ClaimResult evaluateClaim(const Claim& claim, std::vector<GroupSummary> groups, const Family& family,
                          const EvaluateOptions& options);

}  // namespace twofacets::claims
