#pragma once
// E1-E2 (spec/algorithms.md): the deterministic maze environment. A move into a block or off
// the grid is a bump: the agent stays. Entering the goal ends the epoch.
#include <array>
#include <cstdint>
#include <vector>

#include "maze/maze.hpp"

namespace twofacets {

inline constexpr int kActions = 4;  // 0 north (up), 1 south, 2 west, 3 east
inline constexpr std::array<int, kActions> kActionDr{-1, 1, 0, 0};
inline constexpr std::array<int, kActions> kActionDc{0, 0, -1, 1};
inline constexpr std::array<char, kActions> kActionName{'N', 'S', 'W', 'E'};

enum class StepKind : std::uint8_t { Move, Bump, Goal };

struct Rewards {
  double move = 0;
  double bump = 0;
  double goal = 0;
};

// E2: a step's reward depends on its kind only.
inline double stepReward(const Rewards& r, StepKind kind) {
  return kind == StepKind::Goal ? r.goal : kind == StepKind::Bump ? r.bump : r.move;
}

struct Transition {
  int next;       // the state after the step (the same state for a bump)
  StepKind kind;
};

// The maze's transitions precomputed: one table lookup per step.
class Environment {
 public:
  explicit Environment(const Maze& maze);
  const Maze& maze() const { return maze_; }
  int start() const { return maze_.start; }
  int states() const { return maze_.size(); }
  Transition step(int s, int a) const { return table_[static_cast<std::size_t>(s * kActions + a)]; }

 private:
  Maze maze_;
  std::vector<Transition> table_;
};

// The neighbour of s in direction a, or -1 when the move leaves the grid or enters a block.
int neighbour(const Maze& m, int s, int a);

}  // namespace twofacets
