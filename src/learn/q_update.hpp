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

// L2 for the hot loop, on the raw table (states * kActions, row-major): the same value as
// stepTarget. A bump's transition has next == s (E1), so a move and a bump both read V(next);
// that max is taken also for the goal (whose row exists) and then not used, so the three kinds
// need no branch.
inline double stepTargetFast(const double* q, Transition t, const Rewards& r, double gamma) {
  const double* row = q + QTable::pair(t.next, 0);
  double v = row[0];  // std::max_element's comparisons
  if (v < row[1]) v = row[1];
  if (v < row[2]) v = row[2];
  if (v < row[3]) v = row[3];
  const double reward = t.kind == StepKind::Bump ? r.bump : r.move;
  const double bootstrapped = reward + gamma * v;
  return t.kind == StepKind::Goal ? r.goal : bootstrapped;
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
