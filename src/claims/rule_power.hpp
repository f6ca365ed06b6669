#pragma once
// Power and minimal detectable effect of the whole verdict rule (spec/claims.md, "Power of the
// whole rule"): the margin test of every claim of a family on simulated data of the observed
// sizes, Holm within the family, and "reproduced" as the verdict decides it.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "claims/claim.hpp"

namespace twofacets::claims {

// The power the minimal detectable effect is defined by.
inline constexpr double kMdePower = 0.8;
// Where the paper states no effect, the simulated one lies this many per-unit standard
// deviations beyond the margin (the stated alternative, spec/claims.md).
inline constexpr double kStandardisedAlternative = 0.5;

// One member of the family as the simulation sees it.
struct RuleInput {
  const Claim* claim = nullptr;  // resolved (claim.hpp resolveStatistic)
  std::span<const double> a, b;
  bool estimable = true;         // on the observed data (margin_test.hpp claimEvidence)
  double effect = 0.0;           // the true effect simulated for this claim (paper_effect or the stated alternative)
};

struct RulePower {
  bool computed = false;
  std::string why;  // when not computed: "not estimable", "the model cannot reach the effect", ...
  double effect = std::numeric_limits<double>::quiet_NaN();  // the true effect simulated
  double power = std::numeric_limits<double>::quiet_NaN();   // P(reproduced) there
  std::size_t reproduced = 0, replicates = 0;
  // The smallest true effect beyond the margin (effect scale, signed, from 0) at which
  // P(reproduced) >= 0.8, the others at their simulated effects; +-infinity if none up to the
  // search's end, NaN when not computed (mdeWhy says why).
  double mde = std::numeric_limits<double>::quiet_NaN();
  double mdeTolerance = 0.0;
  std::string mdeWhy;
  std::size_t testsRun = 0;
};

struct RulePowerOptions {
  std::uint64_t rootSeed = 0;
  std::size_t replicates = 2000;
  double alpha = 0.05;
  bool mde = true;
  int threads = 1;
};

// The stated alternative for a claim without a paper_effect: sign x (min_effect + 0.5 s), s the
// per-unit standard deviation (pooled over two independent groups; of the differences for a
// paired claim; of the one sample otherwise), or sign x (min_effect + 1e-6 max(1, |threshold|,
// min_effect)) when s = 0.
double statedAlternative(const Claim& claim, std::span<const double> a, std::span<const double> b);

// The whole rule on `replicates` simulated families. Claim i's replicates come from its stream
// makeStream(root, "claims", id, 1) in order, each the claim's model (claim_model.hpp) at its
// effect; replicate r of the family is replicate r of every claim, its margin p-values
// Holm-adjusted together. A claim not estimable on the observed data is not computed (its
// p-values are 1 in every replicate, as in the real analysis). The MDE search (mde = true) moves
// one claim's effect at a time on the same replicates (common random numbers: each replicate's
// verdict is monotone in its claim's effect, so the share reproduced is too); it brackets the
// 0.8 share within 1e-3 of the normal-theory guess. Claims run in parallel over `threads`; the
// results do not depend on it.
std::vector<RulePower> wholeRulePower(std::span<const RuleInput> family, const RulePowerOptions& options);

}  // namespace twofacets::claims
