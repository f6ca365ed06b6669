#pragma once
// Learning curves for the report's figures: for every epoch, the mean, median and IQM over seeds
// of steps and of estimation error, each with a percentile bootstrap band over seeds.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "claims/epochs_table.hpp"
#include "core/rng.hpp"

namespace twofacets::claims {

struct CurveRow {
  int epoch = 0;
  Metric metric = Metric::steps;
  const char* stat = "";  // mean | median | iqm
  double value = 0.0;     // the statistic over all seeds
  double low = 0.0, high = 0.0;  // the percentile bootstrap band
};

struct CurveOptions {
  std::size_t replicates = 2000;  // rliable's default for curves
  double confidence = 0.95;
  int threads = 1;
};

// The band of every epoch comes from the same `replicates` resamples of the seeds (drawn first,
// from `rng`, replicate by replicate): a resample is a whole set of runs, so the bands are
// pointwise intervals of curves that were each computed on one resample. Rows are ordered by
// epoch, then metric (steps, estimation_error), then stat (mean, median, iqm). The result does
// not depend on the thread count.
std::vector<CurveRow> computeCurves(const EpochTable& table, const CurveOptions& options, Rng& rng);

inline constexpr const char* kCurvesHeader = "epoch,metric,stat,value,low,high";
// Sealed with `inputs` (core/seal.hpp): the file as written.
std::string curvesCsv(const std::vector<CurveRow>& rows, const std::string& inputs);

// Every (scenario, agent) with a DIR/<scenario>/<agent>/epochs.csv, sorted by name.
std::vector<std::pair<std::string, std::string>> findResults(const std::string& dir);

}  // namespace twofacets::claims
