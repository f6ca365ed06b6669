// The claims engine's verdict rule (src/claims/verdict.hpp, evaluate.hpp, margin_test.hpp,
// stats/holm.hpp) on generated families: the verdict is a function of the adjusted tests alone,
// no claim is both reproduced and contradicted, Holm on margin p-values is monotone, and a paired
// test on identical streams gives zero effect.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "claims/evaluate.hpp"
#include "claims/margin_test.hpp"
#include "claims/verdict.hpp"
#include "generators.hpp"
#include "stats/holm.hpp"

namespace twofacets::claims {
namespace {

using prop::genReal;
using prop::genUniform;

// A claim of one of the engine's estimands, with a random direction and margin.
Claim makeClaim(int kind, bool greater, double margin, std::size_t index) {
  Claim c;
  c.id = "P" + std::to_string(index);
  c.direction = greater ? Direction::greater : Direction::less;
  c.minEffect = margin;
  c.agents = {"a", "b"};
  switch (kind) {
    case 0:
      c.kind = Kind::compare, c.test = Test::welch, c.estimand = Estimand::mean, c.pairing = Pairing::independent;
      break;
    case 1:
      c.kind = Kind::threshold, c.test = Test::t, c.estimand = Estimand::mean, c.pairing = Pairing::none;
      c.threshold = 1.0, c.agents = {"a"};
      break;
    case 2:
      c.kind = Kind::compare, c.test = Test::pairedT, c.estimand = Estimand::mean, c.pairing = Pairing::paired;
      break;
    case 3:
      c.kind = Kind::compare, c.test = Test::rmst, c.estimand = Estimand::rmst, c.pairing = Pairing::independent;
      c.horizon = 20.0, c.summary = Summary::adaptationEpoch, c.windows = {{1, 19}};
      break;
    default:
      c.kind = Kind::threshold, c.test = Test::share, c.estimand = Estimand::share, c.pairing = Pairing::none;
      c.threshold = 0.3, c.metric = Metric::capped, c.agents = {"a"};
      break;
  }
  return c;
}

// Values fit for the estimand: times in 1..20 (20 = censored), shares in [0, 1], or reals.
rc::Gen<std::vector<double>> genValues(int kind, std::size_t n) {
  if (kind == 3) return rc::gen::container<std::vector<double>>(n, rc::gen::map(genUniform<int>(1, 21), [](int v) { return static_cast<double>(v); }));
  if (kind == 4) return rc::gen::container<std::vector<double>>(n, rc::gen::map(genUniform<int>(0, 5), [](int v) { return v / 4.0; }));
  return rc::gen::container<std::vector<double>>(n, genReal(-3.0, 3.0));
}

ClaimResult makeResult(int kind, bool greater, double margin, std::size_t index, const std::vector<double>& a,
                       const std::vector<double>& b) {
  std::vector<GroupSummary> groups(1);
  groups[0].agent = "a";
  groups[0].values = a;
  const Claim c = makeClaim(kind, greater, margin, index);
  if (comparesTwo(c)) {
    groups.emplace_back();
    groups[1].agent = "b";
    groups[1].values = b;
  }
  EvaluateOptions o;
  o.powerReplicates = 0;  // the verdicts only
  o.mde = false;
  return evaluateClaim(c, std::move(groups), Family{}, o);
}

RC_GTEST_PROP(VerdictProp, AFunctionOfTheAdjustedTestsNeverBothReproducedAndContradicted, ()) {
  const auto m = *genUniform<std::size_t>(1, 6);
  std::vector<ClaimResult> family;
  for (std::size_t i = 0; i < m; ++i) {
    const int kind = *genUniform<int>(0, 5);
    const bool greater = *rc::gen::arbitrary<bool>();
    const double margin = *rc::gen::element(0.0, 0.0, 0.25, 1.0);
    const auto n = *genUniform<std::size_t>(4, 30);
    const auto a = *genValues(kind, n);
    const auto shift = *genReal(-2.0, 2.0);
    auto b = *genValues(kind, n);
    if (kind == 2)  // paired: the second agent's values share the first's "stream"
      for (std::size_t k = 0; k < n; ++k) b[k] = a[k] + shift + 0.1 * b[k];
    family.push_back(makeResult(kind, greater, margin, i, a, b));
  }
  EvaluateOptions o;
  o.powerReplicates = 0;
  o.mde = false;
  adjustWithinFamilies(family, Family{}, o);
  for (const auto& r : family) {
    // The same adjusted tests always give the same verdict, whatever else the result holds.
    RC_ASSERT(r.verdict == decideVerdict(r.adjusted, 0.05, r.evidence.estimable));
    // Never both: the beyond and the opposite tests do not both reject.
    RC_ASSERT(!(r.adjusted.beyond <= 0.05 && r.adjusted.opposite <= 0.05));
    RC_ASSERT(!(r.adjusted.beyond <= 0.05 && r.adjusted.shortOf <= 0.05));
    // Opposite rejects only where short does (beyond zero is beyond the margin).
    RC_ASSERT(r.pShort <= r.pOpposite + 1e-12);
    RC_ASSERT(r.adjusted.shortOf <= r.adjusted.opposite + 1e-12);
    if (!r.evidence.estimable) RC_ASSERT(r.verdict == Verdict::notEstimable);
  }
}

RC_GTEST_PROP(VerdictProp, HolmOnMarginPValuesIsMonotone, ()) {
  const auto m = *genUniform<std::size_t>(1, 12);
  std::vector<double> p(m);
  for (auto& v : p) v = *genReal(0.0, 1.0);
  const auto i = *genUniform<std::size_t>(0, m);
  const double lower = *genReal(0.0, p[i]);
  const auto before = stats::holmAdjust(p);
  auto q = p;
  q[i] = lower;
  const auto after = stats::holmAdjust(q);
  // Lowering one p-value lowers (or keeps) every adjusted one; the adjusted order is the raw order.
  for (std::size_t k = 0; k < m; ++k) {
    RC_ASSERT(after[k] <= before[k]);
    RC_ASSERT(before[k] >= p[k]);
    for (std::size_t j = 0; j < m; ++j)
      if (p[k] < p[j]) RC_ASSERT(before[k] <= before[j]);
  }
  // And a claim's margin p-value falls as its margin is relaxed (a smaller margin is easier to clear).
  const auto n = *genUniform<std::size_t>(4, 30);
  const auto a = *genValues(0, n), b = *genValues(0, n);
  const Claim c = makeClaim(0, true, 0.0, 0);
  const double m1 = *genReal(0.0, 1.0), m2 = *genReal(0.0, 1.0);
  RC_ASSERT(marginP(c, a, b, std::min(m1, m2), Direction::greater) <= marginP(c, a, b, std::max(m1, m2), Direction::greater));
}

RC_GTEST_PROP(VerdictProp, PairedOnIdenticalStreamsGivesZeroEffect, ()) {
  const auto n = *genUniform<std::size_t>(2, 40);
  const auto a = *genValues(0, n);
  const bool greater = *rc::gen::arbitrary<bool>();
  const auto r = makeResult(2, greater, *rc::gen::element(0.0, 0.5), 0, a, a);
  RC_ASSERT(r.effect == 0.0);
  RC_ASSERT(!r.evidence.estimable);
  RC_ASSERT(r.verdict == Verdict::notEstimable);
  RC_ASSERT(r.pBeyond == 1.0 && r.pShort == 1.0 && r.pOpposite == 1.0);
}

}  // namespace
}  // namespace twofacets::claims
