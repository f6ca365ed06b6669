#include "detect/detector.hpp"

#include <stdexcept>

namespace twofacets {

DetectorTest parseDetectorTest(std::string_view s) {
  if (s == "calibrated") return DetectorTest::Calibrated;
  if (s == "as-printed") return DetectorTest::AsPrinted;
  throw std::invalid_argument("expected calibrated or as-printed");
}
std::string_view toString(DetectorTest t) {
  return t == DetectorTest::Calibrated ? "calibrated" : "as-printed";
}

DetectClear parseDetectClear(std::string_view s) {
  if (s == "pair") return DetectClear::Pair;
  if (s == "all") return DetectClear::All;
  if (s == "none") return DetectClear::None;
  throw std::invalid_argument("expected pair, all or none");
}
std::string_view toString(DetectClear c) {
  return c == DetectClear::Pair ? "pair" : c == DetectClear::All ? "all" : "none";
}

DetectWhen parseDetectWhen(std::string_view s) {
  if (s == "floor") return DetectWhen::Floor;
  if (s == "always") return DetectWhen::Always;
  throw std::invalid_argument("expected floor or always");
}
std::string_view toString(DetectWhen w) { return w == DetectWhen::Floor ? "floor" : "always"; }

Detector::Detector(std::size_t pairs, const DetectorParams& p)
    : params_(p),
      capacity_(p.test == DetectorTest::Calibrated ? p.window + p.memory : p.window),
      buffer_(pairs * static_cast<std::size_t>(capacity_), 0.0),
      count_(pairs, 0),
      head_(pairs, 0),
      scratch_(static_cast<std::size_t>(capacity_), 0.0) {
  if (p.test == DetectorTest::Calibrated) critical_ = tCritical(p.alpha, p.window + p.memory - 2);
  else zHalf_ = normalQuantileHalfAlpha(p.alpha);
}

bool Detector::observe(std::size_t p, double target, double qBefore, bool testNow) {
  const auto cap = static_cast<std::size_t>(capacity_);
  double* ring = buffer_.data() + p * cap;
  auto& head = head_[p];
  auto& count = count_[p];
  ring[head] = params_.test == DetectorTest::Calibrated ? target : target - qBefore;
  head = head + 1 == capacity_ ? 0 : head + 1;
  if (count < capacity_) ++count;
  if (!testNow || count < capacity_) return false;
  // Full ring: the oldest observation sits at head.
  for (std::size_t i = 0; i < cap; ++i) {
    std::size_t j = static_cast<std::size_t>(head) + i;
    if (j >= cap) j -= cap;
    scratch_[i] = ring[j];
  }
  const std::span<const double> all(scratch_);
  if (params_.test == DetectorTest::AsPrinted) return printedTest(all, zHalf_).rejects;
  const auto m = static_cast<std::size_t>(params_.memory);
  return calibratedRejects(pooledT(all.first(m), all.subspan(m)), critical_, params_.zeroVariance);
}

void Detector::clear(std::size_t p) {
  count_[p] = 0;
  head_[p] = 0;
}

void Detector::clearAll() {
  std::fill(count_.begin(), count_.end(), 0);
  std::fill(head_.begin(), head_.end(), 0);
}

std::vector<double> Detector::history(std::size_t p) const {
  const auto cap = static_cast<std::size_t>(capacity_);
  std::vector<double> out;
  const double* ring = buffer_.data() + p * cap;
  const auto n = static_cast<std::size_t>(count_[p]);
  const std::size_t oldest = (static_cast<std::size_t>(head_[p]) + cap - n) % cap;
  for (std::size_t i = 0; i < n; ++i) out.push_back(ring[(oldest + i) % cap]);
  return out;
}

}  // namespace twofacets
