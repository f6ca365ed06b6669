#pragma once
// L2-L4 (spec/algorithms.md): the Q-learning targets of section 3 and the update.
#include <algorithm>

#include "env/environment.hpp"
#include "learn/q_table.hpp"

namespace twofacets {

// L2: the target of one step, from the values before the update.
//   move: r_move + gamma V(s')     bump: r_bump + gamma V(s)     goal: r_goal (terminal)
inline double stepTarget(const QTable& q, int s, Transition t, const Rewards& r, double gamma) {
  switch (t.kind) {
    case StepKind::Move: return r.move + gamma * q.value(t.next);
    case StepKind::Bump: return r.bump + gamma * q.value(s);
    case StepKind::Goal: return r.goal;
  }
  return 0;
}

// L3: Q <- (1 - rate) Q + rate * target. Written so that rate == 1 (section 3's assignment)
// gives exactly the target, with no rounding from Q + (target - Q).
inline double blend(double q, double target, double rate) {
  return (1.0 - rate) * q + rate * target;
}

// L4, A3 (spec/ambiguities.md): the learning rate, multiplied by `decay` after every update,
// never below `floor`; a detection may set it back to `initial`.
struct LearningRate {
  double initial = 0;
  double decay = 0;
  double floor = 0;
};

inline double nextRate(double rate, const LearningRate& p) { return std::max(p.floor, rate * p.decay); }

}  // namespace twofacets
