// X1-X3 on a table of two actions (BasicRecency<2>, the coordination game's, W5): the rule's
// numbers worked by hand, and the four-action table unchanged against the literal RecencyTable.
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "explore/recency.hpp"

namespace twofacets {
namespace {

TEST(RecencyActions, TwoActionsGlobalScopeByHand) {
  BasicRecency<2> r(1, RecencyScope::Global, 0.8);
  r.choose(0, 0);
  r.choose(0, 0);
  r.choose(0, 0);
  EXPECT_EQ(r.value(0, 0), 0.0);
  EXPECT_EQ(r.value(0, 1), 3.0);  // never chosen: the choices so far
  r.choose(0, 1);
  EXPECT_EQ(r.value(0, 0), 1.0);
  EXPECT_EQ(r.value(0, 1), 0.0);
  r.endEpoch();
  EXPECT_EQ(r.value(0, 0), 0.8);
  EXPECT_EQ(r.value(0, 1), 0.0);
  const auto row = r.row(0);
  EXPECT_EQ(row.size(), 2u);
  EXPECT_EQ(row[0], 0.8);
}

TEST(RecencyActions, FourActionsStillEqualTheLiteralTable) {
  for (const auto scope : {RecencyScope::Global, RecencyScope::State}) {
    Recency fast(5, scope, 0.8);
    RecencyTable literal(5, scope, 0.8);
    Rng rng = makeStream(9, "recency-actions", "x", 0);
    for (int i = 0; i < 5000; ++i) {
      const int s = static_cast<int>(uniformBelow(rng, 5)), a = static_cast<int>(uniformBelow(rng, 4));
      fast.choose(s, a);
      literal.choose(s, a);
      if (uniformBelow(rng, 40) == 0) {
        fast.endEpoch();
        literal.endEpoch();
      }
      for (int t = 0; t < 5; ++t)
        for (int b = 0; b < 4; ++b) ASSERT_EQ(fast.value(t, b), literal.value(t, b));
    }
  }
}

}  // namespace
}  // namespace twofacets
