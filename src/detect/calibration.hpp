#pragma once
// The change detector's measured behaviour on synthetic streams: its false-positive rate on
// stationary Gaussian streams (what `twofacets calibrate` prints) and its rejection rate when
// the window's mean is shifted (its power). Each trial draws a fresh stream and asks a freshly
// cleared Detector (detect/detector.hpp) for one test at the end of it.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "core/rng.hpp"
#include "detect/detector.hpp"
#include "stats/clopper_pearson.hpp"

namespace twofacets {

struct CalibrationParams {
  DetectorTest variant = DetectorTest::Calibrated;
  double alpha = 0.05;
  int window = 3;   // k
  int memory = 10;  // m: the observations before the window
  std::int64_t trials = 0;
  std::uint64_t seed = 0;
  // The window's observations are shifted by shift * sd (0: stationary, a false-positive
  // rate; otherwise the power against a mean change of `shift` standard deviations).
  double shift = 0;
  ZeroVariance zeroVariance = ZeroVariance::Limit;
  // Every stream's standard deviation fixed at this value (issue 21 item 10: the test as printed
  // compares a sum of deviations with a bound in the fourth power of their unit, so its rate
  // depends on the streams' scale); absent: log-uniform in [0.01, 100), the default mix.
  std::optional<double> sd;
};

// Throws InputError naming the flag of the first bad value: alpha not in (0, 1), window not in
// [1, 64], memory not in [1, 1024], window + memory < 3 for the calibrated test, trials < 1,
// shift not finite, sd given and not a positive finite number.
void validate(const CalibrationParams& p);

// One stationary Gaussian stream: mean ~ U[-10, 10), sd log-uniform in [0.01, 100), then
// out.size() iid normal observations (twofacets::standardNormal). With `fixedSd` the sd is
// still drawn (the stream's draws are the same) and then replaced by it.
struct StreamDraw {
  double mean;
  double sd;
};
StreamDraw drawGaussianStream(Rng& rng, std::span<double> out, std::optional<double> fixedSd = std::nullopt);

// The range of the streams' sd a calibration used: [0.01, 100) log-uniform, or [sd, sd].
inline constexpr double kStreamSdLow = 0.01, kStreamSdHigh = 100.0;

// The calibration's interval is the exact (Clopper-Pearson) one of src/stats.
using stats::ProportionInterval;
using stats::clopperPearson;

struct CalibrationResult {
  CalibrationParams params;
  std::uint64_t rejections = 0;
  double rate = 0;
  ProportionInterval ci{0, 0};  // 95% Clopper-Pearson
};

// `trials` streams of memory + window observations drawn from the stream
// makeStream(seed, "calibrate", toString(variant), 0). Calibrated: the detector tests the
// window against the memory (target = o_i, as in the runner). As printed: the detector sees
// only the window, as Y_i = o_i - mean(memory), the window's deviations from the memorised
// value. Validates first (InputError).
CalibrationResult calibrate(const CalibrationParams& p);

// The command's output: a header line and one row.
// sd_low, sd_high: the streams' sd range (equal: a fixed sd), last so that the columns before
// keep their positions (report/calibration.gp reads them by number).
inline constexpr const char* kCalibrationHeader =
    "variant,alpha,window,trials,rejections,rate,ci_low,ci_high,sd_low,sd_high";
std::string calibrationCsv(const CalibrationResult& r);

}  // namespace twofacets
