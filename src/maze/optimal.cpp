#include "maze/optimal.hpp"

#include <cmath>
#include <deque>
#include <stdexcept>

namespace twofacets {

std::vector<int> distancesFrom(const Maze& m, int from) {
  std::vector<int> dist(static_cast<std::size_t>(m.size()), kUnreachable);
  if (!m.isFree(from)) return dist;
  std::deque<int> queue{from};
  dist[static_cast<std::size_t>(from)] = 0;
  while (!queue.empty()) {
    const int s = queue.front();
    queue.pop_front();
    for (int a = 0; a < kActions; ++a) {
      const int t = neighbour(m, s, a);
      if (t >= 0 && dist[static_cast<std::size_t>(t)] == kUnreachable) {
        dist[static_cast<std::size_t>(t)] = dist[static_cast<std::size_t>(s)] + 1;
        queue.push_back(t);
      }
    }
  }
  return dist;
}

int shortestPathLength(const Maze& m) {
  return distancesFrom(m, m.goal)[static_cast<std::size_t>(m.start)];
}

bool isSolvable(const Maze& m) { return shortestPathLength(m) != kUnreachable; }

double optimalValueAtDistance(int d, const Rewards& r, double gamma) {
  double v = r.goal;
  for (int i = 1; i < d; ++i) v = r.move + gamma * v;
  return v;
}

std::vector<double> optimalValues(const Maze& m, const Rewards& r, double gamma) {
  const auto dist = distancesFrom(m, m.goal);
  std::vector<double> v(static_cast<std::size_t>(m.size()), 0.0);
  for (int s = 0; s < m.size(); ++s) {
    const int d = dist[static_cast<std::size_t>(s)];
    if (s == m.goal || !m.isFree(s)) continue;
    if (d != kUnreachable) {
      v[static_cast<std::size_t>(s)] = optimalValueAtDistance(d, r, gamma);
      continue;
    }
    // Cut off from the goal: bump forever, or move forever if the cell has a free neighbour.
    bool canMove = false;
    for (int a = 0; a < kActions; ++a) canMove = canMove || neighbour(m, s, a) >= 0;
    v[static_cast<std::size_t>(s)] = (canMove ? std::max(r.move, r.bump) : r.bump) / (1.0 - gamma);
  }
  return v;
}

PathReading parsePathReading(std::string_view s) {
  if (s == "mean") return PathReading::Mean;
  if (s == "union") return PathReading::Union;
  if (s == "canonical") return PathReading::Canonical;
  throw std::invalid_argument("expected mean, union or canonical");
}

std::string_view toString(PathReading p) {
  switch (p) {
    case PathReading::Mean: return "mean";
    case PathReading::Union: return "union";
    case PathReading::Canonical: return "canonical";
  }
  return "?";
}

std::vector<PathCell> optimalPathCells(const Maze& m, PathReading reading) {
  const auto toGoal = distancesFrom(m, m.goal);
  const auto fromStart = distancesFrom(m, m.start);
  const int length = toGoal[static_cast<std::size_t>(m.start)];
  std::vector<PathCell> cells;
  if (length == kUnreachable) return cells;
  auto onSomePath = [&](int s) {
    const int a = fromStart[static_cast<std::size_t>(s)], b = toGoal[static_cast<std::size_t>(s)];
    return a != kUnreachable && b != kUnreachable && a + b == length;
  };
  if (reading == PathReading::Canonical) {
    for (int s = m.start; s != m.goal;) {
      cells.push_back({s, 1.0});
      for (int a = 0; a < kActions; ++a) {
        const int t = neighbour(m, s, a);
        if (t >= 0 && toGoal[static_cast<std::size_t>(t)] == toGoal[static_cast<std::size_t>(s)] - 1) {
          s = t;
          break;
        }
      }
    }
    return cells;
  }
  // Path counts through each cell: paths(start->s) * paths(s->goal), layer by layer.
  std::vector<std::vector<int>> layers(static_cast<std::size_t>(length + 1));
  for (int s = 0; s < m.size(); ++s)
    if (onSomePath(s)) layers[static_cast<std::size_t>(fromStart[static_cast<std::size_t>(s)])].push_back(s);
  std::vector<double> fromS(static_cast<std::size_t>(m.size()), 0.0), toG(fromS);
  fromS[static_cast<std::size_t>(m.start)] = 1.0;
  toG[static_cast<std::size_t>(m.goal)] = 1.0;
  for (int d = 1; d <= length; ++d)
    for (int s : layers[static_cast<std::size_t>(d)])
      for (int a = 0; a < kActions; ++a) {
        const int t = neighbour(m, s, a);
        if (t >= 0 && onSomePath(t) && fromStart[static_cast<std::size_t>(t)] == d - 1)
          fromS[static_cast<std::size_t>(s)] += fromS[static_cast<std::size_t>(t)];
      }
  for (int d = length - 1; d >= 0; --d)
    for (int s : layers[static_cast<std::size_t>(d)])
      for (int a = 0; a < kActions; ++a) {
        const int t = neighbour(m, s, a);
        if (t >= 0 && onSomePath(t) && fromStart[static_cast<std::size_t>(t)] == d + 1)
          toG[static_cast<std::size_t>(s)] += toG[static_cast<std::size_t>(t)];
      }
  const double total = fromS[static_cast<std::size_t>(m.goal)];
  for (int d = 0; d < length; ++d)
    for (int s : layers[static_cast<std::size_t>(d)]) {
      const double share = fromS[static_cast<std::size_t>(s)] * toG[static_cast<std::size_t>(s)] / total;
      cells.push_back({s, reading == PathReading::Union ? 1.0 : share});
    }
  return cells;
}

}  // namespace twofacets
