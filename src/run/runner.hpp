#pragma once
// P1-P3 (spec/algorithms.md): the epoch loop that composes the pieces. RBE, DAE and RB-DAE are
// the same loop with the recency bonus and/or the detector switched on (AgentParams).
#include <array>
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
  long long fromStep = 0;  // P5 (time-step budget): in force from the first epoch boundary with this many steps taken
};

struct Scenario {
  ScenarioParams params;
  std::vector<MazePhase> phases;  // ordered by fromEpoch; phases[0].fromEpoch == 1
  // The maze in force for the n-th counted epoch (n = epoch unless capped epochs do not count).
  const MazePhase& phaseFor(int counted) const;
  // P5: the maze in force for an epoch that starts after `taken` time steps.
  const MazePhase& phaseAtStep(long long taken) const;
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

// Y3 (spec/algorithms.md): the mechanism probe's view of one choice, taken after X1 and before
// B1's draw, X2 and the update: the row of Q the learner holds and the row Q' = Q + w R that
// B1 draws from (Q' = Q without the recency bonus), at the temperature of the draw.
struct ChoiceProbe {
  int epoch;
  int state;
  int action;          // the action B1 chose
  double temperature;  // the temperature the action was drawn at
  bool atFloor;        // temperature <= the floor (B2)
  std::array<double, kActions> q;      // Q(state, .)
  std::array<double, kActions> drawn;  // Q'(state, .)
  const Environment* env;              // the maze of this epoch (which moves bump)
};
using ChoiceSink = std::function<void(const ChoiceProbe&)>;

// Runs one seed from its own stream. `trace` (optional) sees every step. An agent or protocol
// the fast loop does not cover (needsComposedLoop, config/params.hpp) runs the literal
// composition of run/reference_runner.hpp instead; with the time-step budget (P5) the number
// of records varies from seed to seed and the last one is the epoch the budget cut off.
std::vector<EpochRecord> runSeed(const Scenario& scenario, const AgentParams& agent, Rng rng,
                                 const TraceSink* trace = nullptr);

// Y3: runSeed with `probe` called at every choice. It runs the trace build of the loop, whose
// choices, updates and records are those of runSeed (tests/study/mechanism_probe_test checks them
// equal); runSeed itself is untouched, so the probe costs the normal run nothing.
std::vector<EpochRecord> runSeedProbed(const Scenario& scenario, const AgentParams& agent, Rng rng,
                                       const ChoiceSink& probe);

// M3, or M3a when the maze slips (E3) and A21 reads "slippery": the V* that P3 measures the
// estimation error of a phase's epochs against.
std::vector<double> phaseOptimalValues(const MazePhase& phase, const ScenarioParams& p, double gamma);

// P3: sum over the optimal-path cells of weight * |V*(s) - max_a Q(s, a)|.
double estimationError(const QTable& q, const std::vector<PathCell>& path, const std::vector<double>& vstar);
// P3 from values V(s) an agent reports for every state (an external agent, P6).
double estimationError(const std::vector<double>& v, const std::vector<PathCell>& path,
                       const std::vector<double>& vstar);

}  // namespace twofacets
