#pragma once
// The resolved parameters of an agent and of a scenario. Their values come from spec/ files
// (spec/agents/base.toml, spec/scenarios/base.toml and the overlays); the code holds none of
// the paper's constants.
#include <string>
#include <string_view>

#include "config/settings.hpp"
#include "detect/detector.hpp"
#include "env/environment.hpp"
#include "explore/recency.hpp"
#include "learn/q_table.hpp"
#include "learn/q_update.hpp"
#include "learn/temperature.hpp"
#include "maze/optimal.hpp"

namespace twofacets {

// X1 (spec/algorithms.md): the bonus a pair's recency R adds, w R (RBE) or kappa sqrt(R)
// (Sutton & Barto's kappa sqrt(tau), A17).
enum class BonusShape { Linear, Sqrt };

struct RecencyParams {
  bool enabled = false;
  double weight = 0;  // A4: the "alpha" of Q' = Q + alpha R (shape linear)
  double kappa = 0;   // A17: the kappa of kappa sqrt(tau) (shape sqrt)
  double decay = 0;
  RecencyScope scope = RecencyScope::Global;
  BonusShape shape = BonusShape::Linear;
  bool inSelection = true;   // X1: added to Q where an action is chosen (RBE, the action-only bonus)
  bool inPlanning = false;   // K3: added to the reward of a planning update (Dyna-Q+)
  double bonus(double r) const;  // w R or kappa sqrt(R)
};

// B1 or B3: how an action is chosen from the row Q' (A18).
enum class SelectionRule { Boltzmann, EpsilonGreedy };
struct ExploreParams {
  SelectionRule rule = SelectionRule::Boltzmann;
  double epsilon = 0;  // B3 only
};

// K1-K3: Dyna's planning from a learnt model (Sutton & Barto section 8.2).
struct PlanningParams {
  bool enabled = false;
  int steps = 0;         // planning updates after every real step
  bool untried = false;  // K2: actions never tried from a visited state take part (Example 8.3)
};

struct AgentParams {
  std::string name;
  TemperatureSchedule temperature;
  QInit qInit;
  double gamma = 0;
  LearningRate rate;
  RecencyParams recency;
  DetectorParams detector;
  ExploreParams explore;
  PlanningParams planning;
};

// A21 (spec/ambiguities.md): the V* of P3's estimation error when the maze slips (E3).
enum class SlipValues { Slippery, Deterministic };

struct ScenarioParams {
  std::string name;
  std::string mazeBefore;  // file paths
  std::string mazeAfter;   // "" for a maze that never changes
  int changeEpoch = 0;     // first epoch on mazeAfter
  int epochs = 0;
  int cap = 0;
  bool cappedCounts = true;  // A13: false: only goal-reaching epochs advance the maze schedule
  Rewards rewards;
  PathReading path = PathReading::Mean;
  // P5 (A19): the textbook's protocol. budgetSteps > 0: a run is that many time steps (epochs
  // end at the goal or the cap, the last one at the budget), the maze changes at the first
  // epoch boundary with at least changeAfterSteps steps taken, and epochs / changeEpoch are
  // not used. 0: the paper's protocol of P1.
  long long budgetSteps = 0;
  long long changeAfterSteps = 0;
  bool timeBudget() const { return budgetSteps > 0; }
  // E3: the probability that a move is replaced by a uniformly drawn one (0: the paper's
  // deterministic mazes), and A21: which V* the estimation error of a slippery maze is measured
  // against (its own, or the deterministic maze's).
  double slip = 0;
  SlipValues slipValues = SlipValues::Slippery;
};

// Whether the run needs the literal composition (run/reference_runner.hpp): a piece the fast
// loop of run/seed_loop.hpp does not have (B3, a planning model, a square-root bonus or one used
// outside selection, the time-step budget).
bool needsComposedLoop(const AgentParams& agent, const ScenarioParams& scenario);

// A preset, scenario or maze name (the stem of its file) is written unquoted into epochs.csv,
// used as a folder name and hashed into the streams (spec/algorithms.md R1), so it must be 1 to
// 64 characters of A-Z a-z 0-9 '.' '_' '-', the first a letter or a digit. Returns "" for such a
// name, else a phrase saying why not ("the name 'a,b' holds ','").
std::string nameProblem(std::string_view name);

// Read and check every key; an out-of-range value throws InputError naming its origin.
AgentParams agentFromSettings(const std::string& name, const Settings& s);
ScenarioParams scenarioFromSettings(const std::string& name, const Settings& s);

}  // namespace twofacets
