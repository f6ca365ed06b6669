// X1-X3 (src/explore/recency.hpp): the recency values of RBE. Hand-worked sequences, and the
// fast Recency (eager epoch-end fold, X3) against the literal RecencyTable (exact equality,
// not nearness).
#include "explore/recency.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/rng.hpp"

namespace twofacets {
namespace {

constexpr double kDecay = 0.8;  // section 3: "discounted by 0.8 each epoch"

struct Step {
  int state;  // -1: end of epoch
  int action;
};
constexpr Step kEnd{-1, -1};

// Applies one step to both implementations.
void apply(Recency& fast, RecencyTable& table, Step st) {
  if (st.state < 0) {
    fast.endEpoch();
    table.endEpoch();
  } else {
    fast.choose(st.state, st.action);
    table.choose(st.state, st.action);
  }
}

// Every value of both, compared exactly.
void expectSame(Recency& fast, const RecencyTable& table, int states, const char* when) {
  for (int s = 0; s < states; ++s)
    for (int a = 0; a < kActions; ++a)
      ASSERT_EQ(fast.value(s, a), table.value(s, a)) << when << ": R(" << s << "," << a << ")";
}

// The hand-written sequence: (0,N) (0,S) (1,E), epoch end, (0,N), epoch end, (1,N).
const std::vector<Step> kSequence{{0, 0}, {0, 1}, {1, 3}, kEnd, {0, 0}, kEnd, {1, 0}};

TEST(Recency, X1_StartsAtZero) {
  Recency fast(3, RecencyScope::Global, kDecay);
  RecencyTable table(3, RecencyScope::Global, kDecay);
  for (int s = 0; s < 3; ++s)
    for (int a = 0; a < kActions; ++a) {
      EXPECT_EQ(fast.value(s, a), 0.0);
      EXPECT_EQ(table.value(s, a), 0.0);
    }
}

TEST(Recency, X2_ChosenPairIsZeroAfterChoose) {
  for (auto scope : {RecencyScope::Global, RecencyScope::State}) {
    Recency fast(2, scope, kDecay);
    RecencyTable table(2, scope, kDecay);
    for (int i = 0; i < 5; ++i) apply(fast, table, {0, 2});
    apply(fast, table, {0, 1});
    apply(fast, table, kEnd);
    apply(fast, table, {1, 1});
    apply(fast, table, {0, 3});
    EXPECT_GT(fast.value(0, 2), 0.0);
    apply(fast, table, {0, 2});
    EXPECT_EQ(fast.value(0, 2), 0.0);
    EXPECT_EQ(table.value(0, 2), 0.0);
    EXPECT_EQ(table.count(0, 2), 0);
    EXPECT_EQ(table.decayed(0, 2), 0.0);
  }
}

TEST(Recency, X2_X3_GlobalHandWorked) {
  Recency fast(2, RecencyScope::Global, kDecay);
  RecencyTable table(2, RecencyScope::Global, kDecay);
  // Global: every other pair of the table grows by 1 per step.
  apply(fast, table, {0, 0});
  apply(fast, table, {0, 1});
  apply(fast, table, {1, 3});
  // R(0,0) = 2, R(0,1) = 1, R(1,3) = 0, the other five pairs 3.
  const std::array<double, kActions> row0{2, 1, 3, 3}, row1{3, 3, 3, 0};
  EXPECT_EQ(fast.row(0), row0);
  EXPECT_EQ(fast.row(1), row1);
  EXPECT_EQ(table.count(0, 2), 3);
  apply(fast, table, kEnd);
  // X3: everything times 0.8.
  EXPECT_EQ(fast.value(0, 0), 0.8 * 2);
  EXPECT_EQ(fast.value(0, 0), 1.6);
  EXPECT_EQ(fast.value(0, 1), 0.8);
  EXPECT_EQ(fast.value(1, 3), 0.0);
  EXPECT_EQ(fast.value(0, 2), 0.8 * 3);
  EXPECT_EQ(fast.value(1, 0), 0.8 * 3);
  EXPECT_DOUBLE_EQ(fast.value(1, 0), 2.4);
  EXPECT_EQ(table.count(1, 0), 0);
  EXPECT_EQ(table.decayed(1, 0), 0.8 * 3);
  apply(fast, table, {0, 0});
  EXPECT_EQ(fast.value(0, 0), 0.0);
  EXPECT_EQ(fast.value(0, 1), 0.8 + 1);
  EXPECT_EQ(fast.value(1, 3), 1.0);
  EXPECT_EQ(fast.value(1, 1), 0.8 * 3 + 1);
  apply(fast, table, kEnd);
  EXPECT_EQ(fast.value(0, 0), 0.0);
  EXPECT_EQ(fast.value(0, 1), 0.8 * (0.8 + 1));
  EXPECT_DOUBLE_EQ(fast.value(0, 1), 1.44);
  EXPECT_EQ(fast.value(1, 3), 0.8);
  EXPECT_EQ(fast.value(0, 3), 0.8 * (0.8 * 3 + 1));
  EXPECT_DOUBLE_EQ(fast.value(0, 3), 2.72);
  apply(fast, table, {1, 0});
  EXPECT_EQ(fast.value(1, 0), 0.0);
  EXPECT_EQ(fast.value(1, 3), 0.8 + 1);
  EXPECT_EQ(fast.value(0, 2), 0.8 * (0.8 * 3 + 1) + 1);
  expectSame(fast, table, 2, "end of the sequence");
}

TEST(Recency, X2_X3_StateScopeHandWorked) {
  Recency fast(2, RecencyScope::State, kDecay);
  RecencyTable table(2, RecencyScope::State, kDecay);
  // State: only the other actions of the current state grow.
  apply(fast, table, {0, 0});
  apply(fast, table, {0, 1});
  apply(fast, table, {1, 3});
  const std::array<double, kActions> row0{1, 0, 2, 2}, row1{1, 1, 1, 0};
  EXPECT_EQ(fast.row(0), row0);
  EXPECT_EQ(fast.row(1), row1);
  apply(fast, table, kEnd);
  const std::array<double, kActions> row0e{0.8, 0, 0.8 * 2, 0.8 * 2}, row1e{0.8, 0.8, 0.8, 0};
  EXPECT_EQ(fast.row(0), row0e);
  EXPECT_EQ(fast.row(1), row1e);
  apply(fast, table, {0, 0});
  const std::array<double, kActions> row0s{0, 1, 0.8 * 2 + 1, 0.8 * 2 + 1};
  EXPECT_EQ(fast.row(0), row0s);
  EXPECT_EQ(fast.row(1), row1e);  // state 1 was not visited: unchanged
  apply(fast, table, kEnd);
  EXPECT_EQ(fast.value(0, 1), 0.8);
  EXPECT_EQ(fast.value(0, 2), 0.8 * (0.8 * 2 + 1));
  EXPECT_DOUBLE_EQ(fast.value(0, 2), 2.08);
  EXPECT_EQ(fast.value(1, 0), 0.8 * 0.8);
  EXPECT_DOUBLE_EQ(fast.value(1, 0), 0.64);
  apply(fast, table, {1, 0});
  const std::array<double, kActions> row1f{0, 0.8 * 0.8 + 1, 0.8 * 0.8 + 1, 1};
  EXPECT_EQ(fast.row(1), row1f);
  expectSame(fast, table, 2, "end of the sequence");
}

TEST(Recency, X1_X3_LazyEqualsTableOnTheHandSequenceReadingEveryStep) {
  for (auto scope : {RecencyScope::Global, RecencyScope::State}) {
    SCOPED_TRACE(toString(scope));
    Recency fast(2, scope, kDecay);
    RecencyTable table(2, scope, kDecay);
    for (const Step& st : kSequence) {
      apply(fast, table, st);
      expectSame(fast, table, 2, "after a step");
    }
  }
}

TEST(Recency, X1_X3_LazyEqualsTableOnTheHandSequenceReadingOnlyAtTheEnd) {
  // Reads refresh rows lazily; reading only at the end makes the fast side replay every
  // missed epoch end at once.
  for (auto scope : {RecencyScope::Global, RecencyScope::State}) {
    SCOPED_TRACE(toString(scope));
    Recency fast(2, scope, kDecay);
    RecencyTable table(2, scope, kDecay);
    for (const Step& st : kSequence) apply(fast, table, st);
    expectSame(fast, table, 2, "at the end");
  }
}

TEST(Recency, X1_X3_LazyEqualsTableOnALongRandomSequence) {
  // As the runner uses it: read the current state's row, choose, sometimes end the epoch.
  // Many states are left unvisited for several epochs, so missed epoch ends are replayed.
  for (auto scope : {RecencyScope::Global, RecencyScope::State}) {
    SCOPED_TRACE(toString(scope));
    const int states = 20;
    Recency fast(states, scope, kDecay);
    RecencyTable table(states, scope, kDecay);
    Rng rng = makeStream(1, "recency", toString(scope), 0);
    for (int i = 0; i < 5000; ++i) {
      if (uniformBelow(rng, 40) == 0) {
        apply(fast, table, kEnd);
        continue;
      }
      // Mostly the first few states, occasionally a far one.
      const auto s = static_cast<int>(uniformBelow(rng, 10) == 0 ? uniformBelow(rng, states) : uniformBelow(rng, 3));
      const auto a = static_cast<int>(uniformBelow(rng, kActions));
      const auto r = fast.row(s);
      for (int b = 0; b < kActions; ++b)
        ASSERT_EQ(r[static_cast<std::size_t>(b)], table.value(s, b)) << "step " << i;
      apply(fast, table, {s, a});
    }
    expectSame(fast, table, states, "at the end");
  }
}

TEST(Recency, X2_TableCountGrowsByExactlyOnePerStep) {
  RecencyTable global(3, RecencyScope::Global, kDecay);
  for (int i = 1; i <= 10; ++i) {
    global.choose(0, 0);
    EXPECT_EQ(global.count(2, 1), i);
    EXPECT_EQ(global.count(0, 0), 0);
    EXPECT_EQ(global.count(0, 1), i);
  }
  RecencyTable state(3, RecencyScope::State, kDecay);
  for (int i = 1; i <= 10; ++i) {
    state.choose(0, 0);
    EXPECT_EQ(state.count(2, 1), 0);  // another state: not in scope
    EXPECT_EQ(state.count(0, 1), i);
  }
}

TEST(Recency, X3_EpochEndWithNoStepsStillDecays) {
  Recency fast(1, RecencyScope::Global, kDecay);
  RecencyTable table(1, RecencyScope::Global, kDecay);
  apply(fast, table, {0, 0});
  apply(fast, table, {0, 0});
  apply(fast, table, kEnd);
  apply(fast, table, kEnd);
  apply(fast, table, kEnd);
  EXPECT_EQ(fast.value(0, 1), 0.8 * (0.8 * (0.8 * 2)));
  expectSame(fast, table, 1, "after three epoch ends");
}

TEST(Recency, A5_ScopeNames) {
  EXPECT_EQ(parseRecencyScope("global"), RecencyScope::Global);
  EXPECT_EQ(parseRecencyScope("state"), RecencyScope::State);
  EXPECT_EQ(toString(RecencyScope::Global), "global");
  EXPECT_EQ(toString(RecencyScope::State), "state");
  EXPECT_THROW((void)parseRecencyScope("pair"), std::invalid_argument);
}

}  // namespace
}  // namespace twofacets
