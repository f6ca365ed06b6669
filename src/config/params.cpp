#include "config/params.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "core/error.hpp"

namespace twofacets {
namespace {

// Range checks read as "key must be in (0, 1]" and name the value's origin.
struct Checker {
  const Settings& s;
  double number(const std::string& key, double lo, double hi, bool loOpen, bool hiOpen) const {
    const double v = s.number(key);
    if ((loOpen ? v <= lo : v < lo) || (hiOpen ? v >= hi : v > hi))
      s.reject(key, "must be in " + std::string(loOpen ? "(" : "[") + formatValue(toml::value(lo)) + ", " +
                        formatValue(toml::value(hi)) + (hiOpen ? ")" : "]"));
    return v;
  }
  int integer(const std::string& key, long long lo, long long hi) const {
    const long long v = s.integer(key);
    if (v < lo || v > hi)
      s.reject(key, "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
    return static_cast<int>(v);
  }
  template <class E>
  E choice(const std::string& key, E (*parse)(std::string_view)) const {
    try {
      return parse(s.text(key));
    } catch (const std::invalid_argument& e) {
      s.reject(key, e.what());
    }
  }
};

constexpr double kInf = 1e300;

// The stem of a maze path set by `key`, checked as a name (it is epochs.csv's maze column).
void checkMazeName(const Settings& s, const std::string& key, const std::string& path) {
  if (path.empty()) return;
  const std::string why = nameProblem(std::filesystem::path(path).stem().string());
  if (!why.empty()) s.reject(key, "the maze file's " + why);
}

}  // namespace

std::string nameProblem(std::string_view name) {
  auto safe = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '-';
  };
  if (name.empty()) return "name is empty";
  std::string quoted = "name '";
  quoted.append(name.substr(0, 64));
  quoted += name.size() > 64 ? "...'" : "'";
  if (name.size() > 64) return quoted + " is longer than 64 characters";
  for (char c : name) {
    if (safe(c)) continue;
    const auto byte = static_cast<unsigned char>(c);
    // A name holding a control character is not repeated: the message stays one line.
    std::string why = byte >= 32 && byte < 127 ? quoted : std::string("name");
    why += " holds ";
    if (byte >= 32 && byte < 127) {
      why += '\'';
      why += c;
      why += '\'';
    } else {
      why += "byte " + std::to_string(byte);
    }
    return why + " (allowed: A-Z a-z 0-9 . _ -)";
  }
  if (name.front() == '.' || name.front() == '_' || name.front() == '-')
    return quoted + " must start with a letter or a digit";
  return "";
}

AgentParams agentFromSettings(const std::string& name, const Settings& s) {
  const Checker c{s};
  AgentParams p;
  p.name = name;
  p.temperature.t0 = c.number("temperature.t0", 0, 1e6, true, false);
  p.temperature.decay = c.number("temperature.decay", 0, 1, true, false);
  p.temperature.floor = c.number("temperature.floor", 0, p.temperature.t0, true, false);
  p.temperature.reset = c.choice<TemperatureReset>("temperature.reset", [](std::string_view v) {
    if (v == "run") return TemperatureReset::Run;
    if (v == "episode") return TemperatureReset::Episode;
    throw std::invalid_argument("expected run or episode");
  });
  p.qInit.low = c.number("q_init.low", -1e6, 1e6, false, false);
  p.qInit.high = c.number("q_init.high", p.qInit.low, 1e6, false, false);
  p.gamma = c.number("learning.gamma", 0, 1, false, true);
  p.rate.initial = c.number("learning.rate", 0, 1, true, false);
  p.rate.decay = c.number("learning.rate_decay", 0, 1, true, false);
  p.rate.floor = c.number("learning.rate_floor", 0, p.rate.initial, false, false);
  p.recency.enabled = s.boolean("recency.enabled");
  p.recency.weight = c.number("recency.weight", 0, kInf, false, false);
  p.recency.decay = c.number("recency.decay", 0, 1, false, false);
  p.recency.scope = c.choice<RecencyScope>("recency.scope", parseRecencyScope);
  auto& d = p.detector;
  d.enabled = s.boolean("detector.enabled");
  d.test = c.choice<DetectorTest>("detector.test", parseDetectorTest);
  d.alpha = c.number("detector.alpha", 0, 1, true, true);
  d.window = c.integer("detector.window", 1, 64);
  d.memory = c.integer("detector.memory", 1, 1024);
  if (d.test == DetectorTest::Calibrated && d.window + d.memory < 3)
    s.reject("detector.memory", "the calibrated test needs window + memory >= 3");
  d.zeroVariance = c.choice<ZeroVariance>("detector.zero_variance", parseZeroVariance);
  d.clear = c.choice<DetectClear>("detector.clear", parseDetectClear);
  d.when = c.choice<DetectWhen>("detector.when", parseDetectWhen);
  d.resetRate = s.boolean("detector.reset_rate");
  p.recency.kappa = c.number("recency.kappa", 0, kInf, false, false);
  p.recency.shape = c.choice<BonusShape>("recency.shape", [](std::string_view v) {
    if (v == "linear") return BonusShape::Linear;
    if (v == "sqrt") return BonusShape::Sqrt;
    throw std::invalid_argument("expected linear or sqrt");
  });
  p.recency.inSelection = s.boolean("recency.in_selection");
  p.recency.inPlanning = s.boolean("recency.in_planning");
  p.explore.rule = c.choice<SelectionRule>("explore.rule", [](std::string_view v) {
    if (v == "boltzmann") return SelectionRule::Boltzmann;
    if (v == "epsilon_greedy") return SelectionRule::EpsilonGreedy;
    throw std::invalid_argument("expected boltzmann or epsilon_greedy");
  });
  p.explore.epsilon = c.number("explore.epsilon", 0, 1, false, false);
  p.planning.enabled = s.boolean("planning.enabled");
  p.planning.steps = c.integer("planning.steps", 0, 100000);
  p.planning.untried = s.boolean("planning.untried");
  if (p.recency.inPlanning && p.recency.enabled && !p.planning.enabled)
    s.reject("recency.in_planning", "a planning bonus needs planning.enabled = true");
  return p;
}

double RecencyParams::bonus(double r) const { return shape == BonusShape::Linear ? weight * r : kappa * std::sqrt(r); }

bool needsComposedLoop(const AgentParams& a, const ScenarioParams& s) {
  const auto& r = a.recency;
  const bool paperBonus = !r.enabled || (r.shape == BonusShape::Linear && r.inSelection && !r.inPlanning);
  return a.explore.rule != SelectionRule::Boltzmann || a.planning.enabled || !paperBonus || s.timeBudget();
}

ScenarioParams scenarioFromSettings(const std::string& name, const Settings& s) {
  const Checker c{s};
  ScenarioParams p;
  p.name = name;
  p.mazeBefore = s.path("maze.before");
  if (p.mazeBefore.empty()) s.reject("maze.before", "a scenario needs a first maze");
  p.mazeAfter = s.path("maze.after");
  checkMazeName(s, "maze.before", p.mazeBefore);
  checkMazeName(s, "maze.after", p.mazeAfter);
  p.budgetSteps = c.integer("budget.steps", 0, 1000000000);
  p.changeAfterSteps = c.integer("budget.change_after", 0, 1000000000);
  if (p.timeBudget() && p.changeAfterSteps > p.budgetSteps)
    s.reject("budget.change_after", "must be at most budget.steps (" + std::to_string(p.budgetSteps) + ")");
  // P5: a key the protocol does not use would still change the parameter hash (the results
  // would be filed as another run's), so it is refused, not ignored.
  if (!p.timeBudget() && p.changeAfterSteps != 0)
    s.reject("budget.change_after", "stands for nothing without a time-step budget (budget.steps = 0: the maze "
                                    "changes at maze.change_epoch; spec/algorithms.md P5)");
  // (Before epoch.count and maze.change_epoch are read: their own range checks would speak first.)
  if (p.timeBudget())
    for (const char* key : {"epoch.count", "maze.change_epoch"})
      if (s.origin(key).rfind("--set", 0) == 0)
        s.reject(key, std::string("stands for nothing under a time-step budget (budget.steps = ") +
                          std::to_string(p.budgetSteps) + ": the run is that many steps and the maze changes after "
                          "budget.change_after; spec/algorithms.md P5)");
  p.epochs = c.integer("epoch.count", 1, 1000000);
  p.cap = c.integer("epoch.cap", 1, 100000000);
  p.cappedCounts = s.boolean("epoch.capped_counts");
  p.changeEpoch = c.integer("maze.change_epoch", 1, p.epochs + 1);
  p.rewards.move = c.number("reward.move", -1e6, 0, false, false);
  p.rewards.goal = c.number("reward.goal", 0, 1e6, true, false);
  p.rewards.bump = c.number("reward.bump", -1e6, p.rewards.move, false, false);
  p.path = c.choice<PathReading>("metrics.path", parsePathReading);
  p.slip = c.number("dynamics.slip", 0, 1, false, false);  // E3
  p.slipValues = c.choice<SlipValues>("metrics.slip_values", [](std::string_view v) {  // A21
    if (v == "slippery") return SlipValues::Slippery;
    if (v == "deterministic") return SlipValues::Deterministic;
    throw std::invalid_argument("expected slippery or deterministic");
  });
  return p;
}

}  // namespace twofacets
