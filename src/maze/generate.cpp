#include "maze/generate.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "maze/constraints.hpp"
#include "maze/optimal.hpp"

namespace twofacets {
namespace {

std::size_t at(int s) { return static_cast<std::size_t>(s); }

Maze emptyLike(const Maze& frame) {
  Maze m = frame;
  std::fill(m.cells.begin(), m.cells.end(), Cell::Free);
  return m;
}

// G1: independent blocks, start and goal always free; draws one R2 value per other cell.
Maze drawFirstMaze(const Maze& frame, double p, Rng& rng) {
  Maze m = emptyLike(frame);
  for (int s = 0; s < m.size(); ++s) {
    if (s == m.start || s == m.goal) continue;
    if (uniform01(rng) < p) m.cells[at(s)] = Cell::Block;
  }
  return m;
}

// G2: reopen blocks, then block surviving shortest-path cells until none survives.
Maze drawSecondMaze(const Maze& m1, double reopen, Rng& rng) {
  Maze m2 = m1;
  for (int s = 0; s < m2.size(); ++s)
    if (!m1.isFree(s) && uniform01(rng) < reopen) m2.cells[at(s)] = Cell::Free;
  for (;;) {
    const auto cells = survivingShortestPathCells(m1, m2);
    if (cells.empty()) break;
    m2.cells[at(cells[uniformBelow(rng, cells.size())])] = Cell::Block;
  }
  return m2;
}

// G3: the blocks of m1 whose removal alone makes the path strictly shorter, ascending.
std::vector<int> shortcutBlocks(const Maze& m1) {
  const int length = shortestPathLength(m1);
  std::vector<int> out;
  for (int s = 0; s < m1.size(); ++s) {
    if (m1.isFree(s)) continue;
    Maze m3 = m1;
    m3.cells[at(s)] = Cell::Free;
    const int l3 = shortestPathLength(m3);
    if (l3 != kUnreachable && l3 < length) out.push_back(s);
  }
  return out;
}

}  // namespace

Rng tripleStream(std::uint64_t generatorSeed, std::uint64_t k) {
  return makeStream(generatorSeed, "maze-generate", "triple", k);
}

Maze squareFrame(std::int64_t side, const std::string& what) {
  if (side < kMinFrameSide || side > kMaxFrameSide || side % 2 == 0)
    throw InputError(what + ": maze side " + std::to_string(side) + " must be odd, from " +
                     std::to_string(kMinFrameSide) + " to " + std::to_string(kMaxFrameSide));
  const int n = static_cast<int>(side);
  Maze m;
  m.rows = n;
  m.cols = n;
  m.cells.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), Cell::Free);
  m.start = (n - 1) * n + n / 2;
  m.goal = n - 1;
  return m;
}

Rng sizedTripleStream(std::uint64_t generatorSeed, int side, std::uint64_t k) {
  if (side == kMinFrameSide) return tripleStream(generatorSeed, k);
  const std::string name = "triple-" + std::to_string(side) + "x" + std::to_string(side);
  return makeStream(generatorSeed, "maze-generate", name, k);
}

void requireGeneratorRules(const Maze& frame, const MazeTriple& t, const std::string& what) {
  const auto v = generatorRuleViolations(frame, t);
  if (!v.empty()) throw InputError(what + ": " + v.front());
}

MazeTriple generateSizedTriple(int side, const GeneratorParams& params, std::uint64_t generatorSeed, std::uint64_t k) {
  const Maze frame = squareFrame(side, "--size");
  Rng rng = sizedTripleStream(generatorSeed, side, k);
  MazeTriple t = generateTriple(frame, params, rng);
  requireGeneratorRules(frame, t, "generated triple " + std::to_string(k) + " of side " + std::to_string(side));
  return t;
}

std::vector<int> survivingShortestPathCells(const Maze& m, const Maze& other) {
  const int length = shortestPathLength(m);
  if (length == kUnreachable) return {};
  Maze both = m;
  for (int s = 0; s < both.size(); ++s)
    if (!other.isFree(s)) both.cells[at(s)] = Cell::Block;
  // A cell free in both with d_start + d_goal == length (distances in `both`, which are never
  // shorter than m's) lies on a path of m's shortest length that avoids other's blocks.
  const auto fromStart = distancesFrom(both, both.start);
  const auto toGoal = distancesFrom(both, both.goal);
  std::vector<int> out;
  for (int s = 0; s < both.size(); ++s) {
    if (s == m.start || s == m.goal || fromStart[at(s)] == kUnreachable || toGoal[at(s)] == kUnreachable) continue;
    if (fromStart[at(s)] + toGoal[at(s)] == length) out.push_back(s);
  }
  return out;
}

MazeTriple generateTriple(const Maze& frame, const GeneratorParams& params, Rng& rng) {
  for (int attempt = 1; attempt <= params.maxAttempts; ++attempt) {
    MazeTriple t;
    t.attempts = attempt;
    t.m1 = drawFirstMaze(frame, params.blockProbability, rng);
    if (!isSolvable(t.m1)) continue;
    t.m2 = drawSecondMaze(t.m1, params.reopenProbability, rng);
    if (!isSolvable(t.m2)) continue;
    const auto shortcuts = shortcutBlocks(t.m1);
    if (shortcuts.empty()) continue;
    t.m3 = t.m1;
    t.m3.cells[at(shortcuts[uniformBelow(rng, shortcuts.size())])] = Cell::Free;
    return t;
  }
  throw InputError("maze generator: no triple satisfied G1-G3 in " + std::to_string(params.maxAttempts) +
                   " attempts (block probability " + std::to_string(params.blockProbability) + ")");
}

std::vector<std::string> generatorRuleViolations(const Maze& frame, const MazeTriple& t) {
  std::vector<std::string> out;
  for (const Maze* m : {&t.m1, &t.m2, &t.m3})
    if (m->rows != frame.rows || m->cols != frame.cols || m->start != frame.start || m->goal != frame.goal) {
      out.push_back("G1: a maze differs from the frame in size, start or goal");
      return out;
    }
  if (!isSolvable(t.m1)) out.push_back("G1: M1 is not solvable");
  const auto fromStart = distancesFrom(t.m1, t.m1.start);
  const auto toGoal = distancesFrom(t.m1, t.m1.goal);
  const int length = shortestPathLength(t.m1);
  for (int s = 0; s < t.m1.size(); ++s)
    if (t.m1.isFree(s) && !t.m2.isFree(s) &&
        (fromStart[at(s)] == kUnreachable || toGoal[at(s)] == kUnreachable || fromStart[at(s)] + toGoal[at(s)] != length))
      out.push_back("G2: M2 blocks a cell that is on no shortest path of M1");
  for (const auto& v : checkS1(t.m1, t.m2)) out.push_back("G2: " + v);
  for (const auto& v : checkS2(t.m1, t.m3)) out.push_back("G3: " + v);
  return out;
}

}  // namespace twofacets
