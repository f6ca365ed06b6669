// W1 (spec/algorithms.md): the coordination game's file, and its refusals, one line each at the
// value's file:line:col.
#include <gtest/gtest.h>

#include <regex>

#include "core/error.hpp"
#include "studies/game/game_spec.hpp"
#include "test_util.hpp"

namespace twofacets::game {
namespace {

const std::string kGood = R"([game]
rounds = 100
payoff = [[1.0, 0.0], [0.0, 2]]
epoch_rounds = 0
[opponent]
strategies = [[0.9, 0.1], [0.2, 0.8]]
switch_rounds = [41]
[recoordination]
run = 3
basis = "greedy"
[agent.learning]
gamma = 0.5
)";

TEST(GameSpec, TheProjectsGameReadsAsItsCommentsSay) {
  const GameSpec g = loadGame(test::specPath("games/coordination.toml"));
  EXPECT_EQ(g.name, "coordination");
  EXPECT_EQ(g.rounds, 4000);
  ASSERT_EQ(g.segments.size(), 4u);
  const long long from[] = {1, 1001, 2001, 3001}, last[] = {1000, 2000, 3000, 4000};
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_EQ(g.segments[j].fromRound, from[j]);
    EXPECT_EQ(g.segments[j].lastRound, last[j]);
    EXPECT_EQ(g.segments[j].bestResponse, static_cast<int>(j % 2));  // the majority flips at every switch
  }
  EXPECT_EQ(g.recoordinationRun, 10);
  EXPECT_EQ(g.basis, RecoordinationBasis::Action);
  EXPECT_EQ(g.epochRounds, 0);
  EXPECT_EQ(g.payoff[0][0], 1.0);
  EXPECT_EQ(g.payoff[0][1], 0.0);
  EXPECT_TRUE(g.agentOverlay.has("learning.gamma"));
}

TEST(GameSpec, SegmentsBestResponsesAndTheAgentTable) {
  test::TempDir dir;
  const GameSpec g = loadGame(dir.write("g.toml", kGood));
  ASSERT_EQ(g.segments.size(), 2u);
  EXPECT_EQ(g.segments[0].lastRound, 40);
  EXPECT_EQ(g.segments[1].fromRound, 41);
  EXPECT_EQ(g.segments[1].lastRound, 100);
  EXPECT_EQ(g.segments[0].bestResponse, 0);  // 0.9 against 0.2
  EXPECT_EQ(g.segments[1].bestResponse, 1);  // 0.2 against 1.6
  EXPECT_EQ(&g.segmentOf(40), &g.segments[0]);
  EXPECT_EQ(&g.segmentOf(41), &g.segments[1]);
  EXPECT_EQ(g.basis, RecoordinationBasis::Greedy);
  EXPECT_EQ(g.agentOverlay.number("learning.gamma"), 0.5);
  EXPECT_TRUE(test::startsWith(g.agentOverlay.origin("learning.gamma"), dir.path() + "/g.toml:12:"));
}

struct Bad {
  const char* from;
  const char* to;
  int line;
  const char* says;
};

TEST(GameSpec, BadDataIsOneLineAtItsPlace) {
  const Bad cases[] = {
      {"payoff = [[1.0, 0.0], [0.0, 2]]", "payoff = [[1.0, 0.0, 3.0], [0.0, 2]]", 3, "must be an array of 2 numbers"},
      {"payoff = [[1.0, 0.0], [0.0, 2]]", "payoff = [[1.0, 0.0]]", 3, "2 x 2 matrix"},
      {"payoff = [[1.0, 0.0], [0.0, 2]]", "payoff = [[1.0, 0.0], [0.0, \"x\"]]", 3, "must be a number"},
      {"payoff = [[1.0, 0.0], [0.0, 2]]", "payoff = [[1.0, 0.0], [0.0, inf]]", 3, "must be finite"},
      {"switch_rounds = [41]", "switch_rounds = [101]", 7, "at most game.rounds"},
      {"switch_rounds = [41]", "switch_rounds = [1]", 7, "must be after"},
      {"switch_rounds = [41]", "switch_rounds = [41, 50]", 7, "one round fewer"},
      {"[[0.9, 0.1], [0.2, 0.8]]", "[[1.1, -0.1], [0.2, 0.8]]", 6, "a probability must lie in [0, 1]"},
      {"[[0.9, 0.1], [0.2, 0.8]]", "[[0.9, 0.2], [0.2, 0.8]]", 6, "must sum to 1"},
      {"[[1.0, 0.0], [0.0, 2]]", "[[1.0, 0.0], [1.0, 0.0]]", 6, "same expected payoff"},
      // Issue 23: payoffs whose sums overflow, a game without a coordination problem, a switch
      // that changes nothing.
      {"payoff = [[1.0, 0.0], [0.0, 2]]", "payoff = [[1e7, 0.0], [0.0, 2]]", 3, "must lie in [-1e6, 1e6]"},
      {"payoff = [[1.0, 0.0], [0.0, 2]]", "payoff = [[1.0, 3.0], [0.0, 2]]", 3, "action 0 strictly dominates action 1"},
      {"[[0.9, 0.1], [0.2, 0.8]]", "[[0.9, 0.1], [0.9, 0.1]]", 6, "strategy 2 is strategy 1 again"},
      {"run = 3", "run = 0", 9, "whole number from 1"},
      {"basis = \"greedy\"", "basis = \"outcome\"", 10, "expected action or greedy"},
      {"rounds = 100", "rounds = 100\nturns = 3", 3, "unknown key 'turns'"},
  };
  for (const auto& c : cases) {
    std::string text = kGood;
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, std::string(c.from).size(), c.to);
    test::TempDir dir;
    const std::string path = dir.write("g.toml", text);
    const std::string msg = test::inputErrorOf([&] { loadGame(path); });
    EXPECT_TRUE(test::oneLine(msg)) << msg;
    EXPECT_TRUE(test::startsWith(msg, path + ":" + std::to_string(c.line) + ":")) << c.to << " -> " << msg;
    EXPECT_NE(msg.find(c.says), std::string::npos) << c.to << " -> " << msg;
  }
}

TEST(GameSpec, AMissingFileOrABadNameIsRefused) {
  EXPECT_NE(test::inputErrorOf([] { loadGame("/no/such/g.toml"); }).find("cannot open"), std::string::npos);
  test::TempDir dir;
  const std::string path = dir.write("a b.toml", kGood);
  EXPECT_NE(test::inputErrorOf([&] { loadGame(path); }).find("R1"), std::string::npos);
}

}  // namespace
}  // namespace twofacets::game
