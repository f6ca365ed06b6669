#include "explore/recency.hpp"

#include <cmath>
#include <limits>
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
      stamp_(static_cast<std::size_t>(states * kActions), 0.0) {}

double Recency::value(int s, int a) const {
  const double n = scope_ == RecencyScope::Global ? count<RecencyScope::Global>(at(s, a))
                                                  : count<RecencyScope::State>(at(s, a));
  return d_[at(s, a)] + n;
}

std::array<double, kActions> Recency::row(int s) const {
  std::array<double, kActions> r{};
  for (int a = 0; a < kActions; ++a) r[static_cast<std::size_t>(a)] = value(s, a);
  return r;
}

void Recency::choose(int s, int a) {
  if (scope_ == RecencyScope::Global) chooseCurrent<RecencyScope::Global>(s, a);
  else chooseCurrent<RecencyScope::State>(s, a);
}

// X3 for every pair, as RecencyTable::endEpoch: d = decay (d + n), n = 0. One pass with no
// dependence between pairs, so the compiler may do two pairs per instruction; each pair still
// gets its own subtraction (exact), addition and multiplication, in that order.
void Recency::endEpoch() {
  const std::size_t pairs = d_.size();
  double* __restrict const d = d_.data();
  double* __restrict const stamp = stamp_.data();
  const double decay = decay_;
  if (scope_ == RecencyScope::Global) {
    const double clock = clock_;
    for (std::size_t p = 0; p < pairs; ++p) {
      d[p] = decay * (d[p] + (clock - stamp[p]));
      stamp[p] = 0.0;
    }
    // Every n was at most the epoch's length: a bound on |d| with no pass over the table.
    maxDecayed_ = std::fabs(decay) * (maxDecayed_ + clock);
  } else {
    for (std::size_t p = 0; p < pairs; ++p) {
      d[p] = decay * (d[p] + stamp[p]);
      stamp[p] = 0.0;
    }
    maxDecayed_ = std::numeric_limits<double>::infinity();  // not tracked for this scope
  }
  clock_ = 0;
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
