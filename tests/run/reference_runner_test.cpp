// The fast runSeed (run/runner.hpp) against the literal reading runSeedReference
// (run/reference_runner.hpp): the same action at every step (compared through the traces, every
// field, doubles bit for bit) and the same per-epoch records, on
// - the golden setup: seed 0 of every preset on S1 and S2;
// - a few hundred seeds drawn at random (fixed draw) across the presets and several --set
//   readings (A1, A3, A5, A6, A9, A10, A11);
// and the fast Boltzmann sampler against sampleBoltzmann on rows built to hit its edge cases.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "config/spec.hpp"
#include "explore/boltzmann.hpp"
#include "run/reference_runner.hpp"
#include "run/runner.hpp"

namespace twofacets {
namespace {

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

std::string show(const StepTrace& t) {
  return "epoch " + std::to_string(t.epoch) + " step " + std::to_string(t.step) + " state " + std::to_string(t.state) +
         " action " + std::to_string(t.action);
}

struct RunSetup {
  RunConfig config;
  Scenario scenario;
  RunSetup(const std::string& sc, const std::string& preset, const std::vector<std::string>& sets)
      : config(resolveRun(TWOFACETS_SPEC_DIR, sc, preset, sets)), scenario(buildScenario(config.scenario)) {}
  Rng stream(std::uint64_t seed) const {
    return makeStream(config.rootSeed, scenario.params.name, config.agent.name, seed);
  }
};

// Runs both on one seed and compares everything; returns the number of steps compared.
std::size_t compareSeed(const RunSetup& s, std::uint64_t seed, const std::string& what) {
  std::vector<StepTrace> fast;
  const TraceSink record = [&fast](const StepTrace& t) { fast.push_back(t); };
  const auto fastRecords = runSeed(s.scenario, s.config.agent, s.stream(seed), &record);

  std::size_t i = 0, mismatches = 0;
  const TraceSink check = [&](const StepTrace& r) {
    if (mismatches > 0) return;  // the first difference is the one to read
    if (i >= fast.size()) {
      ADD_FAILURE() << what << " seed " << seed << ": the reference takes more steps, " << show(r);
      ++mismatches;
      return;
    }
    const StepTrace& f = fast[i++];
    if (f.epoch != r.epoch || f.step != r.step || f.state != r.state || f.action != r.action || f.kind != r.kind ||
        !same(f.temperature, r.temperature) || !same(f.target, r.target) || f.detected != r.detected) {
      ADD_FAILURE() << what << " seed " << seed << ": fast " << show(f) << " target " << f.target << " detected "
                    << f.detected << "; reference " << show(r) << " target " << r.target << " detected " << r.detected;
      ++mismatches;
    }
  };
  const auto refRecords = runSeedReference(s.scenario, s.config.agent, s.stream(seed), &check);
  EXPECT_EQ(i, fast.size()) << what << " seed " << seed << ": the traces differ in length";

  EXPECT_EQ(fastRecords.size(), refRecords.size()) << what << " seed " << seed;
  for (std::size_t e = 0; e < std::min(fastRecords.size(), refRecords.size()); ++e) {
    const EpochRecord& f = fastRecords[e];
    const EpochRecord& r = refRecords[e];
    const bool equal = f.epoch == r.epoch && f.phase == r.phase && f.steps == r.steps && f.reachedGoal == r.reachedGoal &&
                       same(f.estimationError, r.estimationError) && f.detections == r.detections &&
                       same(f.temperature, r.temperature) && same(f.learningRate, r.learningRate);
    if (!equal) {
      ADD_FAILURE() << what << " seed " << seed << ": epoch record " << e + 1 << " differs";
      break;
    }
  }
  // Without a trace the fast loop is another instantiation: it must give the same records.
  const auto untraced = runSeed(s.scenario, s.config.agent, s.stream(seed));
  for (std::size_t e = 0; e < std::min(fastRecords.size(), untraced.size()); ++e) {
    if (untraced[e].steps != fastRecords[e].steps || !same(untraced[e].estimationError, fastRecords[e].estimationError) ||
        !same(untraced[e].temperature, fastRecords[e].temperature)) {
      ADD_FAILURE() << what << " seed " << seed << ": the untraced run differs at epoch " << e + 1;
      break;
    }
  }
  return fast.size();
}

const std::vector<std::string> kPresets{"q_tmin0.05", "q_tmin1.5", "q_tmin2", "rbe", "dae", "rbdae"};

std::string goldenName(const ::testing::TestParamInfo<std::tuple<const char*, std::string>>& p) {
  std::string n = std::string(std::get<0>(p.param)) + "_" + std::get<1>(p.param);
  for (char& c : n)
    if (c == '.') c = '_';
  return n;
}

class GoldenSetup : public ::testing::TestWithParam<std::tuple<const char*, std::string>> {};

TEST_P(GoldenSetup, SeedZeroMatchesTheReferenceStepByStep) {
  const auto& [sc, preset] = GetParam();
  const RunSetup s(sc, preset, {});
  EXPECT_GT(compareSeed(s, 0, std::string(sc) + " " + preset), 0u);
}

INSTANTIATE_TEST_SUITE_P(AllPresets, GoldenSetup,
                         ::testing::Combine(::testing::Values("S1", "S2"), ::testing::ValuesIn(kPresets)),
                         goldenName);

// Random seeds: (scenario, preset, readings, seeds). The plain-Q presets at floor 0.05 take up
// to 5000 steps an epoch, so they get fewer seeds than the others.
struct RandomCase {
  const char* scenario;
  const char* preset;
  std::vector<std::string> sets;
  int seeds;
};

const std::vector<RandomCase> kRandomCases{
    {"S1", "q_tmin0.05", {}, 4},
    {"S2", "q_tmin0.05", {"temperature.reset=episode"}, 4},
    {"S1", "q_tmin1.5", {}, 12},
    {"S2", "q_tmin2", {"learning.rate_decay=0.99", "learning.rate_floor=0.1"}, 12},
    {"S1", "rbe", {}, 38},
    {"S2", "rbe", {"recency.scope=state"}, 20},
    {"S1", "rbe", {"temperature.reset=episode"}, 15},
    // Rows kept ahead (spec B1) with a larger bonus, and rows that may not be kept at all
    // (max|Q| / T beyond the rounding bound: every choice is screened on the spot).
    {"S1", "rbe", {"recency.weight=0.1"}, 6},
    {"S2", "rbe", {"temperature.floor=1e-6", "q_init.high=100"}, 3},
    {"S1", "dae", {}, 38},
    {"S2", "dae", {"detector.test=as-printed"}, 25},
    {"S1", "dae", {"detector.clear=none"}, 15},
    {"S2", "dae", {"detector.zero_variance=never", "detector.reset_rate=false"}, 15},
    {"S1", "dae", {"learning.rate_decay=0.99", "learning.rate_floor=0.1"}, 15},
    {"S1", "rbdae", {}, 30},
    {"S2", "rbdae", {"detector.clear=all"}, 20},
    {"S1", "rbdae", {"detector.clear=all"}, 15},
    {"S2", "rbdae", {"detector.when=always"}, 15},
    {"S1", "rbdae", {"detector.test=as-printed", "recency.scope=state", "temperature.reset=episode"}, 15},
    // E3: the slippery maze, whose draws the fast loop must place where the reference does.
    {"S1", "q_tmin0.05", {"dynamics.slip=0.1"}, 4},
    {"S2", "q_tmin2", {"dynamics.slip=0.2"}, 10},
    {"S1", "rbe", {"dynamics.slip=0.05"}, 15},
    {"S2", "rbe", {"dynamics.slip=0.2", "recency.scope=state"}, 10},
    {"S1", "dae", {"dynamics.slip=0.1"}, 15},
    {"S2", "dae", {"dynamics.slip=0.05", "detector.test=as-printed"}, 10},
    {"S1", "rbdae", {"dynamics.slip=0.2"}, 15},
    {"S2", "rbdae", {"dynamics.slip=1", "metrics.slip_values=deterministic"}, 5},
};

TEST(RandomSeeds, HundredsOfSeedsAcrossPresetsAndReadingsMatchTheReference) {
  Rng pick = makeStream(20061218, "perf_tests", "random-seeds", 0);
  int total = 0;
  for (const auto& c : kRandomCases) {
    const RunSetup s(c.scenario, c.preset, c.sets);
    std::string what = std::string(c.scenario) + " " + c.preset;
    for (const auto& kv : c.sets) what += " --set " + kv;
    for (int k = 0; k < c.seeds; ++k) {
      compareSeed(s, pick() >> 16, what);
      ++total;
      if (::testing::Test::HasFailure()) return;
    }
  }
  EXPECT_GE(total, 300);
}

// B1: the hot loop's sampler and memo against the rule's code, on rows with ties, zeros of
// both signs, underflowing weights, infinities and extreme temperatures.
TEST(FastBoltzmann, SameActionAndSameStreamAsSampleBoltzmann) {
  Rng gen = makeStream(7, "perf_tests", "boltzmann-rows", 0);
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> specials{0.0, -0.0, 1.0, -2.0, 9.99, 10.0, 1e-300, -1e300, 1e300, inf, 0.5, 0.5 + 1e-16};
  const std::vector<double> temperatures{9.0, 1.5, 0.05, 1e-3, 1e-300, 1e300, inf};
  BoltzmannMemo memo(1);
  for (int n = 0; n < 200000; ++n) {
    std::array<double, kActions> q{};
    for (double& v : q) {
      const auto r = gen() % 4;
      if (r == 0) v = specials[gen() % specials.size()];
      else if (r == 1) v = q[0];  // ties
      else v = uniformIn(gen, -3.0, 11.0);
    }
    const double t = temperatures[gen() % temperatures.size()];
    Rng a = makeStream(1, "fast", "boltzmann", static_cast<std::uint64_t>(n));
    Rng b = a, c = a;
    const int literal = sampleBoltzmann(std::span<const double, kActions>(q), t, a);
    ASSERT_EQ(sampleBoltzmannFast(q.data(), t, b), literal) << "row " << n;
    ASSERT_EQ(memo.choose(0, q.data(), t, uniform01(c)), literal) << "row " << n;
    const auto next = a();  // each used exactly one draw
    ASSERT_EQ(next, b());
    ASSERT_EQ(next, c());
    const auto w = boltzmannWeights(std::span<const double, kActions>(q), t);
    const auto fw = boltzmannRowFast(q.data(), t).w;
    for (std::size_t i = 0; i < kActions; ++i)
      ASSERT_TRUE(same(w[i], fw[i]) || (std::isnan(w[i]) && std::isnan(fw[i]))) << "row " << n << " action " << i;
  }
}

// The cut points: the same action as the literal loop for every u, tested on each side of every
// cut point and at random u, on rows from boltzmannRowFast and on hand-made rows whose partial
// sums are far from the cut points (tiny and zero weights, ties at 1).
TEST(FastBoltzmann, CutPointsGiveTheLiteralChoiceForEveryU) {
  Rng gen = makeStream(9, "perf_tests", "boltzmann-cut", 0);
  const std::vector<double> odd{0.0, 1e-300, 1e-200, 1e-17, 1.1102230246251565e-16, 0.5, 1.0, 0.9999999999999999};
  for (int n = 0; n < 100000; ++n) {
    BoltzmannRow r{};
    if (n % 2 == 0) {
      std::array<double, kActions> q{};
      for (double& v : q) v = gen() % 3 == 0 ? q[0] : uniformIn(gen, -3.0, 11.0);
      r = boltzmannRowFast(q.data(), gen() % 2 == 0 ? 0.05 : uniformIn(gen, 0.05, 9.0));
    } else {
      for (double& w : r.w) w = gen() % 2 == 0 ? odd[gen() % odd.size()] : uniform01(gen);
      r.w[gen() % kActions] = 1.0;
      r.sum = ((r.w[0] + r.w[1]) + r.w[2]) + r.w[3];
    }
    BoltzmannCut cut{};
    ASSERT_TRUE(boltzmannCut(r, cut));
    std::vector<double> us{0.0, r.sum, std::nextafter(r.sum, 0.0)};
    for (double c : cut.above) {
      if (!std::isfinite(c)) continue;
      us.push_back(c);
      us.push_back(std::nextafter(c, 0.0));
      us.push_back(std::nextafter(c, 10.0));
    }
    for (int k = 0; k < 8; ++k) us.push_back(uniform01(gen) * r.sum);
    for (double u : us) ASSERT_EQ(cut.choose(u), chooseBoltzmannFromU(r, u)) << "row " << n << " u " << u;
  }
}

// The memo's partial path: one value of the row changes at a time, mostly at one temperature,
// as in a run at the floor.
TEST(FastBoltzmann, MemoRecomputesExactlyTheChangedWeights) {
  Rng gen = makeStream(8, "perf_tests", "boltzmann-memo", 0);
  BoltzmannMemo memo(3);
  std::array<std::array<double, kActions>, 3> rows{};
  for (auto& r : rows)
    for (double& v : r) v = uniform01(gen);
  for (int n = 0; n < 200000; ++n) {
    const auto s = static_cast<std::size_t>(gen() % 3);
    auto& q = rows[s];
    const auto k = gen() % 8;
    if (k < 4) q[k] = (gen() % 2 == 0) ? q[(k + 1) % 4] : uniformIn(gen, -3.0, 11.0);
    else if (k == 4) q[gen() % 4] = -0.0;
    const double t = gen() % 16 == 0 ? uniformIn(gen, 0.05, 9.0) : 0.05;
    Rng a = makeStream(2, "fast", "memo", static_cast<std::uint64_t>(n));
    Rng b = a;
    ASSERT_EQ(memo.choose(static_cast<int>(s), q.data(), t, uniform01(b)),
              sampleBoltzmann(std::span<const double, kActions>(q), t, a))
        << "step " << n;
    const auto w = boltzmannWeights(std::span<const double, kActions>(q), t);
    const auto& m = memo.row(static_cast<int>(s), q.data(), t);
    for (std::size_t i = 0; i < kActions; ++i) ASSERT_TRUE(same(w[i], m.w[i])) << "step " << n;
    ASSERT_TRUE(same(m.sum, ((w[0] + w[1]) + w[2]) + w[3]));
  }
}

}  // namespace
}  // namespace twofacets
