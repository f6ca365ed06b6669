#pragma once
// W6-W7 (spec/algorithms.md): what a seed's rounds are measured by: the payoff and whether the
// pair coordinated, per round; per segment of the opponent's schedule, the rounds until the
// learner re-coordinated with the opponent's new strategy.
#include <cstdint>
#include <span>
#include <vector>

#include "studies/game/game_spec.hpp"
#include "studies/game/play.hpp"

namespace twofacets::game {

// W7 on one segment: `matches[i]` says whether round from + i met the basis (the learner's
// action, or its greedy action, equals the segment's best response). The rounds until
// re-coordination are the smallest f with matches[f .. f + k - 1] all true, f + k <= size;
// `censored` (and the value size, the segment's length) if there is none.
struct Recoordination {
  long long rounds = 0;
  bool censored = false;
};
Recoordination recoordinationRounds(std::span<const std::uint8_t> matches, int k);

struct SegmentSummary {
  int segment = 1;  // 1-based: segment 1 is the opponent's first strategy, segment j > 1 follows switch j - 1
  double payoffMean = 0;        // W6, over the segment's rounds
  double coordinationRate = 0;  // W6, the share of its rounds in which the pair coordinated
  Recoordination recoordination;  // W7 (segment 1: from round 1, the first coordination)
  int detections = 0;
};

// W6-W7 for every segment of the game, in order.
std::vector<SegmentSummary> summariseSeed(const GameSpec& game, std::span<const Round> rounds);

// W6: the mean payoff over rounds first..last (1-based, inclusive).
double meanPayoff(const GameSpec& game, std::span<const Round> rounds, long long first, long long last);

}  // namespace twofacets::game
