#pragma once
// reproduce/scale.toml: the scale study's sides, triples and seeds per side, the scaling of the
// protocol with the side (Y6) and its pre-registered claims (issue 15 item 3).
#include <cstdint>
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "run/plan.hpp"
#include "run/sweep.hpp"

namespace twofacets::study {

struct ScaleSize {
  int side = 0;
  std::uint64_t mazes = 0, testMazes = 0;
  SeedRange seeds, testSeeds;
};

// Y6: the reference protocol (the paper's 7 x 7) and how it grows with the side.
struct ScaleScaling {
  std::int64_t referenceSide = 7, cap = 5000, epochs = 200, changeAfter = 80;
  int capPower = 2, epochsPower = 1;
};
struct ScaledProtocol {
  std::int64_t cap = 0, epochs = 0, changeEpoch = 0;  // epoch.cap, epoch.count, maze.change_epoch
};
// round(x (side / reference)^power), halves up, in exact integer arithmetic; change epoch is
// the scaled change_after + 1 (A14).
ScaledProtocol scaledProtocol(const ScaleScaling& s, int side);

enum class ScaleMeasure { readaptEpochs, shortcutEpochs };
const char* scaleMeasureName(ScaleMeasure m);

struct ScaleMeasures {
  double tolerance = 1.5;
  int runLength = 3;
  int finalPercent = 10;
};
// The final window's first epoch: the last finalPercent % of `epochs`, at least one.
std::int64_t finalWindowFirst(const ScaleMeasures& m, std::int64_t epochs);

struct ScaleClaim {
  std::string id, statement, reason, scenario, where;
  std::vector<std::string> agents;  // two: the claim compares the first with the second
  ScaleMeasure measure = ScaleMeasure::readaptEpochs;
  claims::Direction direction = claims::Direction::less;
  claims::Test test = claims::Test::pairedT;
  std::vector<int> sides;
};

struct ScalePlan {
  std::string file, sha256;
  std::uint64_t generatorSeed = 0;
  ScaleScaling scaling;
  ScaleMeasures measures;
  std::vector<ScaleSize> sizes;
  std::vector<ScaleClaim> claims;
};

// Reads and checks the plan against the figures plan: unknown keys, a side G4 refuses or
// listed twice, no triples, a claim on a pair the figures plan does not run, a measure that is
// not its scenario's (readapt_epochs on the scenario changing to M2, shortcut_epochs on M3:
// `afterStem` gives a scenario's maze after the change), a side no [[size]] has: InputErrors
// with file:line:col.
ScalePlan loadScalePlan(const std::string& path, const Plan& figures,
                        const std::vector<std::pair<std::string, std::string>>& afterStems);

}  // namespace twofacets::study
