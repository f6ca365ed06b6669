#include "env/environment.hpp"

namespace twofacets {

int neighbour(const Maze& m, int s, int a) {
  const int r = m.row(s) + kActionDr[static_cast<std::size_t>(a)];
  const int c = m.col(s) + kActionDc[static_cast<std::size_t>(a)];
  if (!m.inside(r, c)) return -1;
  const int t = m.index(r, c);
  return m.isFree(t) ? t : -1;
}

Environment::Environment(const Maze& maze) : maze_(maze) {
  table_.reserve(static_cast<std::size_t>(maze_.size() * kActions));
  for (int s = 0; s < maze_.size(); ++s) {
    for (int a = 0; a < kActions; ++a) {
      const int t = neighbour(maze_, s, a);
      if (t < 0) table_.push_back({s, StepKind::Bump});
      else table_.push_back({t, t == maze_.goal ? StepKind::Goal : StepKind::Move});
    }
  }
}

}  // namespace twofacets
