#include "maze/constraints.hpp"

#include "maze/optimal.hpp"

namespace twofacets {
namespace {

void checkSameFrame(const Maze& a, const Maze& b, std::vector<std::string>& out) {
  if (a.rows != b.rows || a.cols != b.cols) out.push_back("the mazes differ in size");
  if (a.start != b.start) out.push_back("the mazes differ in start");
  if (a.goal != b.goal) out.push_back("the mazes differ in goal");
}

}  // namespace

bool someShortestPathSurvives(const Maze& m, const Maze& other) {
  // A shortest path of m survives iff a BFS restricted to cells free in both mazes and lying on
  // m's shortest-path layers reaches the goal.
  const auto fromStart = distancesFrom(m, m.start);
  const auto toGoal = distancesFrom(m, m.goal);
  const int length = toGoal[static_cast<std::size_t>(m.start)];
  if (length == kUnreachable) return false;
  std::vector<char> reach(static_cast<std::size_t>(m.size()), 0);
  auto usable = [&](int s, int layer) {
    return other.isFree(s) && fromStart[static_cast<std::size_t>(s)] == layer &&
           toGoal[static_cast<std::size_t>(s)] == length - layer;
  };
  if (!usable(m.start, 0)) return false;
  reach[static_cast<std::size_t>(m.start)] = 1;
  for (int layer = 0; layer < length; ++layer)
    for (int s = 0; s < m.size(); ++s) {
      if (!reach[static_cast<std::size_t>(s)] || fromStart[static_cast<std::size_t>(s)] != layer) continue;
      for (int a = 0; a < kActions; ++a) {
        const int t = neighbour(m, s, a);
        if (t >= 0 && usable(t, layer + 1)) reach[static_cast<std::size_t>(t)] = 1;
      }
    }
  return reach[static_cast<std::size_t>(m.goal)] != 0;
}

std::vector<std::string> checkS1(const Maze& before, const Maze& after) {
  std::vector<std::string> out;
  checkSameFrame(before, after, out);
  if (!out.empty()) return out;
  if (!isSolvable(after)) out.push_back("the changed maze is not solvable");
  if (someShortestPathSurvives(before, after))
    out.push_back("a shortest path of the first maze is still open in the changed maze");
  return out;
}

std::vector<std::string> checkS2(const Maze& before, const Maze& after) {
  std::vector<std::string> out;
  checkSameFrame(before, after, out);
  if (!out.empty()) return out;
  int changed = 0, opened = 0;
  for (int s = 0; s < before.size(); ++s) {
    if (before.isFree(s) != after.isFree(s)) ++changed;
    if (!before.isFree(s) && after.isFree(s)) ++opened;
  }
  if (changed != 1 || opened != 1)
    out.push_back("exactly one block must be removed and nothing else changed (" +
                  std::to_string(changed) + " cells differ)");
  const int lb = shortestPathLength(before), la = shortestPathLength(after);
  if (la == kUnreachable || la >= lb)
    out.push_back("the changed maze has no strictly shorter path (" + std::to_string(lb) +
                  " before, " + std::to_string(la) + " after)");
  return out;
}

}  // namespace twofacets
