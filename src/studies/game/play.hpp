#pragma once
// W2-W5 (spec/algorithms.md): one seed of a learner in the repeated coordination game, composed
// of the maze learner's pieces for a one-state, two-action table: B1 (Boltzmann selection),
// B2 (the temperature schedule), X1-X3 (the recency bonus), L3-L4 (the update and the rate),
// D1-D5 (the detector: its pairs are the two actions).
#include <cstdint>
#include <string>
#include <vector>

#include "config/params.hpp"
#include "core/rng.hpp"
#include "studies/game/game_spec.hpp"

namespace twofacets::game {

// What one round leaves for the metrics (W6-W7): the actions, as bytes (a study holds every
// round of every seed of one agent at once).
struct Round {
  std::uint8_t learner = 0;   // the action the learner played
  std::uint8_t opponent = 0;  // the opponent's
  std::uint8_t greedy = 0;    // argmax Q after the round's update (the first of equal values)
  std::uint8_t detected = 0;  // 1 if the detector fired in the round (D5)
};

// W2: the opponent's stream of a seed. Its agent key "#opponent" is no preset's name (R1), so it
// is never a learner's stream, and it is the same for every learner: each seed's opponent plays
// the same actions against every agent (common random numbers).
inline constexpr const char* kOpponentStream = "#opponent";
Rng opponentStream(std::uint64_t rootSeed, const GameSpec& game, std::uint64_t seed);

// The pieces the game composes: B1 selection, no planning. Else an InputError naming the agent.
void checkGameAgent(const AgentParams& agent);

// W3-W5: every round of one seed, the learner drawing from `learner` (R1's stream of (game,
// agent, seed)) and the opponent from `opponent` (W2).
std::vector<Round> playSeed(const GameSpec& game, const AgentParams& agent, Rng learner, Rng opponent);

// W6: the learner's payoff in a round.
inline double payoffOf(const GameSpec& game, const Round& r) { return game.payoff[r.learner][r.opponent]; }
// W6: the pair coordinated: both played the same action.
inline bool coordinated(const Round& r) { return r.learner == r.opponent; }

}  // namespace twofacets::game
