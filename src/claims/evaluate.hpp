#pragma once
// The whole claims evaluation: per-seed summaries from the results folder, each claim's test,
// effect and stratified bootstrap interval, power, Holm over the family, and the verdicts.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "claims/significance.hpp"
#include "claims/epochs_table.hpp"
#include "run/steps_table.hpp"
#include "claims/margin_test.hpp"
#include "claims/rule_power.hpp"
#include "claims/verdict.hpp"
#include "stats/bootstrap.hpp"
#include "stats/kaplan_meier.hpp"

namespace twofacets::claims {

// The results files a family reads, each read once: path -> table. A claim on time steps
// (onTimeSteps) reads <scenario>/<agent>/steps.csv, any other <scenario>/<agent>/epochs.csv.
class TableCache {
 public:
  // `expected`: the identity every file read must have (O6a); empty: integrity only.
  explicit TableCache(std::string resultsDir, ExpectedRuns expected = {})
      : dir_(std::move(resultsDir)), expected_(std::move(expected)) {}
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
  ExpectedRuns expected_;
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

// The previous rule's verdict on the same data (before issue 21: the zero-null test of the claim's
// first registered test, Holm-adjusted, and the 95% stratified bootstrap interval of its effect
// against min_effect), for the report's table of changed verdicts.
struct PreviousRule {
  bool computed = false;
  Test test = Test::welch;
  TestOutcome outcome;
  double effect = 0.0;
  stats::BootstrapInterval ci;
  double pAdjusted = 1.0;
  PreviousVerdict verdict = PreviousVerdict::inconclusive;
};

// rliable's aggregate views of a claim's per-unit summaries (EvaluateOptions::aggregates).
struct AggregateViews {
  bool computed = false;
  // compare claims: P(first agent's unit > second's) with its stratified bootstrap interval.
  double probabilityOfImprovement = std::numeric_limits<double>::quiet_NaN();
  stats::BootstrapInterval improvementCi{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  // per group: the interquartile mean and its percentile bootstrap interval.
  std::vector<double> iqm;
  std::vector<stats::BootstrapInterval> iqmCi;
  // per group: the empirical distribution of the per-unit summaries at kEcdfPoints quantiles
  // (type 7, p = 0, 1/(k-1), ..., 1), the panel a reader compares the groups on.
  std::vector<std::vector<double>> quantiles;
  // estimand rmst, per group: the Kaplan-Meier curve (censored at the horizon).
  std::vector<stats::KaplanMeierCurve> survival;
};
inline constexpr std::size_t kEcdfPoints = 101;

struct ClaimResult {
  Claim claim;  // resolved (resolveStatistic): its estimand, test and pairing stated
  std::vector<GroupSummary> groups;
  Evidence evidence;
  double effect = 0.0;  // evidence.estimate
  // The three one-sided tests (verdict.hpp AdjustedTests), unadjusted and Holm-adjusted.
  double pBeyond = 1.0, pShort = 1.0, pOpposite = 1.0;
  AdjustedTests adjusted;
  double pAdjusted = 1.0;  // adjusted.beyond: the margin test's, the claim's p-value
  // Holm's levels for the beyond and the short tests (stats/holm.hpp holmLevels) and the interval
  // at them: its claimed-direction end is the one-sided (1 - levelBeyond) bound, the other end
  // the (1 - levelShort) bound, so the interval clears the margin exactly when the verdict is
  // reproduced, and lies short of it exactly when the short test rejects.
  double levelBeyond = 0.05, levelShort = 0.05;
  stats::BootstrapInterval ci;
  Verdict verdict = Verdict::inconclusive;
  std::string reason;  // not_estimable: why (Evidence::reason)
  RulePower power;     // of the whole rule at the simulated effect, and the MDE (rule_power.hpp)
  // The effect simulated: claim.paperEffect, or the stated alternative where the paper gives only
  // a direction.
  double paperEffect = 0.0;
  bool paperEffectStated = false;
  PreviousRule previous;
  AggregateViews views;
};

// "yes" / "no" for a claim not reproduced ("not computed" without an MDE), "n/a" for a
// reproduced or not estimable one.
const char* informativeText(const ClaimResult& r);

struct EvaluateOptions {
  std::uint64_t rootSeed = 0;
  std::size_t powerReplicates = 2000;
  bool mde = true;  // false: the power at the simulated effect only
  int threads = 1;  // claims run in parallel; every claim has its own streams
  // The previous rule's verdict (the bootstrap of its effect, the cost the verdicts had before
  // issue 21), for the report's table of changed verdicts.
  bool previousRule = true;
  bool aggregates = false;  // also the aggregate views (probability of improvement, IQM)
  ExpectedRuns expected;    // O6a: the runs a results folder must hold (its files are refused otherwise)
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
// Streams (src/core/rng.hpp makeStream) of claim X: the previous rule's bootstrap
// makeStream(root, "claims", X, 0), the power simulation ..., 1), the probability of
// improvement's bootstrap ..., 2), the IQM's ..., 3 + group).
Evaluation evaluateClaims(const ClaimsFile& file, const std::string& resultsDir, const EvaluateOptions& options);
// The same on tables already in (or still to be read into) `cache`; results_dir is cache.dir().
Evaluation evaluateClaims(const ClaimsFile& file, TableCache& cache, const EvaluateOptions& options);

// The family step, within each Claim::family (in the results' order): Holm's adjustment of each
// of the three sets of one-sided p-values, the intervals at Holm's levels, the verdicts, the
// previous rule's Holm and verdicts, and the power of the whole rule. evaluateClaims ends with
// it; a study that builds its claims' groups itself (src/studies/scale, src/studies/game) calls it the
// same way.
void adjustWithinFamilies(std::vector<ClaimResult>& results, const Family& family, const EvaluateOptions& options);

// One claim without the family step (unadjusted p-values, verdict from them); used by
// evaluateClaims.
ClaimResult evaluateClaim(const Claim& claim, std::vector<GroupSummary> groups, const Family& family,
                          const EvaluateOptions& options);

}  // namespace twofacets::claims
