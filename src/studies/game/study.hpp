#pragma once
// W8-W9 (spec/algorithms.md): the coordination-game study. The plan (reproduce/game.toml) names
// the game, its claims file and the agents; `twofacets game` plays every (agent, seed), writes
// the per-round curves (rounds.csv), the per-seed, per-segment summaries (seeds.csv), the claims'
// verdicts (claims.csv, the claims engine's columns) and a manifest, all sealed, all together.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "claims/evaluate.hpp"
#include "config/spec.hpp"
#include "studies/game/game_spec.hpp"
#include "studies/game/metrics.hpp"
#include "run/sweep.hpp"

namespace twofacets::game {

// W9: a claim's per-seed number.
enum class GameMetric {
  Recoordination,  // the mean over the claim's segments of W7's rounds (censored: the segment's length)
  Payoff,          // the mean payoff over the claim's rounds
};

struct GameClaim {
  claims::Claim claim;  // id, statement, agents, direction, test, min_effect, family "game"
  GameMetric metric = GameMetric::Recoordination;
  std::vector<int> segments;       // Recoordination: 1-based, each >= 2 (a switch)
  long long first = 0, last = 0;   // Payoff: rounds, inclusive
};

struct GameClaimsFile {
  std::string path, sha256;
  claims::Family family;
  std::vector<GameClaim> claims;
};

inline constexpr const char* kGameFamily = "game";

struct GamePlan {
  std::string path, sha256;
  GameSpec game;
  GameClaimsFile claims;
  std::vector<std::string> agents;
  SeedRange seeds, testSeeds;
  std::vector<std::vector<std::string>> panels;  // the figure's panels: agents of the plan, at most 4 each
};

// Reads the plan, the game it names and the claims file it names (paths relative to the plan);
// every claim's agents must be among the plan's, its segments and rounds inside the game.
GamePlan loadGamePlan(const std::string& path, const std::string& specDir);

// One agent of the study, resolved: the preset, the game's [agent] keys over it (A22).
struct GameAgent {
  std::string name;
  AgentParams params;
  Layered layer;
};
GameAgent resolveGameAgent(const std::string& specDir, const std::string& name, const GameSpec& game);

struct AgentResult {
  GameAgent agent;
  std::vector<std::uint64_t> seeds;
  std::vector<std::vector<SegmentSummary>> segments;  // per seed
  std::vector<std::vector<double>> claimValues;       // per claim of the plan: one value per seed ({} if unused)
  // Per round (index round - 1), over seeds: mean and 95% t band of the payoff and of coordination,
  // and the share of seeds whose detector fired.
  std::vector<double> payoffMean, payoffLow, payoffHigh, coordMean, coordLow, coordHigh, detectionRate;
};

struct StudyOptions {
  std::uint64_t rootSeed = 0;
  int threads = 1;
  std::size_t powerReplicates = 2000;
};

// Plays every seed of `seeds` for one agent (seeds in parallel; results in seed order, so they do
// not depend on the thread count).
AgentResult playAgent(const GamePlan& plan, const GameAgent& agent, SeedRange seeds, const StudyOptions& options);

// W9: the claims on the agents' per-seed values: each claim's test, effect, bootstrap interval,
// power and MDE by claims::evaluateClaim, then Holm within the game's family and the verdicts.
claims::Evaluation evaluateGameClaims(const GamePlan& plan, const std::vector<AgentResult>& results,
                                      const StudyOptions& options, const std::string& seedsSha256);

inline constexpr const char* kRoundsHeader =
    "agent,round,payoff_mean,payoff_low,payoff_high,coordination_mean,coordination_low,coordination_high,detection_rate";
inline constexpr const char* kSeedsHeader =
    "agent,seed,segment,from_round,last_round,best_response,payoff_mean,coordination_rate,recoordination,censored,detections";

// The study's files, by name: rounds.csv, seeds.csv, claims.csv, manifest.json.
std::map<std::string, std::string> gameStudyFiles(const GamePlan& plan, const std::vector<AgentResult>& results,
                                                  const StudyOptions& options, SeedRange seeds,
                                                  const std::vector<std::string>& command, const std::string& specDir);

}  // namespace twofacets::game
