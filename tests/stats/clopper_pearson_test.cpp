// src/stats/clopper_pearson.hpp against closed forms and R's binom.test.
#include "stats/clopper_pearson.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace twofacets::stats {
namespace {

TEST(ClopperPearson, ThreeOfTen) {
  // R: binom.test(3, 10)$conf.int = 0.06673951 0.65245285 (also mpmath, 30 digits:
  // 0.0667395111777344671, 0.652452850059997295).
  const auto r = clopperPearson(3, 10, 0.95);
  EXPECT_NEAR(r.low, 0.0667395111777344671, 1e-12);
  EXPECT_NEAR(r.high, 0.652452850059997295, 1e-12);
}

TEST(ClopperPearson, BoundaryClosedForms) {
  // k = 0: [0, 1 - (a/2)^(1/n)]; k = n: [(a/2)^(1/n), 1].
  const auto zero = clopperPearson(0, 10, 0.95);
  EXPECT_EQ(zero.low, 0.0);
  EXPECT_NEAR(zero.high, 1.0 - std::pow(0.025, 0.1), 1e-13);
  const auto all = clopperPearson(1000, 1000, 0.95);
  EXPECT_NEAR(all.low, std::pow(0.025, 1.0 / 1000), 1e-13);
  EXPECT_EQ(all.high, 1.0);
  EXPECT_THROW(clopperPearson(3, 2, 0.95), std::invalid_argument);
}

}  // namespace
}  // namespace twofacets::stats
