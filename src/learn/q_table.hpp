#pragma once
// The learner's memory: one row of action values per state. A value type; the learner's
// rules are free functions (learn/q_update.hpp).
#include <algorithm>
#include <span>
#include <vector>

#include "core/rng.hpp"
#include "env/environment.hpp"

namespace twofacets {

struct QTable {
  int states = 0;
  std::vector<double> q;  // states * kActions, row-major

  static std::size_t pair(int s, int a) { return static_cast<std::size_t>(s * kActions + a); }
  double& at(int s, int a) { return q[pair(s, a)]; }
  double at(int s, int a) const { return q[pair(s, a)]; }
  std::span<const double, kActions> row(int s) const {
    return std::span<const double, kActions>(q.data() + pair(s, 0), kActions);
  }
  // V(s) = max_a Q(s, a)
  double value(int s) const {
    const auto r = row(s);
    return *std::max_element(r.begin(), r.end());
  }
};

struct QInit {
  double low = 0;
  double high = 0;
};

// L1 (spec/algorithms.md): every Q(s, a) drawn uniformly from [low, high), in pair order
// (state-major, then N, S, W, E). This is the first use of the run's stream.
inline QTable initialQ(int states, const QInit& init, Rng& rng) {
  QTable t{states, std::vector<double>(static_cast<std::size_t>(states * kActions))};
  for (double& v : t.q) v = uniformIn(rng, init.low, init.high);
  return t;
}

}  // namespace twofacets
