// B1 (explore/boltzmann.hpp): Boltzmann selection's probabilities and its sampler.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <boost/math/distributions/chi_squared.hpp>

#include "explore/boltzmann.hpp"
#include "explore/boltzmann_screen.hpp"
#include "generators.hpp"

namespace twofacets {
namespace {

using Row = std::array<double, kActions>;
using prop::genLogUniform;
using prop::genReal;

constexpr double kMax = std::numeric_limits<double>::max();

// Any finite value, with the extremes over-represented: 0, +-1e300, +-tiny, +-DBL_MAX,
// subnormals, and ordinary values at several scales.
rc::Gen<double> genQValue() {
  const auto signedMagnitude = rc::gen::map(
      rc::gen::pair(rc::gen::arbitrary<bool>(), genLogUniform(1e-300, 1e300)),
      [](const std::pair<bool, double>& p) { return p.first ? -p.second : p.second; });
  return rc::gen::weightedOneOf<double>(
      {{3, rc::gen::element(0.0, 1e300, -1e300, 1e-300, -1e-300, kMax, -kMax, 5e-324, -5e-324,
                            1.0, -1.0)},
       {4, genReal(-10, 10)},
       {2, genReal(-1e3, 1e3)},
       {3, signedMagnitude}});
}

// A row of kActions values drawn from a pool of 1 to kActions distinct values, so that ties
// are common.
rc::Gen<Row> genRowFrom(const rc::Gen<double>& value) {
  return rc::gen::mapcat(rc::gen::inRange<std::size_t>(1, kActions + 1), [value](std::size_t poolSize) {
    return rc::gen::map(
        rc::gen::pair(rc::gen::container<std::vector<double>>(poolSize, value),
                      rc::gen::container<std::vector<std::size_t>>(
                          kActions, rc::gen::inRange<std::size_t>(0, poolSize))),
        [](const std::pair<std::vector<double>, std::vector<std::size_t>>& p) {
          Row r{};
          for (std::size_t a = 0; a < kActions; ++a) r[a] = p.first[p.second[a]];
          return r;
        });
  });
}
rc::Gen<Row> genRow() { return genRowFrom(genQValue()); }
rc::Gen<double> genTemperature() { return genLogUniform(1e-3, 1e3); }

Row probabilities(const Row& q, double t) {
  return boltzmannProbabilities(std::span<const double, kActions>(q), t);
}

double maxOf(const Row& q) { return *std::max_element(q.begin(), q.end()); }
double minOf(const Row& q) { return *std::min_element(q.begin(), q.end()); }

// The total probability of the actions whose Q is the row's maximum.
double massOnMaximisers(const Row& q, const Row& p) {
  double mass = 0;
  for (std::size_t a = 0; a < kActions; ++a)
    if (q[a] == maxOf(q)) mass += p[a];
  return mass;
}

}  // namespace

RC_GTEST_PROP(Boltzmann, ProbabilitiesAreFiniteNonNegativeAndSumToOne, ()) {
  const Row q = *genRow();
  const double t = *genTemperature();
  const Row p = probabilities(q, t);
  double sum = 0;
  for (double x : p) {
    RC_ASSERT(std::isfinite(x));
    RC_ASSERT(x >= 0.0);
    sum += x;
  }
  RC_ASSERT(std::fabs(sum - 1.0) <= 1e-12);
}

RC_GTEST_PROP(Boltzmann, AddingADyadicConstantToEveryQChangesNoProbabilityAtAll, ()) {
  // Dyadic Q and constant: Q + c and the differences (Q + c) - max(Q + c) are exact, so the
  // probabilities must be bit-identical at every temperature.
  const Row q = *genRowFrom(prop::genDyadic());
  const double c = *prop::genDyadic();
  const double t = *genTemperature();
  Row shifted = q;
  for (double& x : shifted) x += c;
  RC_ASSERT(probabilities(shifted, t) == probabilities(q, t));
}

RC_GTEST_PROP(Boltzmann, AddingAModerateConstantToEveryQChangesProbabilitiesByAtMost1e12, ()) {
  // |Q|, |c| <= 10 and T >= 0.1: the rounding of Q + c moves each exponent by < 1e-13.
  const Row q = *genRowFrom(genReal(-10, 10));
  const double c = *genReal(-10, 10);
  const double t = *genLogUniform(0.1, 1e3);
  Row shifted = q;
  for (double& x : shifted) x += c;
  const Row p = probabilities(q, t), ps = probabilities(shifted, t);
  for (std::size_t a = 0; a < kActions; ++a) RC_ASSERT(std::fabs(p[a] - ps[a]) <= 1e-12);
}

RC_GTEST_PROP(Boltzmann, TheOrderOfTheQValuesIsTheOrderOfTheProbabilities, ()) {
  const Row q = *genRow();
  const double t = *genTemperature();
  const Row p = probabilities(q, t);
  for (std::size_t a = 0; a < kActions; ++a)
    for (std::size_t b = 0; b < kActions; ++b) {
      if (q[a] == q[b]) RC_ASSERT(p[a] == p[b]);
      if (q[a] < q[b]) RC_ASSERT(p[a] <= p[b]);  // equal only when both underflow to 0
      if (p[a] < p[b]) RC_ASSERT(q[a] < q[b]);
    }
}

RC_GTEST_PROP(Boltzmann, AsTheTemperatureFallsTheDistributionTendsToTheMaximisersSplitEvenly, ()) {
  // A row with at least two distinct values: one entry is redrawn unlike the others.
  Row q = *genRow();
  const auto other = *rc::gen::inRange<std::size_t>(0, kActions);
  if (minOf(q) == maxOf(q)) q[other] = *rc::gen::distinctFrom(genQValue(), q[0]);
  const double top = maxOf(q);
  double second = -std::numeric_limits<double>::infinity();
  int ties = 0;
  for (double x : q) {
    if (x == top) ++ties;
    else second = std::max(second, x);
  }
  const double gap = top - second;
  RC_PRE(std::isnormal(gap / 100));
  RC_TAG(ties);
  // The mass on the maximisers never falls as T falls ...
  double previous = 0;
  for (int e = 10; e >= -10; --e) {  // T from about 1e3 gap down to 1e-3 gap
    const double t = std::ldexp(gap, e);
    if (!std::isfinite(t)) continue;
    const double mass = massOnMaximisers(q, probabilities(q, t));
    RC_ASSERT(mass >= previous - 1e-15);
    previous = mass;
  }
  // ... and at T = gap / 100 every other action has weight below e^-100.
  const Row p = probabilities(q, gap / 100);
  for (std::size_t a = 0; a < kActions; ++a) {
    if (q[a] == top) RC_ASSERT(std::fabs(p[a] - 1.0 / ties) <= 1e-12);
    else RC_ASSERT(p[a] <= 1e-40);
  }
}

RC_GTEST_PROP(Boltzmann, AsTheTemperatureRisesTheDistributionTendsToUniform, ()) {
  const Row q = *genRow();
  const double spread = maxOf(q) - minOf(q);
  RC_PRE(std::isfinite(spread * 1e6));
  auto distanceFromUniform = [&q](double t) {
    double d = 0;
    for (double x : probabilities(q, t)) d = std::max(d, std::fabs(x - 1.0 / kActions));
    return d;
  };
  if (spread == 0) {
    RC_ASSERT(distanceFromUniform(*genTemperature()) == 0.0);
    return;
  }
  double previous = 1;
  for (int e = -10; e <= 20; ++e) {  // T from about 1e-3 spread up to 1e6 spread
    const double t = std::ldexp(spread, e);
    if (t == 0) continue;
    const double d = distanceFromUniform(t);
    RC_ASSERT(d <= previous + 1e-15);
    previous = d;
  }
  // At T = 1e6 * spread every exponent is within 1e-6 of 0.
  RC_ASSERT(distanceFromUniform(1e6 * spread) <= 1e-6);
}

RC_GTEST_PROP(Boltzmann, TheSamplerUsesExactlyOneEngineDrawAndNeverPicksAZeroWeightAction, ()) {
  const Row q = *genRow();
  const double t = *genTemperature();
  Rng rng = makeStream(*rc::gen::arbitrary<std::uint64_t>(), "property", "boltzmann-draw", 0);
  Rng copy = rng;
  const int a = sampleBoltzmann(std::span<const double, kActions>(q), t, rng);
  copy.discard(1);
  const bool sameState = rng == copy;  // (an engine has no printable value)
  RC_ASSERT(sameState);
  RC_ASSERT(a >= 0);
  RC_ASSERT(a < kActions);
  RC_ASSERT(boltzmannWeights(std::span<const double, kActions>(q), t)[static_cast<std::size_t>(a)] > 0.0);
}

RC_GTEST_PROP(Boltzmann, TheSamplersFrequenciesMatchTheProbabilities, ()) {
  // Chi-square goodness of fit over 20,000 draws from a fixed stream; an action expected fewer
  // than 5 times is merged into the cell of the most probable action, so that every cell is
  // expected at least 5 times. Accept at p >= 1e-6.
  const Row q = *genRow();
  const double t = *genTemperature();
  const Row p = probabilities(q, t);
  constexpr int kDraws = 20000;
  Rng rng = makeStream(20061218, "property", "boltzmann-chi2", 0);
  std::array<double, kActions> counts{};
  for (int i = 0; i < kDraws; ++i)
    counts[static_cast<std::size_t>(sampleBoltzmann(std::span<const double, kActions>(q), t, rng))] += 1;
  const auto top = static_cast<std::size_t>(std::max_element(p.begin(), p.end()) - p.begin());
  std::array<double, kActions> expected{}, observed{};
  for (std::size_t a = 0; a < kActions; ++a) {
    if (p[a] == 0) RC_ASSERT(counts[a] == 0.0);
    const double e = p[a] * kDraws;
    const std::size_t cell = e < 5 ? top : a;
    expected[cell] += e;
    observed[cell] += counts[a];
  }
  double chi2 = 0;
  int cells = 0;
  for (std::size_t a = 0; a < kActions; ++a) {
    if (expected[a] == 0) continue;
    ++cells;
    chi2 += (observed[a] - expected[a]) * (observed[a] - expected[a]) / expected[a];
  }
  RC_TAG(cells);
  if (cells < 2) return;  // one cell: every draw falls in it, nothing more to test
  const boost::math::chi_squared dist(cells - 1);
  const double pValue = boost::math::cdf(boost::math::complement(dist, chi2));
  RC_ASSERT(pValue >= 1e-6);
}

// The screened choice (spec B1) never contradicts the literal one: on any row, temperature and
// draw it returns the literal action or defers (-1). U is drawn anywhere in [0, 1) and also
// placed on and next to each cumulative weight, where only the literal rounding can decide.
RC_GTEST_PROP(Boltzmann, TheScreenedChoiceIsTheLiteralOneOrDefers, ()) {
  const Row q = *genRow();
  const double t = *genTemperature();
  const BoltzmannRow w = boltzmannRowFast(q.data(), t);
  std::vector<double> us{*genReal(0, 1)};
  double c = 0;
  for (std::size_t k = 0; k + 1 < kActions; ++k) {
    c += w.w[k];
    const double at = c / w.sum;
    us.insert(us.end(), {at, std::nextafter(at, 0.0), std::nextafter(at, 1.0)});
  }
  for (double u : us) {
    if (!(u >= 0 && u < 1)) continue;
    const int screened = screenedBoltzmann(q.data(), t, u);
    RC_ASSERT(screenedBoltzmann<ScreenPick::Computed>(q.data(), t, u) == screened);
    if (screened >= 0) RC_ASSERT(screened == chooseBoltzmannFromU(w, u * w.sum));
  }
}

}  // namespace twofacets
