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

struct RecencyParams {
  bool enabled = false;
  double weight = 0;  // A4: the "alpha" of Q' = Q + alpha R
  double decay = 0;
  RecencyScope scope = RecencyScope::Global;
};

struct AgentParams {
  std::string name;
  TemperatureSchedule temperature;
  QInit qInit;
  double gamma = 0;
  LearningRate rate;
  RecencyParams recency;
  DetectorParams detector;
};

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
};

// A preset, scenario or maze name (the stem of its file) is written unquoted into epochs.csv,
// used as a folder name and hashed into the streams (spec/algorithms.md R1), so it must be 1 to
// 64 characters of A-Z a-z 0-9 '.' '_' '-', the first a letter or a digit. Returns "" for such a
// name, else a phrase saying why not ("the name 'a,b' holds ','").
std::string nameProblem(std::string_view name);

// Read and check every key; an out-of-range value throws InputError naming its origin.
AgentParams agentFromSettings(const std::string& name, const Settings& s);
ScenarioParams scenarioFromSettings(const std::string& name, const Settings& s);

}  // namespace twofacets
