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

template <int kA>
BasicRecency<kA>::BasicRecency(int states, RecencyScope scope, double decay)
    : scope_(scope),
      decay_(decay),
      d_(static_cast<std::size_t>(states * kA), 0.0),
      stamp_(static_cast<std::size_t>(states * kA), 0.0) {}

template <int kA>
double BasicRecency<kA>::value(int s, int a) const {
  const auto at = static_cast<std::size_t>(s * kA + a);
  const double n = scope_ == RecencyScope::Global ? count<RecencyScope::Global>(at)
                                                  : count<RecencyScope::State>(at);
  return d_[at] + n;
}

template <int kA>
std::array<double, BasicRecency<kA>::kCount> BasicRecency<kA>::row(int s) const {
  std::array<double, kCount> r{};
  for (int a = 0; a < kA; ++a) r[static_cast<std::size_t>(a)] = value(s, a);
  return r;
}

template <int kA>
void BasicRecency<kA>::choose(int s, int a) {
  if (scope_ == RecencyScope::Global) chooseCurrent<RecencyScope::Global>(s, a);
  else chooseCurrent<RecencyScope::State>(s, a);
}

// X3 for every pair, as RecencyTable::endEpoch: d = decay (d + n), n = 0. One pass with no
// dependence between pairs, so the compiler may do two pairs per instruction; each pair still
// gets its own subtraction (exact), addition and multiplication, in that order.
template <int kA>
void BasicRecency<kA>::endEpoch() {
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

// The mazes' four actions and the coordination game's two (W5).
template class BasicRecency<kActions>;
template class BasicRecency<2>;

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
