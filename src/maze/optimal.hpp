#pragma once
// M2-M4 (spec/algorithms.md): shortest paths, the exact optimal values V* of a maze, and the
// cells whose errors the estimation-error metric sums.
#include <string_view>
#include <vector>

#include "env/environment.hpp"
#include "maze/maze.hpp"

namespace twofacets {

inline constexpr int kUnreachable = -1;

// Breadth-first distances (in steps) from `from` to every cell; kUnreachable for blocks and
// cells that cannot be reached. Moves are symmetric, so this is also the distance to `from`.
std::vector<int> distancesFrom(const Maze& m, int from);
bool isSolvable(const Maze& m);
int shortestPathLength(const Maze& m);  // kUnreachable if unsolvable

// M3: V*(s) for a cell at distance d >= 1 from the goal: sum_{i<d-1} gamma^i r_move +
// gamma^(d-1) r_goal. Exact when a shortest route is optimal (Rewards validated so).
double optimalValueAtDistance(int d, const Rewards& r, double gamma);
// V* of every cell; cells that cannot reach the goal get max(r_move, r_bump) / (1 - gamma), or
// r_bump / (1 - gamma) if they have no free neighbour;
// the goal and blocks get 0 (never read: the goal is terminal, blocks are never occupied).
std::vector<double> optimalValues(const Maze& m, const Rewards& r, double gamma);

// A12 (spec/ambiguities.md): which cells make "the optimal path".
enum class PathReading { Mean, Union, Canonical };
PathReading parsePathReading(std::string_view s);  // throws std::invalid_argument
std::string_view toString(PathReading p);

struct PathCell {
  int state;
  double weight;  // how much |V* - V| at this cell counts
};
// M4: the cells of the start-to-goal optimal path(s), goal excluded, start included.
// Mean: weight = share of all shortest paths through the cell (sums to the path length).
// Union: weight 1 for every cell on some shortest path. Canonical: weight 1 on the path that
// at each cell takes the first action in N, S, W, E order that brings it one step closer.
std::vector<PathCell> optimalPathCells(const Maze& m, PathReading reading);

}  // namespace twofacets
