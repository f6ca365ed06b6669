#include "learn/dyna_model.hpp"

namespace twofacets {

DynaModel::DynaModel(int states)
    : next_(static_cast<std::size_t>(states * kActions)),
      known_(static_cast<std::size_t>(states * kActions), 0),
      order_(static_cast<std::size_t>(states)),
      count_(static_cast<std::size_t>(states), 0) {}

void DynaModel::record(int s, int a, Transition t) {
  const std::size_t p = pair(s, a);
  next_[p] = t;
  if (known_[p] != 0) return;
  known_[p] = 1;
  auto& n = count_[static_cast<std::size_t>(s)];
  if (n == 0) visited_.push_back(s);
  order_[static_cast<std::size_t>(s)][n++] = static_cast<std::int8_t>(a);
}

ModelSample DynaModel::sample(bool untried, Rng& rng) const {
  const int s = visited_[uniformBelow(rng, visited_.size())];
  const auto si = static_cast<std::size_t>(s);
  if (untried) {
    const int a = static_cast<int>(uniformBelow(rng, kActions));
    if (known_[pair(s, a)] != 0) return {s, a, next_[pair(s, a)], false};
    return {s, a, {s, StepKind::Move}, true};
  }
  const int a = order_[si][uniformBelow(rng, count_[si])];
  return {s, a, next_[pair(s, a)], false};
}

}  // namespace twofacets
