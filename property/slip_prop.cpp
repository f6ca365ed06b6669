// E3 and M3a (env/slip.hpp, maze/slip_values.hpp): the slippery maze, against independent
// oracles written here.
// - M3a: policy iteration equals plain value iteration over the slip's transition law, on any
//   solvable maze, slip and discount; at p = 0 it is M3.
// - E3 at p = 0 is the deterministic maze, bit for bit: a run with dynamics.slip = 0 set
//   explicitly gives the records of a run of the same preset, scenario and seed with the rule's
//   code never reached (the seed's stream is never touched by E3), for any preset, scenario,
//   seed and reading drawn. tests/cli/slip_cli_test.sh compares such runs with the fingerprints
//   of results written before E3 existed.
// - E3 with p > 0 keeps every record a valid one and changes the runs (a property that cannot
//   tell slip from no slip proves nothing).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "config/spec.hpp"
#include "generators.hpp"
#include "maze/optimal.hpp"
#include "maze/slip_values.hpp"
#include "run/runner.hpp"

namespace twofacets {
namespace {

using prop::genSolvableMaze;

// V <- max_a sum_b P(b | a) (r_b + gamma V(s_b)) from V = 0, until it stops changing.
std::vector<double> valueIteration(const Maze& m, const Rewards& rw, double gamma, double p) {
  constexpr std::array<int, 4> kDr{-1, 1, 0, 0}, kDc{0, 0, -1, 1};
  std::vector<double> v(static_cast<std::size_t>(m.size()), 0.0);
  for (int iteration = 0; iteration < 200000; ++iteration) {
    std::vector<double> next = v;
    double change = 0;
    for (int s = 0; s < m.size(); ++s) {
      if (!m.isFree(s) || s == m.goal) continue;
      double best = -1e300;
      for (int a = 0; a < 4; ++a) {
        double q = 0;
        for (int b = 0; b < 4; ++b) {
          const double w = (a == b ? 1.0 - p : 0.0) + p / 4;
          const int r = m.row(s) + kDr[static_cast<std::size_t>(b)], c = m.col(s) + kDc[static_cast<std::size_t>(b)];
          if (!m.inside(r, c) || !m.isFree(m.index(r, c))) q += w * (rw.bump + gamma * v[static_cast<std::size_t>(s)]);
          else if (m.index(r, c) == m.goal) q += w * rw.goal;
          else q += w * (rw.move + gamma * v[static_cast<std::size_t>(m.index(r, c))]);
        }
        best = std::max(best, q);
      }
      change = std::max(change, std::fabs(best - v[static_cast<std::size_t>(s)]));
      next[static_cast<std::size_t>(s)] = best;
    }
    v = next;
    if (change < 1e-13) break;
  }
  return v;
}

RC_GTEST_PROP(SlipValues, M3a_EqualsValueIteration, ()) {
  const Maze m = *genSolvableMaze(6);
  const double p = *rc::gen::element(0.0, 0.05, 0.1, 0.2, 0.5, 1.0);
  const double gamma = *rc::gen::element(0.5, 0.9, 0.95);
  const Rewards r{0.0, -2.0, 10.0};
  const auto exact = slipperyOptimalValues(m, r, gamma, p);
  const auto oracle = valueIteration(m, r, gamma, p);
  for (int s = 0; s < m.size(); ++s) RC_ASSERT(std::fabs(exact[static_cast<std::size_t>(s)] - oracle[static_cast<std::size_t>(s)]) < 1e-8);
  if (p == 0) {
    const auto m3 = optimalValues(m, r, gamma);
    for (int s = 0; s < m.size(); ++s) RC_ASSERT(std::fabs(exact[static_cast<std::size_t>(s)] - m3[static_cast<std::size_t>(s)]) < 1e-8);
  }
}

bool sameRecords(const std::vector<EpochRecord>& a, const std::vector<EpochRecord>& b) {
  if (a.size() != b.size()) return false;
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].epoch != b[i].epoch || a[i].phase != b[i].phase || a[i].steps != b[i].steps ||
        a[i].reachedGoal != b[i].reachedGoal || a[i].detections != b[i].detections ||
        bits(a[i].estimationError) != bits(b[i].estimationError) || bits(a[i].temperature) != bits(b[i].temperature) ||
        bits(a[i].learningRate) != bits(b[i].learningRate))
      return false;
  return true;
}

std::vector<EpochRecord> run(const std::string& scenario, const std::string& preset, std::vector<std::string> sets,
                             std::uint64_t seed) {
  const RunConfig c = resolveRun(TWOFACETS_SPEC_DIR, scenario, preset, sets);
  const Scenario sc = buildScenario(c.scenario);
  return runSeed(sc, c.agent, makeStream(c.rootSeed, sc.params.name, c.agent.name, seed));
}

struct Drawn {
  std::string scenario, preset;
  std::vector<std::string> sets;
  std::uint64_t seed;
};

rc::Gen<Drawn> genRun() {
  return rc::gen::apply(
      [](std::string sc, std::string preset, std::string reading, std::uint64_t seed) {
        std::vector<std::string> sets{"epoch.count=40", "maze.change_epoch=21"};  // short runs
        if (!reading.empty()) sets.push_back(reading);
        return Drawn{std::move(sc), std::move(preset), std::move(sets), seed};
      },
      rc::gen::element<std::string>("S1", "S2"),
      rc::gen::element<std::string>("q_tmin0.05", "q_tmin1.5", "q_tmin2", "rbe", "dae", "rbdae", "egreedy_q", "dynaq"),
      rc::gen::element<std::string>("", "temperature.reset=episode", "recency.scope=state", "detector.test=as-printed",
                                    "learning.rate_decay=0.99", "metrics.slip_values=deterministic"),
      rc::gen::inRange<std::uint64_t>(0, 1000000));
}

RC_GTEST_PROP(Slip, E3_ZeroIsTheDeterministicMazeBitForBit, ()) {
  const Drawn d = *genRun();
  auto zero = d.sets;
  zero.push_back("dynamics.slip=0");
  RC_ASSERT(sameRecords(run(d.scenario, d.preset, zero, d.seed), run(d.scenario, d.preset, d.sets, d.seed)));
}

RC_GTEST_PROP(Slip, E3_PositiveSlipGivesValidRecordsThatDiffer, ()) {
  const Drawn d = *genRun();
  auto slip = d.sets;
  slip.push_back("dynamics.slip=" + *rc::gen::element<std::string>("0.05", "0.1", "0.2", "1"));
  const auto slipped = run(d.scenario, d.preset, slip, d.seed);
  const auto plain = run(d.scenario, d.preset, d.sets, d.seed);
  RC_ASSERT(slipped.size() == plain.size());
  for (const auto& r : slipped) {
    RC_ASSERT(r.steps >= 1);
    RC_ASSERT(std::isfinite(r.estimationError));
    RC_ASSERT(r.estimationError >= 0);
  }
  RC_ASSERT(!sameRecords(slipped, plain));
}

}  // namespace
}  // namespace twofacets
