#pragma once
// The probability of improvement (rliable: Agarwal et al., NeurIPS 2021, section 4.3) and its
// stratified bootstrap interval over seeds.
#include <cstddef>
#include <span>

#include "core/rng.hpp"
#include "stats/bootstrap.hpp"

namespace twofacets::stats {

// P(X > Y) + P(X = Y) / 2 for X a value of x and Y one of y drawn independently: the Mann-Whitney
// U of x over nx ny. O((nx + ny) log(nx + ny)). Needs both samples non-empty.
double probabilityOfImprovement(std::span<const double> x, std::span<const double> y);

// Its stratified percentile bootstrap interval (bootstrap.hpp: x's seeds resampled among x's,
// y's among y's), `replicates` replicates at `confidence`, drawing from `rng`.
BootstrapInterval probabilityOfImprovementInterval(std::span<const double> x, std::span<const double> y,
                                                   std::size_t replicates, double confidence, Rng& rng);

// The interquartile mean (descriptive.hpp) with its percentile bootstrap interval over seeds.
BootstrapInterval interquartileMeanInterval(std::span<const double> x, std::size_t replicates, double confidence,
                                            Rng& rng);

}  // namespace twofacets::stats
