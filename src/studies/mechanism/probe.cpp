#include "studies/mechanism/probe.hpp"

#include <algorithm>
#include <mutex>

#include "core/parallel.hpp"
#include "explore/boltzmann.hpp"

namespace twofacets::study {

ChoiceMeasure measureChoice(const ChoiceProbe& c) {
  ChoiceMeasure m;
  const double top = *std::max_element(c.q.begin(), c.q.end());
  m.greedy = c.q[static_cast<std::size_t>(c.action)] == top;
  const auto w = boltzmannWeights(c.drawn, c.temperature);
  const double sum = ((w[0] + w[1]) + w[2]) + w[3];  // B1's order
  double onTop = 0;
  for (std::size_t a = 0; a < kActions; ++a)
    if (c.q[a] == top) onTop += w[a];
  m.pGreedy = onTop / sum;
  // The largest, the second largest (a tie counts twice) and the smallest open value.
  double first = 0, second = 0, least = 0;
  int n = 0;
  for (int a = 0; a < kActions; ++a) {
    if (c.env->step(c.state, a).kind == StepKind::Bump) continue;
    const double v = c.q[static_cast<std::size_t>(a)];
    if (n == 0) first = least = v;
    else {
      if (v > first) second = first, first = v;
      else if (n == 1 || v > second) second = v;
      least = std::min(least, v);
    }
    ++n;
  }
  m.hasSpread = n >= 2;
  if (m.hasSpread) {
    m.spread = first - least;
    m.gap = first - second;
  }
  return m;
}

ProbedSeed runProbedSeed(const Scenario& scenario, const AgentParams& agent, std::uint64_t rootSeed,
                         std::uint64_t seed) {
  ProbedSeed out;
  out.result.seed = seed;
  out.probe.resize(static_cast<std::size_t>(scenario.params.epochs));
  const ChoiceSink sink = [&out](const ChoiceProbe& c) {
    if (!c.atFloor) return;
    const ChoiceMeasure m = measureChoice(c);
    ProbeEpoch& e = out.probe[static_cast<std::size_t>(c.epoch - 1)];
    ++e.floorSteps;
    e.greedy += m.greedy ? 1 : 0;
    e.pGreedy += m.pGreedy;
    if (m.hasSpread) {
      ++e.spreadSteps;
      e.spread += m.spread;
      e.gap += m.gap;
    }
  };
  out.result.epochs =
      runSeedProbed(scenario, agent, makeStream(rootSeed, scenario.params.name, agent.name, seed), sink);
  return out;
}

std::vector<ProbedSeed> runProbedSeeds(const Scenario& scenario, const AgentParams& agent, std::uint64_t rootSeed,
                                       SeedRange seeds, int threads, const ProgressFn& progress) {
  std::vector<ProbedSeed> out(seeds.count());
  std::uint64_t done = 0;
  std::mutex progressLock;
  forEachIndex(static_cast<std::size_t>(seeds.count()), threads, [&](std::size_t i) {
    out[i] = runProbedSeed(scenario, agent, rootSeed, seeds.first + i);
    if (progress) {
      std::lock_guard lock(progressLock);
      progress(++done, seeds.count());
    }
  });
  return out;
}

}  // namespace twofacets::study
