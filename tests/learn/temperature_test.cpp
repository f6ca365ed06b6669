// B2 (src/learn/temperature.hpp): the temperature schedule T0 * decay^n, floored at inf(T).
#include "learn/temperature.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace twofacets {
namespace {

const TemperatureSchedule kPaper{9.0, 0.9, 0.05, TemperatureReset::Run};  // section 3

TEST(Temperature, B2_OneChoiceMultipliesByTheDecay) {
  EXPECT_EQ(nextTemperature(9.0, kPaper), 9.0 * 0.9);
  EXPECT_DOUBLE_EQ(nextTemperature(9.0, kPaper), 8.1);
  EXPECT_EQ(nextTemperature(0.05, kPaper), 0.05);  // stays at the floor
  EXPECT_EQ(nextTemperature(0.051, kPaper), 0.05);  // 0.0459 is below the floor
}

TEST(Temperature, B2_AfterNChoicesIsMaxOfFloorAndT0TimesDecayToTheN) {
  double t = kPaper.t0;
  for (int n = 1; n <= 200; ++n) {
    t = nextTemperature(t, kPaper);
    const double expected = std::max(0.05, 9.0 * std::pow(0.9, n));
    EXPECT_NEAR(t, expected, 1e-12) << "after " << n << " choices";
  }
}

TEST(Temperature, B2_ReachesTheFloorAfterFiftyChoices) {
  // 9 * 0.9^49 = 0.0515 > 0.05 and 9 * 0.9^50 = 0.0464 < 0.05.
  double t = kPaper.t0;
  for (int n = 1; n <= 49; ++n) {
    t = nextTemperature(t, kPaper);
    EXPECT_FALSE(atFloor(t, kPaper)) << "after " << n << " choices, T = " << t;
  }
  EXPECT_GT(t, 0.05);
  t = nextTemperature(t, kPaper);
  EXPECT_EQ(t, 0.05);  // exactly the floor, not a rounding of it
  EXPECT_TRUE(atFloor(t, kPaper));
}

TEST(Temperature, B2_HighFloors) {
  // inf(T) = 1.5 (Fig. 3) and 2 (Fig. 5): 9 * 0.9^17 = 1.501 > 1.5, 9 * 0.9^18 = 1.351.
  const TemperatureSchedule q15{9.0, 0.9, 1.5, TemperatureReset::Run};
  double t = 9.0;
  for (int n = 1; n <= 17; ++n) t = nextTemperature(t, q15);
  EXPECT_GT(t, 1.5);
  EXPECT_FALSE(atFloor(t, q15));
  t = nextTemperature(t, q15);
  EXPECT_EQ(t, 1.5);
  const TemperatureSchedule q2{9.0, 0.9, 2.0, TemperatureReset::Run};
  t = 9.0;
  for (int n = 1; n <= 14; ++n) t = nextTemperature(t, q2);  // 9 * 0.9^14 = 2.06
  EXPECT_GT(t, 2.0);
  t = nextTemperature(t, q2);
  EXPECT_EQ(t, 2.0);
}

TEST(Temperature, B2_AtFloorIsAComparisonWithTheFloor) {
  EXPECT_TRUE(atFloor(0.05, kPaper));
  EXPECT_TRUE(atFloor(0.01, kPaper));
  EXPECT_FALSE(atFloor(0.0500001, kPaper));
  EXPECT_FALSE(atFloor(9.0, kPaper));
}

}  // namespace
}  // namespace twofacets
