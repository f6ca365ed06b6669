#include "studies/game/play.hpp"

#include <array>
#include <span>

#include "core/error.hpp"
#include "detect/detector.hpp"
#include "explore/boltzmann.hpp"
#include "explore/recency.hpp"
#include "learn/q_table.hpp"
#include "learn/q_update.hpp"
#include "learn/temperature.hpp"

namespace twofacets::game {

Rng opponentStream(std::uint64_t rootSeed, const GameSpec& game, std::uint64_t seed) {
  return makeStream(rootSeed, game.name, kOpponentStream, seed);
}

void checkGameAgent(const AgentParams& agent) {
  if (agent.explore.rule != SelectionRule::Boltzmann)
    throw InputError("agent '" + agent.name + "': the coordination game composes Boltzmann selection (B1) only; "
                     "explore.rule must be \"boltzmann\"");
  if (agent.planning.enabled)
    throw InputError("agent '" + agent.name + "': the coordination game has no planning model (K1-K3); "
                     "planning.enabled must be false");
}

std::vector<Round> playSeed(const GameSpec& game, const AgentParams& agent, Rng learner, Rng opponent) {
  checkGameAgent(agent);
  constexpr int kState = 0;  // the game's only state
  // W3: the set-up, as P1 for a one-state table: L1 draws the two initial values first.
  BasicQTable<kGameActions> q = initialQTable<kGameActions>(1, agent.qInit, learner);
  BasicRecency<kGameActions> recency(1, agent.recency.scope, agent.recency.decay);
  Detector detector(agent.detector.enabled ? static_cast<std::size_t>(kGameActions) : 0, agent.detector);
  const bool selectionBonus = agent.recency.enabled && agent.recency.inSelection;
  const auto& sched = agent.temperature;
  double t = sched.t0;
  double rate = agent.rate.initial;
  std::vector<Round> rounds;
  rounds.reserve(static_cast<std::size_t>(game.rounds));
  for (long long r = 1; r <= game.rounds; ++r) {
    // W5: an epoch of the recency is epochRounds rounds; A1's per-episode reset applies at its start.
    const bool epochStart = game.epochRounds > 0 && (r - 1) % game.epochRounds == 0;
    if (epochStart && sched.reset == TemperatureReset::Episode) t = sched.t0;
    // W4, steps 1-2: X1, B1.
    std::array<double, kGameActions> qp{};
    for (int b = 0; b < kGameActions; ++b) {
      qp[static_cast<std::size_t>(b)] = q.at(kState, b);
      if (selectionBonus) qp[static_cast<std::size_t>(b)] += agent.recency.bonus(recency.value(kState, b));
    }
    const int a = sampleBoltzmann(std::span<const double, kGameActions>(qp), t, learner);
    if (agent.recency.enabled) recency.choose(kState, a);  // 3, X2
    t = nextTemperature(t, sched);                          // 4, B2
    // 5: the opponent's action, one R2 draw of its own stream per round.
    const Strategy& p = game.segmentOf(r).strategy;
    const int b = uniform01(opponent) < p[0] ? 0 : 1;
    // 6-7: the payoff and L2 for a state that returns to itself: r + gamma V, V before the update.
    const double reward = game.payoff[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
    const double target = reward + agent.gamma * q.value(kState);
    const double before = q.at(kState, a);
    const bool testNow = agent.detector.when == DetectWhen::Always || atFloor(t, sched);          // 8, D1
    const auto pair = BasicQTable<kGameActions>::pair(kState, a);
    const bool detected = agent.detector.enabled && detector.observe(pair, target, before, testNow);  // 9, D1-D4
    q.at(kState, a) = blend(before, target, rate);                                                // 10, L3
    rate = nextRate(rate, agent.rate);                                                            // L4
    if (detected) {                                                                               // 11, D5
      t = sched.t0;
      if (agent.detector.resetRate) rate = agent.rate.initial;
      if (agent.detector.clear == DetectClear::Pair) detector.clear(pair);
      else if (agent.detector.clear == DetectClear::All) detector.clearAll();
    }
    // 12: X3 at the end of a recency epoch.
    if (agent.recency.enabled && game.epochRounds > 0 && r % game.epochRounds == 0) recency.endEpoch();
    const int greedy = q.at(kState, 1) > q.at(kState, 0) ? 1 : 0;  // the first of equal maxima
    rounds.push_back({static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(greedy),
                      static_cast<std::uint8_t>(detected)});
  }
  return rounds;
}

}  // namespace twofacets::game
