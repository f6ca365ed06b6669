#pragma once
// Bootstrap confidence intervals over seeds (the run is the unit, as in rliable). Resampling
// draws indices with uniformBelow from the caller's stream (src/core/rng.hpp), in a fixed
// order, so an interval is bit-identical for the same stream.
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "core/rng.hpp"

namespace twofacets::stats {

struct BootstrapInterval {
  double low = 0.0;
  double high = 0.0;
};

// A statistic of resampled groups (one vector per group, each the size of its original). It
// may reorder the vectors' contents (e.g. nth_element for a median).
using GroupsStatistic = std::function<double(std::span<std::vector<double>> groups)>;
using SampleStatistic = std::function<double(std::span<double> sample)>;

// The stratified bootstrap distribution: `replicates` times, resample each group with
// replacement to its own size, independently of the other groups (the strata: an agent's
// seeds are resampled among that agent's seeds only), and evaluate `statistic`. Draw order:
// replicate by replicate, group by group, value by value. Groups must be non-empty.
std::vector<double> stratifiedBootstrapReplicates(std::span<const std::vector<double>> groups,
                                                  const GroupsStatistic& statistic,
                                                  std::size_t replicates, Rng& rng);

// The percentile interval of a bootstrap distribution (Efron & Tibshirani 1993, ch. 13): its
// (1 - c) / 2 and (1 + c) / 2 quantiles (type 7, see quantileOfSorted). Sorts `replicates`.
BootstrapInterval percentileInterval(std::vector<double>& replicates, double confidence);

// Percentile bootstrap interval of `statistic` on one sample.
BootstrapInterval percentileBootstrap(std::span<const double> sample, const SampleStatistic& statistic,
                                      std::size_t replicates, double confidence, Rng& rng);

// Stratified percentile bootstrap interval (rliable's stratified bootstrap, Agarwal et al. 2021).
BootstrapInterval stratifiedBootstrap(std::span<const std::vector<double>> groups,
                                      const GroupsStatistic& statistic, std::size_t replicates,
                                      double confidence, Rng& rng);

}  // namespace twofacets::stats
