#pragma once
// G1-G3 (spec/algorithms.md): random (M1, M2, M3) triples that satisfy the constraints the
// paper states for the lost Figure 1 (M5 checkS1(M1, M2), M6 checkS2(M1, M3)), for the
// robustness study of A16 (spec/ambiguities.md).
#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "maze/maze.hpp"

namespace twofacets {

struct GeneratorParams {
  double blockProbability = 0.0;   // G1: each cell but start and goal is a block of M1
  double reopenProbability = 0.0;  // G2: each block of M1 is free in M2
  int maxAttempts = 0;             // G1-G3 restart at most this many times, then an error
};

struct MazeTriple {
  Maze m1, m2, m3;
  int attempts = 0;  // how many candidate M1 were drawn (1 = the first was kept)
};

// The triple drawn from `rng` (G1-G3); the frame (size, start, goal) is the template's, whose
// cells are not read. Throws InputError if maxAttempts candidates were all rejected.
MazeTriple generateTriple(const Maze& frame, const GeneratorParams& params, Rng& rng);

// The stream of triple k under generator seed S: makeStream(S, "maze-generate", "triple", k),
// so triple k is the same whatever the count asked for.
Rng tripleStream(std::uint64_t generatorSeed, std::uint64_t k);

// Which of G1-G3 the triple breaks (empty: it is one the generator can produce): frame and
// free start/goal; M2 = M1 with blocks removed anywhere and added only on cells of M1's
// shortest paths, no M1 shortest path open, M2 solvable; M3 = M1 with one block removed that
// shortens the path. Implies checkS1(m1, m2) and checkS2(m1, m3) are empty.
std::vector<std::string> generatorRuleViolations(const Maze& frame, const MazeTriple& t);

// G4: the N x N frame of the scale study: start (N-1, N/2), goal (0, N-1), every cell free,
// so that N = 7 is our reconstruction's frame (M1.maze). N must be odd, 7 <= N <= 63 (M1's
// largest side); otherwise an InputError naming `what` (a flag or file:line:col).
inline constexpr int kMinFrameSide = 7;
inline constexpr int kMaxFrameSide = 63;
Maze squareFrame(std::int64_t side, const std::string& what);

// G5: the stream of triple k of side N: tripleStream(S, k) at N = 7 (the triples of the
// robustness study and of `maze generate` without --size), else makeStream(S, "maze-generate",
// "triple-NxN", k), so a triple depends only on (S, N, k).
Rng sizedTripleStream(std::uint64_t generatorSeed, int side, std::uint64_t k);

// G6: triple k of side N drawn by G1-G3 on squareFrame(N), then checked: a triple that breaks
// a rule of G1-G3 (generatorRuleViolations, which implies checkS1 and checkS2) is an InputError
// naming the rule; the caller writes nothing.
MazeTriple generateSizedTriple(int side, const GeneratorParams& params, std::uint64_t generatorSeed, std::uint64_t k);
void requireGeneratorRules(const Maze& frame, const MazeTriple& t, const std::string& what);

// Cells (neither start nor goal) on some shortest path of `m` that is open in `other`
// (free in both), ascending.
std::vector<int> survivingShortestPathCells(const Maze& m, const Maze& other);

}  // namespace twofacets
