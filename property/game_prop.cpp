// Properties of issue 15 item 2's pieces: B1 generalised to any number of actions equals the
// maze's four-action code at four; W7's re-coordination metric is the start of the first full
// run, never later than the end, and never later when a round is made to match.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <span>
#include <vector>

#include "core/rng.hpp"
#include "explore/boltzmann.hpp"
#include "studies/game/metrics.hpp"

namespace twofacets {
namespace {

RC_GTEST_PROP(GameProp, FourActionsOfDynamicExtentAreTheMazesB1, ()) {
  const auto ints = *rc::gen::container<std::vector<int>>(4, rc::gen::inRange(-20000, 20000));
  const double t = *rc::gen::element(0.05, 0.5, 1.5, 2.0, 9.0);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  std::array<double, 4> q{};
  for (std::size_t i = 0; i < 4; ++i) q[i] = ints[i] / 1000.0;
  const std::vector<double> dyn(q.begin(), q.end());
  Rng a = makeStream(seed, "game-prop", "b1", 0), b = a, c = a;
  const int fixed = sampleBoltzmann(std::span<const double, kActions>(q), t, a);
  RC_ASSERT(fixed == sampleBoltzmann(std::span<const double>(dyn), t, b));
  RC_ASSERT(fixed == sampleBoltzmannFast(q.data(), t, c));
}

RC_GTEST_PROP(GameProp, AnyActionCountHasWeightsOfMaximumOneAndAChosenActionOfPositiveWeight, ()) {
  const auto ints = *rc::gen::nonEmpty(rc::gen::container<std::vector<int>>(rc::gen::inRange(-5000, 5000)));
  RC_PRE(ints.size() <= 16);
  const double t = *rc::gen::element(0.05, 1.5, 9.0);
  std::vector<double> q;
  for (int x : ints) q.push_back(x / 1000.0);
  const auto w = boltzmannWeights(std::span<const double>(q), t);
  double top = 0;
  for (double x : w) top = std::max(top, x);
  RC_ASSERT(top == 1.0);
  Rng rng = makeStream(*rc::gen::arbitrary<std::uint64_t>(), "game-prop", "n", 0);
  const int a = sampleBoltzmann(std::span<const double>(q), t, rng);
  RC_ASSERT(a >= 0 && a < static_cast<int>(q.size()));
  RC_ASSERT(w[static_cast<std::size_t>(a)] > 0.0);
}

RC_GTEST_PROP(GameProp, RecoordinationIsTheFirstFullRunAndMonotone, ()) {
  const auto bits = *rc::gen::container<std::vector<std::uint8_t>>(rc::gen::inRange<std::uint8_t>(0, 2));
  const int k = *rc::gen::inRange(1, 6);
  const auto r = game::recoordinationRounds(bits, k);
  const auto n = static_cast<long long>(bits.size());
  RC_ASSERT(r.rounds >= 0 && r.rounds <= n);
  const auto fullRunAt = [&](long long f) {
    if (f + k > n) return false;
    for (long long i = f; i < f + k; ++i)
      if (!bits[static_cast<std::size_t>(i)]) return false;
    return true;
  };
  for (long long f = 0; f < (r.censored ? n : r.rounds); ++f) RC_ASSERT(!fullRunAt(f));
  if (r.censored) RC_ASSERT(r.rounds == n);
  else RC_ASSERT(fullRunAt(r.rounds));
  if (!bits.empty()) {
    auto more = bits;
    more[*rc::gen::inRange<std::size_t>(0, bits.size())] = 1;
    RC_ASSERT(game::recoordinationRounds(more, k).rounds <= r.rounds);
  }
}

}  // namespace
}  // namespace twofacets
