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
      buffer_(pairs * 2 * static_cast<std::size_t>(capacity_), 0.0),
      slots_(pairs) {
  if (p.test == DetectorTest::Calibrated) {
    critical_ = tCritical(p.alpha, p.window + p.memory - 2);
    const std::vector<double> equal(static_cast<std::size_t>(capacity_), 0.0);
    const std::span<const double> all(equal);
    const auto m = static_cast<std::size_t>(p.memory);
    identicalRejects_ = calibratedRejects(pooledT(all.first(m), all.subspan(m)), critical_, p.zeroVariance);
  } else {
    zHalf_ = normalQuantileHalfAlpha(p.alpha);
  }
}

void Detector::clearAll() { std::fill(slots_.begin(), slots_.end(), Slot{}); }

std::vector<double> Detector::history(std::size_t p) const {
  const auto cap = static_cast<std::size_t>(capacity_);
  std::vector<double> out;
  const double* ring = buffer_.data() + p * 2 * cap;
  const auto n = static_cast<std::size_t>(slots_[p].count);
  const std::size_t oldest = (static_cast<std::size_t>(slots_[p].head) + cap - n) % cap;
  for (std::size_t i = 0; i < n; ++i) out.push_back(ring[oldest + i]);
  return out;
}

}  // namespace twofacets