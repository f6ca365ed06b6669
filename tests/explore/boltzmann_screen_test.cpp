// The screened choice (explore/boltzmann_screen.hpp, spec B1 "The screened choice"): its
// single-precision exp keeps the error bound the screen's margin is built on, and whenever the
// screen returns an action it is the literal one (sampleBoltzmann with the same draw).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <limits>
#include <span>
#include <vector>

#include "core/rng.hpp"
#include "explore/boltzmann.hpp"
#include "explore/boltzmann_screen.hpp"

namespace twofacets {
namespace {

// The screen's weight for x = (Q'(a) - M) / T, computed as screenRow does: y = x log2(e) in
// double, rounded to float, then exp2Approx.
double relativeError(double x) {
  const screen::F4 w = screen::exp2Approx(screen::F4{} + static_cast<float>(x * kLog2e));
  const double exact = std::exp(x);
  return std::fabs(static_cast<double>(w[0]) - exact) / exact;
}

// The bound is derived in the header; this measures it on 4 million arguments across the whole
// range, denser near 0 where the weights that matter live.
TEST(ScreenExp, RelativeErrorBelowTheBoundOnTheWholeRange) {
  Rng gen = makeStream(11, "perf_tests", "screen-exp", 0);
  double worst = 0;
  for (int n = 0; n < 2000000; ++n) {
    const double floorX = static_cast<double>(kScreenFloor) / kLog2e;
    const double uniformX = uniformIn(gen, floorX, 0.0);
    const double nearZero = -std::exp(uniformIn(gen, -30.0, std::log(-floorX)));
    worst = std::max({worst, relativeError(uniformX), relativeError(nearZero)});
  }
  for (double x : {0.0, -0.0, -1e-30, static_cast<double>(kScreenFloor) / kLog2e, -std::log(2.0) / 2, -std::log(2.0)})
    worst = std::max(worst, relativeError(x));
  // A polynomial one degree shorter (6e-5) fails this.
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("worst relative error %.3g\n", worst);
  EXPECT_LT(worst, static_cast<double>(kScreenWeightError));
}

struct Row {
  std::array<double, kActions> q;
  double t;
};

// Rows as the loop builds them (values in [0, 1) plus bonuses up to the cap's length) and
// awkward ones (ties, huge spreads, tiny temperatures).
Row randomRow(Rng& gen) {
  Row r{};
  const auto kind = gen() % 4;
  for (double& v : r.q) {
    if (kind == 0) v = uniform01(gen);
    else if (kind == 1) v = uniform01(gen) + 0.001 * static_cast<double>(gen() % 4000);
    else if (kind == 2) v = gen() % 3 == 0 ? r.q[0] : uniformIn(gen, -3.0, 11.0);
    else v = uniformIn(gen, -1e4, 1e4);
  }
  const std::array<double, 6> ts{0.05, 1.5, 2.0, 9.0, 1e-3, 0.3};
  r.t = gen() % 2 == 0 ? ts[gen() % ts.size()] : uniformIn(gen, 0.01, 10.0);
  return r;
}

int literalChoice(const Row& r, double uniform) {
  const BoltzmannRow w = boltzmannRowFast(r.q.data(), r.t);
  return chooseBoltzmannFromU(w, uniform * w.sum);
}

TEST(ScreenedChoice, EveryActionItReturnsIsTheLiteralOne) {
  Rng gen = makeStream(12, "perf_tests", "screen-rows", 0);
  int deferred = 0;
  constexpr int kRows = 1000000;
  for (int n = 0; n < kRows; ++n) {
    const Row r = randomRow(gen);
    Rng draw = makeStream(2, "screen", "draw", static_cast<std::uint64_t>(n));
    Rng same = draw;
    const double u = uniform01(draw);
    const int screened = screenedBoltzmann(r.q.data(), r.t, u);
    const int literal = sampleBoltzmann(std::span<const double, kActions>(r.q), r.t, same);
    // The two ways of turning the comparison into an action agree (deferral included).
    ASSERT_EQ(screenedBoltzmann<ScreenPick::Computed>(r.q.data(), r.t, u), screened) << "row " << n;
    if (screened < 0) ++deferred;
    else ASSERT_EQ(screened, literal) << "row " << n << " u " << u;
  }
  // Each row defers with probability at most 2 * 4 * kScreenMargin (U S within the margin of one
  // of four cumulative weights); 1 % of a million rows is far beyond that (p < 1e-6).
  EXPECT_LT(deferred, kRows / 100);
  RecordProperty("deferred", deferred);
  std::printf("deferred %d of %d rows\n", deferred, kRows);
}

// At and next to every cumulative weight the screen must defer: that is where the literal
// rounding decides.
TEST(ScreenedChoice, DefersAtTheCumulativeWeights) {
  Rng gen = makeStream(13, "perf_tests", "screen-cuts", 0);
  for (int n = 0; n < 100000; ++n) {
    const Row r = randomRow(gen);
    const BoltzmannRow w = boltzmannRowFast(r.q.data(), r.t);
    double c = 0;
    for (std::size_t k = 0; k + 1 < kActions; ++k) {
      c += w.w[k];
      const double at = c / w.sum;
      for (double u : {at, std::nextafter(at, 0.0), std::nextafter(at, 1.0), at - 1e-9, at + 1e-9}) {
        if (!(u >= 0 && u < 1)) continue;
        const int screened = screenedBoltzmann(r.q.data(), r.t, u);
        ASSERT_EQ(screened, -1) << "row " << n << " cut " << k << " u " << u;
        ASSERT_EQ(screenedBoltzmann<ScreenPick::Computed>(r.q.data(), r.t, u), -1);
        ASSERT_GE(literalChoice(r, u), 0);
      }
    }
  }
}

TEST(ScreenedChoice, NonFiniteInputsDefer) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::array<double, kActions>> rows{
      {nan, 0, 0, 0}, {0, 0, nan, 0}, {inf, 0, 0, 0}, {0, 1, 2, inf}, {-inf, -inf, -inf, -inf}};
  for (const auto& q : rows) EXPECT_EQ(screenedBoltzmann(q.data(), 1.0, 0.3), -1);
  const std::array<double, kActions> q{0.1, 0.2, 0.3, 0.4};
  for (double t : {0.0, -1.0, inf, nan, 1e-320}) EXPECT_EQ(screenedBoltzmann(q.data(), t, 0.3), -1);
  // A value of -inf beside finite ones is a weight of 0 in both computations.
  const std::array<double, kActions> minusInf{-inf, 0.0, 0.0, -inf};
  EXPECT_EQ(screenedBoltzmann(minusInf.data(), 1.0, 0.25), 1);
  EXPECT_EQ(screenedBoltzmann(minusInf.data(), 1.0, 0.75), 2);
}

}  // namespace
}  // namespace twofacets
