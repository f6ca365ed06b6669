#include "claims/significance.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "stats/descriptive.hpp"
#include "stats/mann_whitney.hpp"
#include "stats/t_tests.hpp"
#include "stats/wilcoxon.hpp"

namespace twofacets::claims {

TestOutcome runClaimTest(Test test, Direction direction, std::span<const double> a,
                         std::span<const double> b, double reference) {
  TestOutcome o;
  switch (test) {
    case Test::welch: {
      const auto r = stats::welchTest(a, b, direction);
      o.statistic = r.t, o.p = r.p, o.df = r.df;
      break;
    }
    case Test::mannWhitney: {
      const auto r = stats::mannWhitneyTest(a, b, direction);
      o.statistic = r.u, o.p = r.p, o.z = r.z, o.probabilityOfImprovement = r.probabilityOfImprovement;
      break;
    }
    case Test::t: {
      const auto r = stats::oneSampleTTest(a, reference, direction);
      o.statistic = r.t, o.p = r.p, o.df = r.df;
      break;
    }
    case Test::wilcoxon: {
      const auto r = stats::wilcoxonSignedRankTest(a, reference, direction);
      o.statistic = r.wPlus, o.p = r.p, o.z = r.z;
      break;
    }
    case Test::pairedT:
    case Test::rmst:
    case Test::share:
      throw std::logic_error(std::string("runClaimTest runs the previous rule's tests, not ") + testName(test));
  }
  return o;
}

double effectLocation(Test test, std::span<const double> x) {
  return effectUsesMedian(test) ? stats::median(x) : stats::mean(x);
}

double claimEffectInPlace(Test test, std::span<double> a, std::span<double> b, double reference) {
  const bool useMedian = effectUsesMedian(test);
  auto location = [&](std::span<double> x) { return useMedian ? stats::medianInPlace(x) : stats::mean(x); };
  if (isTwoSample(test)) return location(a) - location(b);
  return location(a) - reference;
}

double claimEffect(Test test, std::span<const double> a, std::span<const double> b, double reference) {
  std::vector<double> ca(a.begin(), a.end()), cb(b.begin(), b.end());
  return claimEffectInPlace(test, ca, cb, reference);
}

}  // namespace twofacets::claims
