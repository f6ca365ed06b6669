// L1-L4 (src/learn/q_table.hpp, src/learn/q_update.hpp): the Q-table, the step targets of
// section 3, the blended update and the learning rate.
#include "learn/q_update.hpp"

#include <gtest/gtest.h>

#include "learn/q_table.hpp"

namespace twofacets {
namespace {

const Rewards kPaper{0.0, -2.0, 10.0};  // move, bump, goal
constexpr double kGamma = 0.999;

QTable table(int states, double fill) {
  return QTable{states, std::vector<double>(static_cast<std::size_t>(states * kActions), fill)};
}

TEST(QUpdate, L1_InitialValuesAreUniformInPairOrder) {
  Rng rng = makeStream(5, "q", "init", 0);
  Rng copy = rng;
  const QTable q = initialQ(3, QInit{0.0, 1.0}, rng);
  EXPECT_EQ(q.states, 3);
  ASSERT_EQ(q.q.size(), 12u);
  for (int s = 0; s < 3; ++s)
    for (int a = 0; a < kActions; ++a) {
      const double v = q.at(s, a);
      EXPECT_EQ(v, uniformIn(copy, 0.0, 1.0)) << s << " " << a;  // state-major, N S W E
      EXPECT_GE(v, 0.0);
      EXPECT_LT(v, 1.0);
    }
  EXPECT_TRUE(rng == copy) << "one draw per pair, nothing else";
}

TEST(QUpdate, L1_EmptyIntervalGivesConstantValues) {
  Rng rng = makeStream(5, "q", "init", 1);
  const QTable q = initialQ(2, QInit{3.5, 3.5}, rng);
  for (double v : q.q) EXPECT_EQ(v, 3.5);
}

TEST(QUpdate, L1_ValueIsTheRowMaximum) {
  QTable q = table(2, 0.0);
  q.at(1, 0) = -1;
  q.at(1, 1) = 4;
  q.at(1, 2) = 7;
  q.at(1, 3) = 2;
  EXPECT_EQ(q.value(1), 7.0);
  EXPECT_EQ(q.value(0), 0.0);
  EXPECT_EQ(QTable::pair(1, 2), 6u);
  const auto row = q.row(1);
  EXPECT_EQ(row[3], 2.0);
}

TEST(QUpdate, L2_MoveTargetIsGammaTimesValueOfNextState) {
  // A move into a cell whose V is 10 gives 0 + 0.999 * 10 = 9.99 exactly.
  QTable q = table(2, 0.0);
  q.at(1, 2) = 10;
  EXPECT_EQ(stepTarget(q, 0, Transition{1, StepKind::Move}, kPaper, kGamma), 9.99);
}

TEST(QUpdate, L2_BumpTargetUsesValueOfCurrentState) {
  // A bump at a state with V = 5 gives -2 + 0.999 * 5.
  QTable q = table(2, 0.0);
  q.at(0, 1) = 5;
  q.at(1, 0) = 100;  // not read
  const double t = stepTarget(q, 0, Transition{0, StepKind::Bump}, kPaper, kGamma);
  EXPECT_EQ(t, -2 + 0.999 * 5);
  EXPECT_DOUBLE_EQ(t, 2.995);
}

TEST(QUpdate, L2_GoalTargetIsTheRewardAlone) {
  QTable q = table(2, 0.0);
  q.at(1, 0) = 1000;  // V of the goal is never read: the goal is terminal
  EXPECT_EQ(stepTarget(q, 0, Transition{1, StepKind::Goal}, kPaper, kGamma), 10.0);
}

TEST(QUpdate, L2_MoveCostIsAdded) {
  QTable q = table(2, 0.0);
  q.at(1, 3) = 10;
  const Rewards costly{-1.0, -2.0, 10.0};
  EXPECT_EQ(stepTarget(q, 0, Transition{1, StepKind::Move}, costly, kGamma), -1 + 0.999 * 10);
}

TEST(QUpdate, L3_RateOneGivesExactlyTheTarget) {
  // Section 3's update is an assignment; (1 - 1) q + 1 * target has no rounding.
  EXPECT_EQ(blend(0.123456789, 9.99, 1.0), 9.99);
  EXPECT_EQ(blend(1e300, 9.99, 1.0), 9.99);
  EXPECT_EQ(blend(-7.0, 0.1, 1.0), 0.1);
}

TEST(QUpdate, L3_PartialRateBlends) {
  EXPECT_EQ(blend(2.0, 4.0, 0.5), 3.0);
  EXPECT_EQ(blend(0.0, 10.0, 0.25), 2.5);
  EXPECT_EQ(blend(8.0, 0.0, 0.0), 8.0);  // rate 0 learns nothing
}

TEST(QUpdate, L4_RateDecaysToItsFloor) {
  const LearningRate p{1.0, 0.5, 0.1};
  double r = p.initial;
  r = nextRate(r, p);
  EXPECT_EQ(r, 0.5);
  r = nextRate(r, p);
  EXPECT_EQ(r, 0.25);
  r = nextRate(r, p);
  EXPECT_EQ(r, 0.125);
  r = nextRate(r, p);
  EXPECT_EQ(r, 0.1);  // 0.0625 is below the floor
  EXPECT_EQ(nextRate(r, p), 0.1);
}

TEST(QUpdate, L4_DecayOneKeepsTheRate) {
  const LearningRate paper{1.0, 1.0, 0.0};  // spec/agents/base.toml
  double r = paper.initial;
  for (int i = 0; i < 1000; ++i) r = nextRate(r, paper);
  EXPECT_EQ(r, 1.0);
}

}  // namespace
}  // namespace twofacets
