#include "claims/curves.hpp"

#include "io/seal.hpp"
#include "io/staged_files.hpp"

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <stdexcept>

#include "claims/parallel.hpp"
#include "io/number.hpp"
#include "stats/bootstrap.hpp"
#include "stats/descriptive.hpp"
#include "stats/resampled_location.hpp"

namespace twofacets::claims {

std::vector<CurveRow> computeCurves(const EpochTable& table, const CurveOptions& options, Rng& rng) {
  const std::size_t n = table.seeds.size();
  const std::size_t b = options.replicates;
  if (n == 0 || b == 0) throw std::invalid_argument("curves: no seeds or no replicates");
  if (n > 0xffffffffULL) throw std::invalid_argument("curves: too many seeds");
  // counts[s * b + r]: how often seed s is drawn in resample r (drawn resample by resample).
  std::vector<std::uint32_t> counts(b * n, 0);
  for (std::size_t r = 0; r < b; ++r)
    for (std::size_t k = 0; k < n; ++k) ++counts[static_cast<std::size_t>(uniformBelow(rng, n)) * b + r];

  constexpr Metric kMetrics[] = {Metric::steps, Metric::estimationError};
  constexpr const char* kStats[] = {"mean", "median", "iqm"};
  const auto epochs = static_cast<std::size_t>(table.epochs);
  std::vector<CurveRow> rows(epochs * 2 * 3);
  forEachIndex(epochs * 2, options.threads, [&](std::size_t task) {
    const int epoch = static_cast<int>(task / 2) + 1;
    const Metric metric = kMetrics[task % 2];
    std::vector<double> values(n);
    for (std::size_t s = 0; s < n; ++s) values[s] = table.value(metric, s, epoch);
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return values[x] < values[y]; });
    const double point[3] = {stats::mean(values), stats::median(values), stats::interquartileMean(values)};
    auto locations = stats::resampledLocations(values, order, counts, b);
    std::vector<double>* reps[3] = {&locations.mean, &locations.median, &locations.iqm};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto band = stats::percentileInterval(*reps[k], options.confidence);
      rows[task * 3 + k] = {epoch, metric, kStats[k], point[k], band.low, band.high};
    }
  });
  return rows;
}

std::string curvesCsv(const std::vector<CurveRow>& rows, const std::string& inputs) {
  std::string out = std::string(kCurvesHeader) + "\n";
  for (const auto& r : rows) {
    out += std::to_string(r.epoch) + "," + metricName(r.metric) + "," + r.stat + ",";
    out += formatDouble(r.value) + "," + formatDouble(r.low) + "," + formatDouble(r.high) + "\n";
  }
  return sealCsv(std::move(out), inputs);
}

std::vector<std::pair<std::string, std::string>> findResults(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> out;
  std::error_code ec;
  if (fs::is_directory(dir, ec)) requireNoInterruptedCommit(dir);  // a merge a kill left half done (O8)
  // Names that start with '.' are the suite's own (locks, an interrupted write's staging folder).
  auto hidden = [](const fs::path& p) { return p.filename().string().rfind('.', 0) == 0; };
  for (const auto& s : fs::directory_iterator(dir, ec)) {
    if (!s.is_directory() || hidden(s.path())) continue;
    std::error_code ec2;
    for (const auto& a : fs::directory_iterator(s.path(), ec2))
      if (a.is_directory() && !hidden(a.path()) && fs::is_regular_file(a.path() / "epochs.csv"))
        out.emplace_back(s.path().filename().string(), a.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace twofacets::claims
