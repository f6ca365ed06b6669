#include "detect/calibration.hpp"

#include <cmath>
#include <vector>


#include "core/error.hpp"
#include "io/number.hpp"

namespace twofacets {

void validate(const CalibrationParams& p) {
  auto bad = [](const std::string& flag, const std::string& value, const std::string& why) {
    throw InputError(flag + " " + value + ": " + why);
  };
  if (!(p.alpha > 0 && p.alpha < 1)) bad("--alpha", formatDouble(p.alpha), "must be in (0, 1)");
  if (p.window < 1 || p.window > 64) bad("--window", std::to_string(p.window), "must be a whole number from 1 to 64");
  if (p.memory < 1 || p.memory > 1024) bad("--memory", std::to_string(p.memory), "must be a whole number from 1 to 1024");
  if (p.variant == DetectorTest::Calibrated && p.window + p.memory < 3)
    bad("--memory", std::to_string(p.memory), "the calibrated test needs window + memory >= 3");
  if (p.trials < 1) bad("--trials", std::to_string(p.trials), "must be at least 1");
  if (!std::isfinite(p.shift)) bad("shift", formatDouble(p.shift), "must be finite");
  if (p.sd && !(std::isfinite(*p.sd) && *p.sd > 0)) bad("--sd", formatDouble(*p.sd), "must be a positive finite number");
}

StreamDraw drawGaussianStream(Rng& rng, std::span<double> out, std::optional<double> fixedSd) {
  static const double logLow = std::log(kStreamSdLow), logHigh = std::log(kStreamSdHigh);
  StreamDraw d{uniformIn(rng, -10.0, 10.0), std::exp(uniformIn(rng, logLow, logHigh))};
  if (fixedSd) d.sd = *fixedSd;
  for (double& x : out) x = d.mean + d.sd * standardNormal(rng);
  return d;
}

CalibrationResult calibrate(const CalibrationParams& p) {
  validate(p);
  DetectorParams dp;
  dp.enabled = true;
  dp.test = p.variant;
  dp.alpha = p.alpha;
  dp.window = p.window;
  dp.memory = p.memory;
  dp.zeroVariance = p.zeroVariance;
  Detector detector(1, dp);
  const auto m = static_cast<std::size_t>(p.memory), k = static_cast<std::size_t>(p.window);
  std::vector<double> obs(m + k);
  Rng rng = makeStream(p.seed, "calibrate", toString(p.variant), 0);
  CalibrationResult r{p, 0, 0, {0, 0}};
  for (std::int64_t trial = 0; trial < p.trials; ++trial) {
    const StreamDraw d = drawGaussianStream(rng, obs, p.sd);
    for (std::size_t i = m; i < m + k; ++i) obs[i] += p.shift * d.sd;
    detector.clear(0);
    bool rejects = false;
    if (p.variant == DetectorTest::Calibrated) {
      for (std::size_t i = 0; i < m + k; ++i) rejects = detector.observe(0, obs[i], 0.0, i + 1 == m + k);
    } else {
      double memorised = 0;
      for (std::size_t i = 0; i < m; ++i) memorised += obs[i];
      memorised /= static_cast<double>(m);
      for (std::size_t i = m; i < m + k; ++i) rejects = detector.observe(0, obs[i], memorised, i + 1 == m + k);
    }
    if (rejects) ++r.rejections;
  }
  const auto n = static_cast<std::uint64_t>(p.trials);
  r.rate = static_cast<double>(r.rejections) / static_cast<double>(n);
  r.ci = clopperPearson(r.rejections, n, 0.95);
  return r;
}

std::string calibrationCsv(const CalibrationResult& r) {
  const auto& p = r.params;
  return std::string(kCalibrationHeader) + "\n" + std::string(toString(p.variant)) + "," +
         formatDouble(p.alpha) + "," + std::to_string(p.window) + "," + std::to_string(p.trials) + "," +
         std::to_string(r.rejections) + "," + formatDouble(r.rate) + "," + formatDouble(r.ci.low) + "," +
         formatDouble(r.ci.high) + "," + formatDouble(p.sd ? *p.sd : kStreamSdLow) + "," +
         formatDouble(p.sd ? *p.sd : kStreamSdHigh) + "\n";
}

}  // namespace twofacets
