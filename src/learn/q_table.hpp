#pragma once
// The learner's memory: one row of action values per state. A value type; the learner's
// rules are free functions (learn/q_update.hpp).
#include <algorithm>
#include <span>
#include <vector>

#include "core/rng.hpp"
#include "env/environment.hpp"

namespace twofacets {

// Templated on the action count: the mazes' QTable has kActions = 4, the coordination game's
// (spec/algorithms.md W4) two.
template <int kA>
struct BasicQTable {
  static constexpr std::size_t kCount = static_cast<std::size_t>(kA);
  int states = 0;
  std::vector<double> q;  // states * kA, row-major

  static std::size_t pair(int s, int a) { return static_cast<std::size_t>(s * kA + a); }
  double& at(int s, int a) { return q[pair(s, a)]; }
  double at(int s, int a) const { return q[pair(s, a)]; }
  std::span<const double, kCount> row(int s) const {
    return std::span<const double, kCount>(q.data() + pair(s, 0), kCount);
  }
  // V(s) = max_a Q(s, a)
  double value(int s) const {
    const auto r = row(s);
    return *std::max_element(r.begin(), r.end());
  }
};

using QTable = BasicQTable<kActions>;

struct QInit {
  double low = 0;
  double high = 0;
};

// L1 (spec/algorithms.md): every Q(s, a) drawn uniformly from [low, high), in pair order
// (state-major, then the actions in order: N, S, W, E in a maze). This is the first use of the
// run's stream.
template <int kA>
BasicQTable<kA> initialQTable(int states, const QInit& init, Rng& rng) {
  BasicQTable<kA> t{states, std::vector<double>(static_cast<std::size_t>(states * kA))};
  for (double& v : t.q) v = uniformIn(rng, init.low, init.high);
  return t;
}
inline QTable initialQ(int states, const QInit& init, Rng& rng) { return initialQTable<kActions>(states, init, rng); }

}  // namespace twofacets
