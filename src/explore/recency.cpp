#include "explore/recency.hpp"

#include <stdexcept>

namespace twofacets {

RecencyScope parseRecencyScope(std::string_view s) {
  if (s == "global") return RecencyScope::Global;
  if (s == "state") return RecencyScope::State;
  throw std::invalid_argument("expected global or state");
}

std::string_view toString(RecencyScope s) { return s == RecencyScope::Global ? "global" : "state"; }

namespace {
std::size_t at(int s, int a) { return static_cast<std::size_t>(s * kActions + a); }
}  // namespace

Recency::Recency(int states, RecencyScope scope, double decay)
    : scope_(scope),
      decay_(decay),
      d_(static_cast<std::size_t>(states * kActions), 0.0),
      stamp_(static_cast<std::size_t>(states * kActions), 0),
      rowEpoch_(static_cast<std::size_t>(states), 0) {}

void Recency::refresh(int s) {
  std::int32_t& e = rowEpoch_[static_cast<std::size_t>(s)];
  if (e == epoch_) return;
  // The row's four pairs are replayed side by side, each with its own sequence of operations.
  const auto base = static_cast<std::size_t>(s * kActions);
  std::array<double, kActions> d{};
  for (std::size_t a = 0; a < kActions; ++a) {
    // The first missed epoch end folds in the count accumulated since the stamp; each later
    // one folds in that whole epoch (Global) or nothing (State: the row was not visited).
    const std::int64_t stamp = stamp_[base + a];
    const std::int64_t first = scope_ == RecencyScope::Global ? epochLength_[static_cast<std::size_t>(e)] - stamp : stamp;
    d[a] = decay_ * (d_[base + a] + static_cast<double>(first));
    stamp_[base + a] = 0;
  }
  for (std::int32_t k = e + 1; k < epoch_; ++k) {
    const double n = scope_ == RecencyScope::Global ? epochLengthD_[static_cast<std::size_t>(k)] : 0.0;
    for (std::size_t a = 0; a < kActions; ++a) d[a] = decay_ * (d[a] + n);
  }
  for (std::size_t a = 0; a < kActions; ++a) d_[base + a] = d[a];
  e = epoch_;
}

double Recency::value(int s, int a) {
  refresh(s);
  const std::int64_t n = scope_ == RecencyScope::Global ? clock_ - stamp_[at(s, a)] : stamp_[at(s, a)];
  return d_[at(s, a)] + static_cast<double>(n);
}

std::array<double, kActions> Recency::row(int s) {
  std::array<double, kActions> r{};
  for (int a = 0; a < kActions; ++a) r[static_cast<std::size_t>(a)] = value(s, a);
  return r;
}

void Recency::choose(int s, int a) {
  refresh(s);
  if (scope_ == RecencyScope::Global) {
    ++clock_;
    stamp_[at(s, a)] = clock_;
  } else {
    for (int b = 0; b < kActions; ++b) ++stamp_[at(s, b)];
    stamp_[at(s, a)] = 0;
  }
  d_[at(s, a)] = 0.0;
}

void Recency::endEpoch() {
  epochLength_.push_back(clock_);
  epochLengthD_.push_back(static_cast<double>(clock_));
  clock_ = 0;
  ++epoch_;
}

RecencyTable::RecencyTable(int states, RecencyScope scope, double decay)
    : scope_(scope),
      decay_(decay),
      d_(static_cast<std::size_t>(states * kActions), 0.0),
      n_(static_cast<std::size_t>(states * kActions), 0) {}

double RecencyTable::value(int s, int a) const {
  return d_[pair(s, a)] + static_cast<double>(n_[pair(s, a)]);
}

void RecencyTable::choose(int s, int a) {
  if (scope_ == RecencyScope::Global) {
    for (auto& n : n_) ++n;
  } else {
    for (int b = 0; b < kActions; ++b) ++n_[pair(s, b)];
  }
  n_[pair(s, a)] = 0;
  d_[pair(s, a)] = 0.0;
}

void RecencyTable::endEpoch() {
  for (std::size_t p = 0; p < d_.size(); ++p) {
    d_[p] = decay_ * (d_[p] + static_cast<double>(n_[p]));
    n_[p] = 0;
  }
}

}  // namespace twofacets
