#pragma once
// W1 (spec/algorithms.md): the repeated 2 x 2 coordination game as data (spec/games/*.toml): the
// learner's payoff matrix, the rounds, the opponent's mixed strategies and the rounds at which
// it switches between them, the re-coordination metric's reading (W7, A23), the recency epoch
// (W5, A24) and the agent keys the game's protocol fixes for every learner (A22).
#include <array>
#include <string>
#include <vector>

#include "config/settings.hpp"

namespace twofacets::game {

// One state, two actions (0 and 1) for the learner and for the opponent.
inline constexpr int kGameActions = 2;
using Strategy = std::array<double, kGameActions>;  // P(opponent plays b), b = 0, 1; sums to 1

// A23: what "the learner has re-coordinated" looks at.
enum class RecoordinationBasis {
  Action,  // the action the learner played in the round
  Greedy,  // its greedy action after the round's update (argmax Q, the first of equal values)
};
RecoordinationBasis parseRecoordinationBasis(const std::string& s);  // throws std::invalid_argument
const char* toString(RecoordinationBasis b);

struct Segment {
  long long fromRound = 1;  // the first round the strategy is in force
  long long lastRound = 1;  // its last round
  Strategy strategy{};
  int bestResponse = 0;  // the learner's action of the larger expected payoff against it (unique)
  std::string where;     // file:line:col of the switch round it starts at ("" for the first)
};

struct GameSpec {
  std::string name;  // the file's stem: the experiment of the streams (R1, W2)
  std::string path, sha256;
  long long rounds = 0;
  std::array<std::array<double, kGameActions>, kGameActions> payoff{};  // [learner action][opponent action]
  std::vector<Segment> segments;  // in round order, the first from round 1, the last to `rounds`
  int recoordinationRun = 1;      // W7's k
  RecoordinationBasis basis = RecoordinationBasis::Action;
  long long epochRounds = 0;  // W5: X3's decay every this many rounds; 0: never (A24)
  Settings agentOverlay;      // the [agent] table, laid over every preset (A22)

  const Segment& segmentOf(long long round) const;
};

// Reads and checks a game file. Every problem (a payoff matrix that is not 2 x 2 finite numbers,
// a strategy that is not two probabilities in [0, 1] summing to 1, switch rounds not increasing
// within 2..rounds, a tied best response, an unknown key) is one InputError "file:line:col: why".
GameSpec loadGame(const std::string& path);

}  // namespace twofacets::game
