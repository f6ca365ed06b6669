#pragma once
// D1, D5 (spec/algorithms.md): the change detector of DAE (section 2.2, 4.2, Fig. 7). Per
// state-action pair it keeps the latest observations in a ring buffer and tests, when asked,
// whether the latest `window` of them departs from what came before.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "detect/statistics.hpp"

namespace twofacets {

// A6 (spec/ambiguities.md): which test.
enum class DetectorTest {
  Calibrated,  // D2-D3: pooled two-sample t test of the window against the memory, level alpha
  AsPrinted,   // D4: Figure 7 steps 8, 11, 12 verbatim
};
DetectorTest parseDetectorTest(std::string_view s);  // throws std::invalid_argument
std::string_view toString(DetectorTest t);

// A10: what a detection clears in the detector besides resetting T and the learning rate.
enum class DetectClear { Pair, All, None };
DetectClear parseDetectClear(std::string_view s);
std::string_view toString(DetectClear c);

// A11: when the test runs ("if the current exploration temperature T = inf(T)", Fig. 7).
enum class DetectWhen { Floor, Always };
DetectWhen parseDetectWhen(std::string_view s);
std::string_view toString(DetectWhen w);

struct DetectorParams {
  bool enabled = false;
  DetectorTest test = DetectorTest::Calibrated;
  double alpha = 0;
  int window = 0;   // k, A8: "sampling length"
  int memory = 0;   // m: observations before the window (calibrated test only)
  ZeroVariance zeroVariance = ZeroVariance::Limit;
  DetectClear clear = DetectClear::Pair;
  DetectWhen when = DetectWhen::Floor;
  bool resetRate = true;  // A10
};

class Detector {
 public:
  Detector(std::size_t pairs, const DetectorParams& p);
  // D1: records the observation of pair p (the step's target and the Q before its update) and,
  // if testNow and the pair has a full sample, tests it. True means a change was detected.
  bool observe(std::size_t p, double target, double qBefore, bool testNow);
  // D5: forgets the observations of one pair, or of all pairs.
  void clear(std::size_t p);
  void clearAll();
  // Observations the test needs: window + memory (calibrated) or window (as printed).
  int sampleSize() const { return capacity_; }
  // The pair's observations, oldest first (for tests and traces).
  std::vector<double> history(std::size_t p) const;

 private:
  DetectorParams params_;
  int capacity_;
  double critical_ = 0;  // t_{k+m-2, 1-alpha/2}
  double zHalf_ = 0;     // Phi^-1(alpha/2)
  std::vector<double> buffer_;       // pairs * capacity_
  std::vector<std::int32_t> count_;  // observations held, <= capacity_
  std::vector<std::int32_t> head_;   // next slot to write
  std::vector<double> scratch_;
};

}  // namespace twofacets
