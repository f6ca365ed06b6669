// W2-W7 (spec/algorithms.md): one seed of the coordination game, its streams and its metrics.
#include <gtest/gtest.h>

#include <span>

#include "config/spec.hpp"
#include "explore/boltzmann.hpp"
#include "studies/game/metrics.hpp"
#include "studies/game/play.hpp"
#include "studies/game/study.hpp"
#include "learn/q_table.hpp"
#include "test_util.hpp"

namespace twofacets::game {
namespace {

GameSpec projectGame() { return loadGame(test::specPath("games/coordination.toml")); }
AgentParams agent(const std::string& name) { return resolveGameAgent(test::specDir(), name, projectGame()).params; }

TEST(GamePlay, TheGamesKeysAreLaidOverThePresetsAndNothingElse) {
  const AgentParams dae = agent("dae");
  EXPECT_EQ(dae.gamma, 0.0);
  EXPECT_EQ(dae.rate.decay, 0.99);
  EXPECT_EQ(dae.rate.floor, 0.05);
  EXPECT_TRUE(dae.detector.enabled);
  EXPECT_EQ(dae.temperature.floor, 0.05);
  EXPECT_EQ(agent("q_tmin1.5").temperature.floor, 1.5);
  EXPECT_TRUE(agent("rbe").recency.enabled);
}

TEST(GamePlay, AnAgentThePiecesDoNotComposeIsRefused) {
  const std::string msg = test::inputErrorOf([] { agent("dynaq"); });
  EXPECT_NE(msg.find("dynaq"), std::string::npos) << msg;
}

// W2-W4: the first round is L1's two draws, then B1's one draw from the learner's stream on
// Q (no bonus yet: R = 0 with weight w gives +0), and the opponent's first R2 draw.
TEST(GamePlay, TheFirstRoundIsTheRulesOwnDraws) {
  const GameSpec g = projectGame();
  for (const char* name : {"q_tmin0.05", "dae", "rbe"}) {
    const AgentParams a = agent(name);
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      Rng learner = makeStream(2006, g.name, name, seed);
      Rng opp = opponentStream(2006, g, seed);
      const auto rounds = playSeed(g, a, learner, opp);
      ASSERT_EQ(rounds.size(), 4000u);
      const auto q = initialQTable<2>(1, a.qInit, learner);
      EXPECT_EQ(rounds[0].learner, sampleBoltzmann(q.row(0), a.temperature.t0, learner)) << name << " " << seed;
      EXPECT_EQ(rounds[0].opponent, uniform01(opp) < 0.9 ? 0 : 1);
    }
  }
}

TEST(GamePlay, EveryAgentFacesTheSameOpponentInASeedAndRunsAreRepeatable) {
  const GameSpec g = projectGame();
  const auto q = playSeed(g, agent("q_tmin0.05"), makeStream(2006, g.name, "q_tmin0.05", 7), opponentStream(2006, g, 7));
  const auto d = playSeed(g, agent("dae"), makeStream(2006, g.name, "dae", 7), opponentStream(2006, g, 7));
  const auto d2 = playSeed(g, agent("dae"), makeStream(2006, g.name, "dae", 7), opponentStream(2006, g, 7));
  bool learnersDiffer = false;
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_EQ(q[i].opponent, d[i].opponent) << i;
    EXPECT_EQ(d[i].learner, d2[i].learner);
    EXPECT_EQ(d[i].detected, d2[i].detected);
    learnersDiffer = learnersDiffer || q[i].learner != d[i].learner;
  }
  EXPECT_TRUE(learnersDiffer);
  // The opponent's stream is not a learner's.
  Rng a = opponentStream(2006, g, 7), b = makeStream(2006, g.name, "dae", 7);
  EXPECT_NE(a(), b());
}

// The opponent plays its strategy: over 100 seeds, action 0 in segment 1 (0.9) and in segment
// 2 (0.1); n = 100,000 a segment, sd sqrt(n p q) = 94.9; the bound 600 is 6.3 sd (p < 1e-9).
TEST(GamePlay, TheOpponentPlaysItsMixedStrategyPerSegment) {
  const GameSpec g = projectGame();
  const AgentParams a = agent("q_tmin0.05");
  long long zeros1 = 0, zeros2 = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    const auto r = playSeed(g, a, makeStream(2006, g.name, "q_tmin0.05", seed), opponentStream(2006, g, seed));
    for (std::size_t i = 0; i < 1000; ++i) zeros1 += r[i].opponent == 0;
    for (std::size_t i = 1000; i < 2000; ++i) zeros2 += r[i].opponent == 0;
  }
  EXPECT_LT(std::abs(zeros1 - 90000), 600) << zeros1;
  EXPECT_LT(std::abs(zeros2 - 10000), 600) << zeros2;
}

// A learner at the low floor that has learnt segment 1 plays its best response most of the
// time; one at a uniform choice (floor huge against payoffs of 1) near half the time: the
// learning acts on the payoff (about 0.9 x 0.9 + 0.1 x 0.1 = 0.82 coordination at best).
TEST(GamePlay, LearningCoordinatesAndAHugeFloorDoesNot) {
  const GameSpec g = projectGame();
  AgentParams low = agent("q_tmin0.05"), flat = low;
  flat.temperature.t0 = 1e6;
  flat.temperature.floor = 1e6;
  double lowRate = 0, flatRate = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    lowRate += summariseSeed(g, playSeed(g, low, makeStream(2006, g.name, "x", seed), opponentStream(2006, g, seed)))[0].coordinationRate;
    flatRate += summariseSeed(g, playSeed(g, flat, makeStream(2006, g.name, "x", seed), opponentStream(2006, g, seed)))[0].coordinationRate;
  }
  EXPECT_GT(lowRate / 50, 0.7);
  EXPECT_NEAR(flatRate / 50, 0.5, 0.03);  // 50,000 rounds: sd 0.0022
}

TEST(GameMetrics, RecoordinationIsTheStartOfTheFirstFullRun) {
  const std::vector<std::uint8_t> m{0, 1, 1, 0, 1, 1, 1, 0};
  EXPECT_EQ(recoordinationRounds(m, 3).rounds, 4);
  EXPECT_FALSE(recoordinationRounds(m, 3).censored);
  EXPECT_EQ(recoordinationRounds(m, 1).rounds, 1);
  EXPECT_EQ(recoordinationRounds(m, 2).rounds, 1);
  const auto none = recoordinationRounds(m, 4);
  EXPECT_TRUE(none.censored);
  EXPECT_EQ(none.rounds, 8);
  const std::vector<std::uint8_t> all(5, 1);
  EXPECT_EQ(recoordinationRounds(all, 5).rounds, 0);
  EXPECT_TRUE(recoordinationRounds(all, 6).censored);
}

TEST(GameMetrics, SegmentsSummariseTheirOwnRounds) {
  test::TempDir dir;
  const GameSpec g = loadGame(dir.write("g.toml", "[game]\nrounds = 6\npayoff = [[1, 0], [0, 1]]\nepoch_rounds = 0\n"
                                                  "[opponent]\nstrategies = [[1, 0], [0, 1]]\nswitch_rounds = [4]\n"
                                                  "[recoordination]\nrun = 2\nbasis = \"action\"\n"));
  // learner, opponent, greedy, detected
  const std::vector<Round> r{{1, 0, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 1}, {0, 1, 0, 0}, {1, 1, 1, 0}, {1, 1, 0, 0}};
  const auto s = summariseSeed(g, r);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].payoffMean, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s[0].coordinationRate, 2.0 / 3.0);
  EXPECT_EQ(s[0].recoordination.rounds, 1);
  EXPECT_EQ(s[0].detections, 1);
  EXPECT_EQ(s[1].recoordination.rounds, 1);  // rounds 5-6 play 1, the new best response
  EXPECT_DOUBLE_EQ(meanPayoff(g, r, 4, 6), 2.0 / 3.0);
}

}  // namespace
}  // namespace twofacets::game
