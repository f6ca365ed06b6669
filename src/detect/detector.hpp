#pragma once
// D1, D5 (spec/algorithms.md): the change detector of DAE (section 2.2, 4.2, Fig. 7). Per
// state-action pair it keeps the latest observations in a ring buffer and tests, when asked,
// whether the latest `window` of them departs from what came before.
#include <algorithm>
#include <bit>
#include <cmath>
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
  bool observe(std::size_t p, double target, double qBefore, bool testNow) {
    return params_.test == DetectorTest::Calibrated ? observeAs<DetectorTest::Calibrated>(p, target, qBefore, testNow)
                                                    : observeAs<DetectorTest::AsPrinted>(p, target, qBefore, testNow);
  }
  // The same, for a loop that knows the test at compile time (it must be params.test).
  template <DetectorTest kTest>
  bool observeAs(std::size_t p, double target, double qBefore, bool testNow);
  // D5: forgets the observations of one pair, or of all pairs.
  void clear(std::size_t p) { slots_[p] = Slot{}; }
  void clearAll();
  // Observations the test needs: window + memory (calibrated) or window (as printed).
  int sampleSize() const { return capacity_; }
  // The pair's observations, oldest first (for tests and traces).
  std::vector<double> history(std::size_t p) const;

 private:
  // Per pair, a ring of capacity_ observations stored twice (slot i and i + capacity_), so the
  // full sample, oldest first, is always the contiguous run starting at head: no copy.
  struct Slot {
    std::uint64_t last = 0;  // the bits of the latest observation, if count > 0
    std::int32_t count = 0;  // observations held, <= capacity_
    std::int32_t head = 0;   // next slot to write
    // The latest observations with the bits of `last`, <= capacity_; 0 if it is not finite (so
    // that same > 0 and equal bits make a new observation a repeat of a finite one).
    std::int32_t same = 0;
  };
  DetectorParams params_;
  int capacity_;
  double critical_ = 0;  // t_{k+m-2, 1-alpha/2}
  double zHalf_ = 0;     // Phi^-1(alpha/2)
  // D2-D3 on capacity_ identical finite observations: pooledT gives t = 0 and pooled variance
  // 0 for any such sample (every deviation from the first value is exactly 0), so the decision
  // is this constant, computed once by the same functions.
  bool identicalRejects_ = false;
  std::vector<double> buffer_;  // pairs * 2 * capacity_
  std::vector<Slot> slots_;
};

template <DetectorTest kTest>
inline bool Detector::observeAs(std::size_t p, double target, double qBefore, bool testNow) {
  const auto cap = static_cast<std::size_t>(capacity_);
  double* ring = buffer_.data() + p * 2 * cap;
  Slot& slot = slots_[p];
  const double o = kTest == DetectorTest::Calibrated ? target : target - qBefore;
  // Equal bits: o is the same double as `last`, also for a signed zero; same > 0: it is finite.
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(o);
  const bool repeat = bits == slot.last && slot.same > 0;
  if constexpr (kTest == DetectorTest::Calibrated) {
    // All capacity_ observations already have o's bits: writing o over the oldest and moving
    // the head would leave the same ring, so nothing is written, and the test is the constant.
    if (repeat && slot.same == capacity_) return testNow && identicalRejects_;
  }
  const auto head = static_cast<std::size_t>(slot.head);
  slot.same = repeat ? std::min(slot.same + 1, capacity_) : static_cast<std::int32_t>(std::isfinite(o));
  slot.last = bits;
  ring[head] = o;
  ring[head + cap] = o;
  slot.head = slot.head + 1 == capacity_ ? 0 : slot.head + 1;
  if (slot.count < capacity_) ++slot.count;
  if (!testNow || slot.count < capacity_) return false;
  // Full ring: the oldest observation sits at head, the sample is ring[head, head + cap).
  const std::span<const double> all(ring + slot.head, cap);
  if constexpr (kTest == DetectorTest::AsPrinted) {
    return printedTest(all, zHalf_).rejects;  // D4
  } else {
    if (slot.same == capacity_) return identicalRejects_;
    const auto m = static_cast<std::size_t>(params_.memory);
    return calibratedRejects(pooledT(all.first(m), all.subspan(m)), critical_, params_.zeroVariance);  // D2-D3
  }
}

}  // namespace twofacets