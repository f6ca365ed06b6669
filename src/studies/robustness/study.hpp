#pragma once
// Item 7 of issue 4: the claims family on generated (M1, M2, M3) triples (G1-G3) in place of
// the reconstruction of the lost Figure 1 (A16), and the share of triples reproducing each claim.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "maze/generate.hpp"
#include "studies/point.hpp"
#include "studies/robustness/plan.hpp"

namespace twofacets::study {

// Which maze each scenario of the plan reads, by file stem: S1 -> (M1, M2), S2 -> (M1, M3).
struct ScenarioMazes {
  std::string scenario;
  std::string before, after;          // stems
  std::string beforePath, afterPath;  // the spec's files
};
std::vector<ScenarioMazes> scenarioMazes(const StudyContext& ctx);
std::vector<std::string> mazeStems(const std::vector<ScenarioMazes>& s);

// The triple's files: {"M1.maze", text}, M2, M3, each text with a comment header.
std::vector<std::pair<std::string, std::string>> tripleFiles(const MazeTriple& t, std::uint64_t k,
                                                             std::uint64_t generatorSeed);
// Writes the triple as DIR/M1.maze, M2.maze, M3.maze (atomically, with a comment header).
void writeTriple(const std::string& dir, const MazeTriple& t, std::uint64_t k, std::uint64_t generatorSeed);

struct TripleResult {
  std::string id;                    // "0", "1", ... or "paper"
  std::map<std::string, int> lengths;  // stem -> shortest path
  std::vector<ClaimRow> rows;
  VerdictCounts counts;
};

struct ClaimShare {
  std::string claim;
  int triples = 0, reproduced = 0, notReproduced = 0, inconclusive = 0;
  double share = 0, ciLow = 0, ciHigh = 1;  // 95% Clopper-Pearson
};

struct RobustnessResult {
  TripleResult paper;
  std::vector<TripleResult> triples;
  std::vector<ClaimShare> shares;
};

// OUT/paper (the spec's mazes), then for k < triples: OUT/mazes/<k>/*.maze and OUT/<k>; then
// OUT/triples.csv, shares.csv, power.csv, manifest.json. Each point is reused if present.
RobustnessResult runRobustness(const StudyContext& ctx, const RobustnessPlan& plan, const GeneratorSpec& generator,
                               const claims::ClaimsFile& claims, std::uint64_t triples, const std::string& out,
                               const StudyReporter& reporter);

inline constexpr const char* kTriplesHeader =
    "triple,shortest_M1,shortest_M2,shortest_M3,reproduced,not_reproduced,inconclusive";
inline constexpr const char* kSharesHeader = "claim,triples,reproduced,not_reproduced,inconclusive,share,ci_low,ci_high";

std::vector<ClaimShare> claimShares(const std::vector<TripleResult>& triples, double confidence);

}  // namespace twofacets::study
