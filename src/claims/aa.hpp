#pragma once
// A-vs-A through the whole verdict rule (Colas, Sigaud & Oudeyer 2019): one agent against itself,
// so the truth is known and every "reproduced" is a false one.
#include <cstddef>
#include <span>
#include <string>

#include "claims/claim.hpp"
#include "core/rng.hpp"
#include "stats/clopper_pearson.hpp"

namespace twofacets::claims {

struct AaOutcome {
  std::size_t nPerHalf = 0;
  std::size_t repeats = 0;
  std::size_t rejections = 0;    // false reproductions: the margin test rejected at alpha
  std::size_t notEstimable = 0;  // repeats whose halves the estimand cannot be estimated from
  double rate = 0.0;             // rejections / repeats
  stats::ProportionInterval exact;  // Clopper-Pearson interval of the rate (95%)
  double pExact = 1.0;           // the exact two-sided binomial test of rate = alpha
  double boundary = 0.0;         // the true effect the split was moved to: the margin, sign x min_effect
  // ok; liberal (the interval lies above alpha: the rule reproduces more often than it may);
  // conservative (the interval lies below alpha); cannot_reject (the rule cannot reject on these
  // data at all: every repeat, or the whole sample, is not estimable).
  std::string flag = "ok";
};

// The two-sample form of a claim, in which the A-vs-A check runs it: a compare claim is itself;
// a threshold or within claim becomes the comparison of two independent groups of its estimand
// (mean: Welch; share: Welch on the shares; rmst: the RMST difference), with the claim's
// direction and min_effect: the one-sample test has no second sample whose truth is known, and
// its variance is the one group's of this form.
Claim aaForm(const Claim& claim);

// `a`: the claim's first agent's per-unit summaries (at least 4). Each repeat draws a random
// permutation of the units (Fisher-Yates with uniformBelow) and splits it into two disjoint
// halves of n / 2 (the odd one out is unused); the first half is moved by the claim's model
// (claim_model.hpp) so that, in the population of all n units, the effect is exactly the margin
// (0 for a claim without one: the halves as they are), the boundary of the claim's null; then
// the margin test of aaForm(claim) runs at level alpha, as the verdict would run it for a family
// of one. Conditional on the observed summaries the split is a random relabelling of
// exchangeable units, so the rate is the rule's size at the boundary for data of this shape;
// `exact` is its Clopper-Pearson interval at 95%.
// Not covered: unequal shapes of two different agents; the one-sample claims' own test (its
// two-sample form stands in); n / 2 instead of n units; the Holm step (which only lowers the
// size); dependence between seeds (both halves inherit it).
AaOutcome aaCheck(const Claim& claim, std::span<const double> a, double alpha, std::size_t repeats, Rng& rng);

}  // namespace twofacets::claims
