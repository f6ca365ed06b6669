#include "claims/per_seed.hpp"

#include "core/error.hpp"

namespace twofacets::claims {

double windowMean(const EpochTable& table, Metric metric, std::size_t seedIndex, EpochWindow w) {
  double sum = 0.0;
  for (int e = w.first; e <= w.last; ++e) sum += table.value(metric, seedIndex, e);
  return sum / static_cast<double>(w.last - w.first + 1);
}

double adaptationEpoch(const EpochTable& table, std::size_t seedIndex, EpochWindow w, double limit, int runLength) {
  int run = 0;  // consecutive on-path epochs ending at e
  for (int e = w.first; e <= w.last; ++e) {
    run = static_cast<double>(table.steps[table.index(seedIndex, e)]) <= limit ? run + 1 : 0;
    if (run == runLength) return static_cast<double>(e - runLength + 1);
  }
  return static_cast<double>(w.last + 1);
}

std::vector<double> perSeedSummaries(const EpochTable& table, const Claim& claim) {
  if (onTimeSteps(claim))
    throw InputError(table.path + ": claim " + claim.id + " (" + claim.where + ") is on time steps (metric " +
                     metricName(claim.metric) + "): it reads steps.csv, not epochs.csv");
  for (const auto& w : claim.windows)
    if (w.last > table.epochs)
      throw InputError(table.path + ": claim " + claim.id + " (" + claim.where + ") needs epochs " +
                       std::to_string(w.first) + "-" + std::to_string(w.last) + " but the file has " +
                       std::to_string(table.epochs));
  std::vector<double> out(table.seeds.size());
  const double limit = claim.tolerance * static_cast<double>(claim.optimalSteps);
  for (std::size_t s = 0; s < out.size(); ++s) {
    switch (claim.summary) {
      case Summary::mean: out[s] = windowMean(table, claim.metric, s, claim.windows[0]); break;
      case Summary::change:
        out[s] = windowMean(table, claim.metric, s, claim.windows[1]) - windowMean(table, claim.metric, s, claim.windows[0]);
        break;
      case Summary::adaptationEpoch: out[s] = adaptationEpoch(table, s, claim.windows[0], limit, claim.runLength); break;
      case Summary::total: throw InputError(claim.where + ": claim " + claim.id + ": summary 'total' needs metric 'goals'");
    }
  }
  return out;
}

std::vector<double> perSeedSummaries(const StepTable& table, const Claim& claim) {
  if (!onTimeSteps(claim))
    throw InputError(table.path + ": claim " + claim.id + " (" + claim.where + ") is on epochs (metric " +
                     metricName(claim.metric) + "): it reads epochs.csv, not steps.csv");
  for (const auto& w : claim.windows)
    if (w.last > table.steps)
      throw InputError(table.path + ": claim " + claim.id + " (" + claim.where + ") needs time steps " +
                       std::to_string(w.first) + "-" + std::to_string(w.last) + " but the file has " +
                       std::to_string(table.steps));
  auto rate = [&](std::size_t s, EpochWindow w) {
    return static_cast<double>(table.goals(s, w.first, w.last)) / static_cast<double>(w.last - w.first + 1);
  };
  std::vector<double> out(table.seeds.size());
  for (std::size_t s = 0; s < out.size(); ++s) {
    switch (claim.summary) {
      case Summary::total: out[s] = static_cast<double>(table.goals(s, claim.windows[0].first, claim.windows[0].last)); break;
      case Summary::mean: out[s] = rate(s, claim.windows[0]); break;
      case Summary::change: out[s] = rate(s, claim.windows[1]) - rate(s, claim.windows[0]); break;
      case Summary::adaptationEpoch:
        throw InputError(claim.where + ": claim " + claim.id + ": summary 'adaptation_epoch' needs metric 'steps'");
    }
  }
  return out;
}

}  // namespace twofacets::claims
