#include "studies/game/metrics.hpp"

#include <stdexcept>

namespace twofacets::game {

Recoordination recoordinationRounds(std::span<const std::uint8_t> matches, int k) {
  const auto n = static_cast<long long>(matches.size());
  long long streak = 0;  // matches ending at round i
  for (long long i = 0; i < n; ++i) {
    streak = matches[static_cast<std::size_t>(i)] ? streak + 1 : 0;
    if (streak >= k) return {i - k + 1, false};
  }
  return {n, true};
}

std::vector<SegmentSummary> summariseSeed(const GameSpec& game, std::span<const Round> rounds) {
  if (static_cast<long long>(rounds.size()) != game.rounds) throw std::invalid_argument("summariseSeed: rounds != game.rounds");
  std::vector<SegmentSummary> out;
  std::vector<std::uint8_t> matches;
  for (std::size_t j = 0; j < game.segments.size(); ++j) {
    const Segment& s = game.segments[j];
    const auto first = static_cast<std::size_t>(s.fromRound - 1), last = static_cast<std::size_t>(s.lastRound - 1);
    SegmentSummary sum;
    sum.segment = static_cast<int>(j + 1);
    matches.clear();
    double payoff = 0;
    long long together = 0;
    for (std::size_t i = first; i <= last; ++i) {
      const Round& r = rounds[i];
      payoff += payoffOf(game, r);
      together += coordinated(r) ? 1 : 0;
      sum.detections += r.detected;
      const int basis = game.basis == RecoordinationBasis::Action ? r.learner : r.greedy;
      matches.push_back(basis == s.bestResponse ? 1 : 0);
    }
    const auto length = static_cast<double>(last - first + 1);
    sum.payoffMean = payoff / length;
    sum.coordinationRate = static_cast<double>(together) / length;
    sum.recoordination = recoordinationRounds(matches, game.recoordinationRun);
    out.push_back(sum);
  }
  return out;
}

double meanPayoff(const GameSpec& game, std::span<const Round> rounds, long long first, long long last) {
  if (first < 1 || last < first || last > static_cast<long long>(rounds.size()))
    throw std::invalid_argument("meanPayoff: window outside the rounds");
  double sum = 0;
  for (long long r = first; r <= last; ++r) sum += payoffOf(game, rounds[static_cast<std::size_t>(r - 1)]);
  return sum / static_cast<double>(last - first + 1);
}

}  // namespace twofacets::game
