#pragma once
// P1-P3 (spec/algorithms.md): the epoch loop that composes the pieces. RBE, DAE and RB-DAE are
// the same loop with the recency bonus and/or the detector switched on (AgentParams).
#include <functional>
#include <string>
#include <vector>

#include "config/params.hpp"
#include "core/rng.hpp"
#include "env/environment.hpp"
#include "maze/optimal.hpp"

namespace twofacets {

// One maze of a scenario, with what the metric needs precomputed.
struct MazePhase {
  std::string name;  // the maze file's stem, e.g. M1
  Environment env;
  std::vector<PathCell> path;
  int fromEpoch;
};

struct Scenario {
  ScenarioParams params;
  std::vector<MazePhase> phases;  // ordered by fromEpoch; phases[0].fromEpoch == 1
  // The maze in force for the n-th counted epoch (n = epoch unless capped epochs do not count).
  const MazePhase& phaseFor(int counted) const;
};

// Loads the mazes a scenario names. Throws InputError for a bad maze file.
Scenario buildScenario(const ScenarioParams& p);

struct EpochRecord {
  int epoch;
  int phase;               // index into Scenario::phases
  int steps;               // actions taken; the cap if the goal was not reached
  bool reachedGoal;
  double estimationError;  // P3, at the end of the epoch
  int detections;
  double temperature;      // at the end of the epoch
  double learningRate;     // at the end of the epoch
};

struct StepTrace {
  int epoch;
  int step;  // 1-based within the epoch
  int state;
  int action;
  StepKind kind;
  double temperature;  // the temperature the action was drawn at
  double target;
  bool detected;
};
using TraceSink = std::function<void(const StepTrace&)>;

// Runs one seed from its own stream. `trace` (optional) sees every step.
std::vector<EpochRecord> runSeed(const Scenario& scenario, const AgentParams& agent, Rng rng,
                                 const TraceSink* trace = nullptr);

// P3: sum over the optimal-path cells of weight * |V*(s) - max_a Q(s, a)|.
double estimationError(const QTable& q, const std::vector<PathCell>& path, const std::vector<double>& vstar);

}  // namespace twofacets
