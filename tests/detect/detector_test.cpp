// D1, D5 (src/detect/detector.hpp): the per-pair ring buffers of the change detector, when
// they test, and what a detection clears.
#include "detect/detector.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace twofacets {
namespace {

DetectorParams calibrated(int window = 3, int memory = 10, double alpha = 0.05) {
  DetectorParams p;
  p.enabled = true;
  p.test = DetectorTest::Calibrated;
  p.alpha = alpha;
  p.window = window;
  p.memory = memory;
  p.zeroVariance = ZeroVariance::Limit;
  return p;
}

DetectorParams asPrinted(int window = 3, double alpha = 0.05) {
  DetectorParams p = calibrated(window, 10, alpha);
  p.test = DetectorTest::AsPrinted;
  return p;
}

// Feeds targets (with qBefore 0) to pair p, testing at every one; returns the last verdict.
bool feed(Detector& d, std::size_t p, const std::vector<double>& targets, bool testNow = true) {
  bool last = false;
  for (double t : targets) last = d.observe(p, t, 0.0, testNow);
  return last;
}

TEST(Detector, D1_SampleSizes) {
  EXPECT_EQ(Detector(4, calibrated(3, 10)).sampleSize(), 13);
  EXPECT_EQ(Detector(4, asPrinted(3)).sampleSize(), 3);
}

TEST(Detector, D1_NoTestBeforeTheSampleIsFull) {
  Detector d(2, calibrated(3, 10));
  // Twelve observations with a jump at the end: not yet 13, so no verdict.
  std::vector<double> obs(9, 1.0);
  obs.insert(obs.end(), {5.0, 5.0, 5.0});
  for (double t : obs) EXPECT_FALSE(d.observe(0, t, 0.0, true));
  EXPECT_EQ(d.history(0).size(), 12u);
}

TEST(Detector, D1_D2_JumpAfterAConstantMemoryIsDetected) {
  // Memory: ten 1s; window: three 5s. Zero pooled variance, means differ: |t| = inf.
  Detector d(2, calibrated(3, 10));
  std::vector<double> obs(10, 1.0);
  obs.insert(obs.end(), {5.0, 5.0});
  EXPECT_FALSE(feed(d, 0, obs));
  EXPECT_TRUE(d.observe(0, 5.0, 0.0, true));
}

TEST(Detector, A9_NeverReadingIgnoresZeroVariance) {
  DetectorParams p = calibrated(3, 10);
  p.zeroVariance = ZeroVariance::Never;
  Detector d(1, p);
  std::vector<double> obs(10, 1.0);
  obs.insert(obs.end(), {5.0, 5.0, 5.0});
  EXPECT_FALSE(feed(d, 0, obs));
}

TEST(Detector, D1_ConstantObservationsAreNoChange) {
  Detector d(1, calibrated(3, 10));
  EXPECT_FALSE(feed(d, 0, std::vector<double>(40, 9.99)));
}

TEST(Detector, D1_D3_HandComputedSample) {
  // window 3, memory 4: memory (1,2,3,4), window (6,8,10): t = 4.466 > t_{5,0.975} = 2.571.
  Detector d(1, calibrated(3, 4, 0.05));
  EXPECT_TRUE(feed(d, 0, {1, 2, 3, 4, 6, 8, 10}));
  // At alpha = 0.001 the critical value is 6.869: no change.
  Detector strict(1, calibrated(3, 4, 0.001));
  EXPECT_FALSE(feed(strict, 0, {1, 2, 3, 4, 6, 8, 10}));
}

TEST(Detector, D1_OnlyTestsWhenAsked) {
  Detector d(1, calibrated(3, 10));
  std::vector<double> obs(10, 1.0);
  obs.insert(obs.end(), {5.0, 5.0, 5.0});
  EXPECT_FALSE(feed(d, 0, obs, false));
  // The same full sample tested at the next observation (one more 5 in the window,
  // the memory now nine 1s and a 5): still a change.
  EXPECT_TRUE(d.observe(0, 5.0, 0.0, true));
}

TEST(Detector, D1_CalibratedRecordsTargets) {
  Detector d(3, calibrated(3, 10));
  d.observe(1, 9.99, 4.0, false);
  d.observe(1, 10.0, 7.0, false);
  EXPECT_EQ(d.history(1), (std::vector<double>{9.99, 10.0}));
  EXPECT_TRUE(d.history(0).empty());
  EXPECT_TRUE(d.history(2).empty());
}

TEST(Detector, D1_D4_AsPrintedRecordsTheErrors) {
  // Y = target - Q before the update (Fig. 7 step 8).
  Detector d(1, asPrinted(3));
  d.observe(0, 9.99, 4.0, false);
  d.observe(0, 10.0, 7.5, false);
  EXPECT_EQ(d.history(0), (std::vector<double>{9.99 - 4.0, 2.5}));
}

TEST(Detector, D4_AsPrintedVerdicts) {
  // Y = (1, 2, 3): threshold 564.7 > |X| = 6, no change. Y = (0.1, 0.1, 0.1): change.
  Detector d(2, asPrinted(3));
  EXPECT_FALSE(d.observe(0, 11.0, 10.0, true));
  EXPECT_FALSE(d.observe(0, 12.0, 10.0, true));
  EXPECT_FALSE(d.observe(0, 13.0, 10.0, true));
  EXPECT_FALSE(d.observe(1, 0.1, 0.0, true));
  EXPECT_FALSE(d.observe(1, 0.1, 0.0, true));
  EXPECT_TRUE(d.observe(1, 0.1, 0.0, true));
}

TEST(Detector, D1_RingKeepsTheLatestOldestFirst) {
  Detector d(1, calibrated(3, 2));  // capacity 5
  for (int i = 1; i <= 12; ++i) d.observe(0, i, 0.0, false);
  EXPECT_EQ(d.history(0), (std::vector<double>{8, 9, 10, 11, 12}));
}

TEST(Detector, D1_WindowIsTheLatestObservations) {
  // capacity 5 = memory 2 + window 3, oldest dropped first.
  Detector d(1, calibrated(3, 2, 0.05));
  for (int i = 1; i <= 7; ++i) d.observe(0, i, 0.0, false);
  EXPECT_EQ(d.history(0), (std::vector<double>{3, 4, 5, 6, 7}));
  Detector e(1, calibrated(3, 2, 0.05));
  // (5, 5, 5, 1, 1): memory (5, 5), window (5, 1, 1): t = -1.55, |t| < t_{3,0.975} = 3.18.
  EXPECT_FALSE(feed(e, 0, {5, 5, 5, 1, 1}));
  // One more 1 drops the oldest 5: memory (5, 5), window (1, 1, 1): zero variance, a change.
  EXPECT_TRUE(e.observe(0, 1, 0.0, true));
}

TEST(Detector, D5_ClearForgetsOnePair) {
  Detector d(2, calibrated(3, 10));
  std::vector<double> obs(10, 1.0);
  obs.insert(obs.end(), {5.0, 5.0});
  feed(d, 0, obs, false);
  feed(d, 1, obs, false);
  d.clear(0);
  EXPECT_TRUE(d.history(0).empty());
  EXPECT_EQ(d.history(1).size(), 12u);
  // Pair 0 needs a full sample again; pair 1 detects at once.
  EXPECT_FALSE(d.observe(0, 5.0, 0.0, true));
  EXPECT_TRUE(d.observe(1, 5.0, 0.0, true));
  EXPECT_EQ(d.history(0), (std::vector<double>{5.0}));
}

TEST(Detector, D5_ClearAllForgetsEveryPair) {
  Detector d(3, calibrated(3, 10));
  for (std::size_t p = 0; p < 3; ++p) feed(d, p, std::vector<double>(13, 2.0), false);
  d.clearAll();
  for (std::size_t p = 0; p < 3; ++p) EXPECT_TRUE(d.history(p).empty());
  std::vector<double> obs(10, 1.0);
  obs.insert(obs.end(), {5.0, 5.0, 5.0});
  EXPECT_TRUE(feed(d, 2, obs));
}

TEST(Detector, A6_A10_A11_Names) {
  EXPECT_EQ(parseDetectorTest("calibrated"), DetectorTest::Calibrated);
  EXPECT_EQ(parseDetectorTest("as-printed"), DetectorTest::AsPrinted);
  EXPECT_EQ(toString(DetectorTest::AsPrinted), "as-printed");
  EXPECT_THROW((void)parseDetectorTest("printed"), std::invalid_argument);
  for (auto c : {DetectClear::Pair, DetectClear::All, DetectClear::None})
    EXPECT_EQ(parseDetectClear(toString(c)), c);
  EXPECT_THROW((void)parseDetectClear("some"), std::invalid_argument);
  for (auto w : {DetectWhen::Floor, DetectWhen::Always}) EXPECT_EQ(parseDetectWhen(toString(w)), w);
  EXPECT_THROW((void)parseDetectWhen("never"), std::invalid_argument);
}

}  // namespace
}  // namespace twofacets
