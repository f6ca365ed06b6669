#pragma once
// M5-M6 (spec/algorithms.md, spec/mazes/README.md): the constraints section 2.3 places on the
// lost Figure 1, checked on any (M1, M2) or (M1, M3) pair.
#include <string>
#include <vector>

#include "maze/maze.hpp"

namespace twofacets {

// Every returned string names one violated constraint; empty means the pair satisfies them.
// M5, S1 ("the blocks along the originally optimal path change"): same size, start and goal;
// every shortest path of `before` passes through a cell that is a block in `after`; `after`
// is solvable.
std::vector<std::string> checkS1(const Maze& before, const Maze& after);
// M6, S2 ("only one block is removed ... on an originally un-favored grid"): same size, start
// and goal; exactly one cell differs, a block in `before` that is free in `after` (so no
// shortest path of `before` uses it); `after`'s shortest path is strictly shorter.
std::vector<std::string> checkS2(const Maze& before, const Maze& after);

// True when some shortest start-goal path of `m` avoids every cell that is a block in `other`.
bool someShortestPathSurvives(const Maze& m, const Maze& other);

}  // namespace twofacets
