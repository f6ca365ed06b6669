#include "claims/margin_test.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "claims/significance.hpp"
#include "core/error.hpp"
#include "io/number.hpp"
#include "stats/descriptive.hpp"
#include "stats/kaplan_meier.hpp"
#include "stats/log_rank.hpp"
#include "stats/mann_whitney.hpp"
#include "stats/proportion.hpp"
#include "stats/t_tests.hpp"
#include "stats/wilcoxon.hpp"
#include "stats/z_test.hpp"

namespace twofacets::claims {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool allEqual(std::span<const double> x) {
  return x.empty() || std::all_of(x.begin(), x.end(), [&](double v) { return v == x[0]; });
}

// The restricted means of a and (compare) b, and whether any unit has the event.
struct Survival {
  stats::RestrictedMean a, b;
  std::size_t eventsA = 0, eventsB = 0;
};
Survival survival(const Claim& c, std::span<const double> a, std::span<const double> b) {
  Survival s;
  const auto ka = stats::kaplanMeier(stats::censoredAtHorizon(a, c.horizon));
  s.a = stats::restrictedMean(ka, c.horizon);
  s.eventsA = ka.eventCount;
  if (comparesTwo(c)) {
    const auto kb = stats::kaplanMeier(stats::censoredAtHorizon(b, c.horizon));
    s.b = stats::restrictedMean(kb, c.horizon);
    s.eventsB = kb.eventCount;
  }
  return s;
}

// A threshold claim's sample without any event is a point mass at the horizon tau. Every time
// lies in [lowest, tau] (lowest = tau minus the window's length: the window's first epoch), so
// RMST >= tau - (tau - lowest) q, q the chance of an event by tau; no event in n has
// probability (1 - q)^n, which bounds H0 "RMST <= v" by (1 - (tau - v) / (tau - lowest))^n.
double rmstLowest(const Claim& c) {
  return c.horizon - static_cast<double>(c.windows.at(0).last - c.windows.at(0).first + 1);
}
double noEventP(const Claim& c, std::size_t n, double v, Direction d) {
  if (d == Direction::less || v >= c.horizon) return 1.0;
  const double q0 = (c.horizon - v) / (c.horizon - rmstLowest(c));
  return q0 >= 1.0 ? 0.0 : std::pow(1.0 - q0, static_cast<double>(n));
}

stats::ZTestResult rmstZ(const Claim& c, const Survival& s, double value, Direction d) {
  if (comparesTwo(c)) return stats::rmstDifferenceTest(s.a, s.b, value, d);
  return stats::rmstTest(s.a, claimReference(c) + value, d);
}

void requireSizes(const Claim& c, std::span<const double> a, std::span<const double> b) {
  if (a.empty() || (comparesTwo(c) && b.empty()))
    throw std::invalid_argument("claim " + c.id + ": a group without values");
  if (c.pairing == Pairing::paired && a.size() != b.size())
    throw std::invalid_argument("claim " + c.id + ": paired groups of different sizes");
}

std::vector<double> differences(std::span<const double> a, std::span<const double> b) {
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

}  // namespace

Evidence claimEvidence(const Claim& c, std::span<const double> a, std::span<const double> b) {
  requireSizes(c, a, b);
  Evidence e;
  const double reference = claimReference(c);
  auto zeroVariance = [&](const char* what) {
    e.estimable = false;
    e.reason = what;
  };
  switch (c.test) {
    case Test::welch: {
      if (a.size() < 2 || b.size() < 2) {
        zeroVariance("fewer than two units in a group");
        e.estimate = stats::mean(a) - stats::mean(b);
        break;
      }
      const auto t = stats::welchTest(a, b, 0.0, c.direction);
      e.estimate = t.estimate, e.se = t.se, e.df = t.df;
      if (t.se == 0.0) zeroVariance("zero variance: every unit of both groups has one value");
      break;
    }
    case Test::pairedT: {
      const auto d = differences(a, b);
      e.estimate = stats::mean(d);
      if (d.size() < 2 || allEqual(d)) {
        zeroVariance(d.size() < 2 ? "fewer than two pairs" : "zero variance: every pair has the same difference");
        break;
      }
      const auto t = stats::oneSampleTTest(d, 0.0, c.direction);
      e.se = t.se, e.df = t.df;
      break;
    }
    case Test::t: {
      e.estimate = stats::mean(a) - reference;
      if (a.size() < 2 || allEqual(a)) {
        zeroVariance(a.size() < 2 ? "fewer than two units" : "zero variance: every unit has one value");
        break;
      }
      const auto t = stats::oneSampleTTest(a, reference, c.direction);
      e.se = t.se, e.df = t.df;
      break;
    }
    case Test::share: {
      const auto s = stats::shareTest(a, reference, c.direction);
      e.estimate = s.estimate - reference;
      e.se = s.se, e.df = s.df;
      e.exactBound = s.exactBound;
      if (a.size() < 2) {
        zeroVariance("fewer than two units");
      } else if (!s.testable) {
        e.estimable = false;
        e.reason = "point mass: every unit has the share " + formatDouble(s.estimate);
      }
      break;
    }
    case Test::rmst: {
      const Survival s = survival(c, a, b);
      const std::size_t n = comparesTwo(c) ? a.size() + b.size() : a.size();
      e.rmstA = s.a.value;
      e.eventShareA = static_cast<double>(s.eventsA) / static_cast<double>(a.size());
      if (comparesTwo(c)) {
        e.rmstB = s.b.value;
        e.eventShareB = static_cast<double>(s.eventsB) / static_cast<double>(b.size());
      }
      const auto z = rmstZ(c, s, 0.0, c.direction);
      e.estimate = comparesTwo(c) ? z.estimate : z.estimate - reference;  // the effect's scale
      e.se = z.se, e.df = kInf;
      if (s.eventsA + s.eventsB == 0 && !comparesTwo(c)) {
        e.exactBound = true;  // one sample at the horizon: the exact binomial bound (noEventP)
        e.se = 0.0;
      } else if (s.eventsA + s.eventsB == 0) {
        zeroVariance("no events: no unit of either group had the event by the horizon");
      } else if (z.se == 0.0) {
        zeroVariance("zero variance: every unit with the event had it at one time and no unit was censored");
      }
      if (comparesTwo(c) && n > 0) {
        const auto xa = stats::censoredAtHorizon(a, c.horizon), xb = stats::censoredAtHorizon(b, c.horizon);
        // Times: the claimed direction "less" (an earlier event) is "less" for the curves too.
        e.logRankP = stats::logRankTest(xa, xb, c.direction, stats::SurvivalWeight::logRank).p;
        e.gehanP = stats::logRankTest(xa, xb, c.direction, stats::SurvivalWeight::gehan).p;
      }
      break;
    }
    case Test::mannWhitney:
    case Test::wilcoxon: {
      e.estimate = claimEffect(c.test, a, b, reference);
      const bool tied = c.test == Test::mannWhitney ? allEqual(a) && allEqual(b) && a[0] == b[0]
                                                    : allEqual(a) && a[0] == reference;
      if (tied) zeroVariance("all values tied");
      break;
    }
  }
  return e;
}

double marginP(const Claim& c, std::span<const double> a, std::span<const double> b, double value, Direction d) {
  requireSizes(c, a, b);
  const double reference = claimReference(c);
  switch (c.test) {
    case Test::welch: {
      if (a.size() < 2 || b.size() < 2) return 1.0;
      const auto t = stats::welchTest(a, b, value, d);
      return t.se == 0.0 ? 1.0 : t.p;
    }
    case Test::pairedT: {
      const auto t = stats::pairedTTest(a, b, value, d);
      return t.se == 0.0 || a.size() < 2 ? 1.0 : t.p;
    }
    case Test::t: {
      if (a.size() < 2) return 1.0;
      const auto t = stats::oneSampleTTest(a, reference + value, d);
      return t.se == 0.0 ? 1.0 : t.p;
    }
    case Test::share: {
      if (a.size() < 2) return 1.0;
      const auto s = stats::shareTest(a, reference + value, d);
      return s.testable ? s.p : 1.0;
    }
    case Test::rmst: {
      const Survival s = survival(c, a, b);
      if (s.eventsA + s.eventsB == 0) return comparesTwo(c) ? 1.0 : noEventP(c, a.size(), reference + value, d);
      const auto z = rmstZ(c, s, value, d);
      return z.se == 0.0 ? 1.0 : z.p;
    }
    case Test::mannWhitney: return stats::mannWhitneyTest(a, b, value, d).p;
    case Test::wilcoxon: return stats::wilcoxonSignedRankTest(a, reference + value, d).p;
  }
  return 1.0;
}

double confidenceBound(const Claim& c, const Evidence& e, std::size_t nA, double level, Direction side) {
  if (!e.estimable || c.test == Test::mannWhitney || c.test == Test::wilcoxon) return std::numeric_limits<double>::quiet_NaN();
  const double reference = claimReference(c);
  switch (c.test) {
    case Test::share: {
      stats::ShareTestResult s;
      s.estimate = e.estimate + reference;
      s.se = e.se, s.df = e.df, s.exactBound = e.exactBound;
      return stats::shareConfidenceBound(s, nA, level, side) - reference;
    }
    case Test::rmst: {
      if (e.exactBound) {  // no event: RMST in [tau - (tau - lowest)(1 - level^(1/n)), tau]
        if (side == Direction::less) return e.estimate;
        const double q = 1.0 - std::pow(level, 1.0 / static_cast<double>(nA));
        return c.horizon - (c.horizon - rmstLowest(c)) * q - reference;
      }
      stats::ZTestResult z{e.estimate, e.se, 0.0, 1.0};
      return stats::zConfidenceBound(z, level, side);
    }
    default: {
      stats::TTestResult t;
      t.estimate = e.estimate, t.se = e.se, t.df = e.df;
      return stats::tConfidenceBound(t, level, side);
    }
  }
}

}  // namespace twofacets::claims
