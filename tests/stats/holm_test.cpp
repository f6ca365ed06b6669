// src/stats/holm.hpp: Holm's step-down adjustment.
#include "stats/holm.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/rng.hpp"

namespace twofacets::stats {
namespace {

TEST(Holm, TextbookExample) {
  // The worked example of the Wikipedia article "Holm-Bonferroni method": four hypotheses with
  // p = 0.01, 0.04, 0.03, 0.005 at alpha = 0.05. Sorted: 0.005, 0.01, 0.03, 0.04, multiplied
  // by 4, 3, 2, 1: 0.02, 0.03, 0.06, 0.04, running maximum 0.02, 0.03, 0.06, 0.06. H4 and H1
  // are rejected (adjusted 0.02 and 0.03 <= 0.05), H3 and H2 are not (0.06).
  const std::vector<double> p{0.01, 0.04, 0.03, 0.005};
  const auto a = holmAdjust(p);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_DOUBLE_EQ(a[0], 0.03);
  EXPECT_DOUBLE_EQ(a[1], 0.06);
  EXPECT_DOUBLE_EQ(a[2], 0.06);
  EXPECT_DOUBLE_EQ(a[3], 0.02);
}

TEST(Holm, CapsAtOneAndKeepsTies) {
  const auto a = holmAdjust(std::vector<double>{0.5, 0.5, 0.9});
  EXPECT_EQ(a, (std::vector<double>{1.0, 1.0, 1.0}));
  const auto b = holmAdjust(std::vector<double>{0.01, 0.01});
  EXPECT_DOUBLE_EQ(b[0], 0.02);
  EXPECT_DOUBLE_EQ(b[1], 0.02);
  EXPECT_TRUE(holmAdjust(std::vector<double>{}).empty());
  EXPECT_THROW(holmAdjust(std::vector<double>{1.5}), std::invalid_argument);
}

TEST(Holm, AdjustedValuesAreMonotoneAndNeverBelowTheRawOnes) {
  // Property over fixed-seed random families: p_i <= p_j implies adj_i <= adj_j; adj >= p;
  // adj <= min(1, m p).
  Rng rng = makeStream(2006, "stats_tests", "holm", 0);
  for (int family = 0; family < 200; ++family) {
    const std::size_t m = 1 + static_cast<std::size_t>(uniformBelow(rng, 30));
    std::vector<double> p(m);
    for (auto& v : p) v = uniformBelow(rng, 4) == 0 ? 0.05 : uniform01(rng);  // some ties
    const auto a = holmAdjust(p);
    for (std::size_t i = 0; i < m; ++i) {
      EXPECT_GE(a[i], p[i]);
      EXPECT_LE(a[i], std::min(1.0, static_cast<double>(m) * p[i]) + 1e-15);
      for (std::size_t j = 0; j < m; ++j)
        if (p[i] <= p[j]) {
          EXPECT_LE(a[i], a[j]);
        }
    }
  }
}

TEST(HolmLevels, TheLevelOfEachDecision) {
  // The textbook example: ranks 1-4 are H4 (0.005), H1 (0.01), H3 (0.03), H2 (0.04). H4 is tested
  // at 0.05/4 and rejected, H1 at 0.05/3 and rejected, H3 at 0.05/2 = 0.025 and not rejected:
  // Holm stops there, so H3 and H2 are both reported at 0.025.
  const std::vector<double> p{0.01, 0.04, 0.03, 0.005};
  const auto l = holmLevels(p, 0.05);
  EXPECT_DOUBLE_EQ(l[3], 0.0125);
  EXPECT_DOUBLE_EQ(l[0], 0.05 / 3);
  EXPECT_DOUBLE_EQ(l[2], 0.025);
  EXPECT_DOUBLE_EQ(l[1], 0.025);
}

TEST(HolmLevels, PBelowItsLevelExactlyWhenHolmRejects) {
  Rng rng = makeStream(9, "stats", "holm-levels", 0);
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t m = 1 + static_cast<std::size_t>(uniformBelow(rng, 30));
    std::vector<double> p(m);
    // Ties and small values, none exactly on a step alpha / k (where rounding could decide).
    for (auto& v : p) v = (static_cast<double>(uniformBelow(rng, 1000)) + 0.37) / 10007.0;
    const auto adjusted = holmAdjust(p);
    const auto levels = holmLevels(p, 0.05);
    for (std::size_t i = 0; i < m; ++i) EXPECT_EQ(p[i] <= levels[i], adjusted[i] <= 0.05) << trial << " " << i;
  }
}

}  // namespace
}  // namespace twofacets::stats
