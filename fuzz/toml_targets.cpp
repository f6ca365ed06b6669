// The TOML readers: agent presets, scenarios, sweep plans, the claims file and the two study
// plans. They take paths, so each input is written to a scratch file first; the spec and the
// plans they are checked against are the project's own.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "claims/claims_file.hpp"
#include "config/settings.hpp"
#include "fuzz/contract.hpp"
#include "fuzz/param_checks.hpp"
#include "fuzz/plan_contexts.hpp"
#include "fuzz/targets.hpp"
#include "fuzz/where.hpp"
#include "studies/game/game_spec.hpp"
#include "run/plan.hpp"
#include "studies/robustness/plan.hpp"
#include "studies/sensitivity/plan.hpp"
#include "studies/scale/plan.hpp"
#include "studies/stochastic/plan.hpp"

namespace twofacets::fuzz {

// The preset and scenario targets layer the input over the base file as loadAgentSettings and
// loadScenarioSettings do (their name-or-path lookup is no parsing), with the base read once:
// parsing it again for every input would halve the fuzzer's speed for nothing.
int fuzzAgent(const std::uint8_t* data, std::size_t size) {
  static const Settings base = Settings::fromFile(specDir() + "/agents/base.toml");
  const std::string path = scratchFile("agents/fuzz.toml", asText(data, size));
  std::optional<AgentParams> a;
  if (!accepts([&] {
        Settings s = base;
        s.overlay(Settings::fromFile(path));
        a = agentFromSettings("fuzz", s);
      }))
    return 0;
  checkAgent(*a);
  return 0;
}

// The maze paths it names are not read: the maze parser has its own target, and a path the
// fuzzer makes up could name any file of the machine (a FIFO would hang it).
int fuzzScenario(const std::uint8_t* data, std::size_t size) {
  static const Settings base = Settings::fromFile(specDir() + "/scenarios/base.toml");
  const std::string path = scratchFile("scenarios/fuzz.toml", asText(data, size));
  std::optional<ScenarioParams> s;
  if (!accepts([&] {
        Settings layered = base;
        layered.overlay(Settings::fromFile(path));
        s = scenarioFromSettings("fuzz", layered);
      }))
    return 0;
  checkScenario(*s);
  return 0;
}

int fuzzPlan(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchFile("plan.toml", asText(data, size));
  std::optional<Plan> p;
  if (!accepts([&] { p = loadPlan(path, specDir()); })) return 0;
  require(p->chunkSeeds >= 1 && p->chunkSeeds <= kMaxSeeds, "chunk_seeds out of [1, kMaxSeeds]");
  require(validRange(p->seeds) && validRange(p->testSeeds), "a plan's seed range out of its bounds");
  require(!p->figures.empty() && !p->pairs().empty(), "a plan without figures or pairs");
  for (const auto& f : p->figures) {
    require(!f.id.empty() && !f.agents.empty() && !f.metrics.empty(),
            "a figure without id, agents or metrics");
    require(f.panels.empty() || f.panels.size() == f.metrics.size(),
            "a figure's panels do not match its metrics");
  }
  return 0;
}

int fuzzClaims(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchFile("claims.toml", asText(data, size));
  std::optional<claims::ClaimsFile> f;
  if (!accepts([&] { f = claims::readClaimsFile(path); })) return 0;
  require(f->family.alpha > 0 && f->family.alpha < 1 && f->family.confidence > 0 && f->family.confidence < 1,
          "family alpha or confidence out of (0, 1)");
  require(!f->claims.empty(), "a claims file without claims");
  for (const auto& c : f->claims) {
    using claims::Kind;
    require(c.windows.size() == (c.summary == claims::Summary::change ? 2u : 1u),
            "windows do not fit the summary");
    for (const auto& w : c.windows) require(w.first >= 1 && w.first <= w.last, "a window with first > last");
    require(c.agents.size() == (c.kind == Kind::compare ? 2u : 1u), "agents do not fit the kind");
    require(c.minEffect >= 0 && std::isfinite(c.minEffect) && std::isfinite(c.threshold),
            "min_effect or threshold");
    using claims::Test;
    const bool compareTest = c.test == Test::welch || c.test == Test::pairedT || c.test == Test::rmst;
    const bool oneSampleTest = c.test == Test::t || c.test == Test::share || c.test == Test::rmst;
    require(c.kind == Kind::compare ? compareTest : oneSampleTest, "a test that does not fit the kind");
    require((c.summary == claims::Summary::adaptationEpoch) == (c.estimand == claims::Estimand::rmst),
            "a censored time without the restricted mean (issue 21)");
  }
  return 0;
}

int fuzzSensitivity(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchFile("sensitivity.toml", asText(data, size));
  std::optional<study::SensitivityPlan> p;
  if (!accepts([&] { p = study::loadSensitivityPlan(path, studyContext()); })) return 0;
  require(!p->readings.empty(), "a sensitivity plan without readings");
  for (const auto& r : p->readings)
    require(!r.id.empty() && !r.sets.empty() && !r.label.empty() &&
                r.label.find_first_of("\r\n") == std::string::npos,
            "a reading without id, sets or a one-line label");
  return 0;
}

int fuzzRobustness(const std::uint8_t* data, std::size_t size) {
  static const claims::ClaimsFile claimsFile = claims::readClaimsFile(specDir() + "/claims.toml");
  const std::string path = scratchFile("robustness.toml", asText(data, size));
  std::optional<study::RobustnessPlan> p;
  if (!accepts([&] { p = study::loadRobustnessPlan(path, claimsFile, {"M1", "M2", "M3"}); })) return 0;
  require(validRange(p->seeds), "a robustness plan's seed range out of its bounds");
  for (const auto& d : p->derivations)
    require(!d.claim.empty() && (d.maze == "M1" || d.maze == "M2" || d.maze == "M3"),
            "a derivation of no claim or maze");
  return 0;
}

int fuzzStochastic(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchFile("stochastic.toml", asText(data, size));
  std::optional<study::StochasticPlan> p;
  if (!accepts([&] { p = study::loadStochasticPlan(path, slipContext()); })) return 0;
  require(!p->slips.empty() && !p->alarms.empty() && !p->figureAgents.empty(), "a stochastic plan without slips, alarms or agents");
  for (std::size_t i = 0; i < p->slips.size(); ++i)
    require(p->slips[i].value >= 0 && p->slips[i].value <= 1 && (i == 0 || p->slips[i].value > p->slips[i - 1].value),
            "a slip outside [0, 1] or out of order");
  require(p->quiet.first >= 1 && p->quiet.first <= p->quiet.last, "an empty quiet window");
  return 0;
}

// The scale plan against the figures plan (its claims name the figures' pairs) and the two
// scenarios' mazes after the change.
int fuzzScale(const std::uint8_t* data, std::size_t size) {
  static const Plan figures = loadPlan(specDir() + "/../reproduce/figures.toml", specDir());
  static const std::vector<std::pair<std::string, std::string>> after{{"S1", "M2"}, {"S2", "M3"}};
  const std::string path = scratchFile("scale.toml", asText(data, size));
  std::optional<study::ScalePlan> p;
  if (!accepts([&] { p = study::loadScalePlan(path, figures, after); })) return 0;
  require(!p->sizes.empty(), "a scale plan without sides");
  for (const auto& s : p->sizes) {
    require(s.side >= 7 && s.side <= 63 && s.side % 2 == 1 && s.mazes >= 1 && s.testMazes >= 1, "a bad side or triple count");
    const auto pr = study::scaledProtocol(p->scaling, s.side);
    require(pr.cap >= 1 && pr.epochs >= 2 && pr.changeEpoch >= 2 && pr.changeEpoch <= pr.epochs, "a protocol out of range");
  }
  for (const auto& c : p->claims) {
    require(c.agents.size() == 2 && !c.sides.empty(), "a claim without two agents or sides");
    for (const auto& s : p->sizes)
      if (std::find(c.sides.begin(), c.sides.end(), s.side) != c.sides.end())
        require(s.mazes * std::min<std::uint64_t>(s.seeds.count(), 2) >= 2 &&
                    s.testMazes * std::min<std::uint64_t>(s.testSeeds.count(), 2) >= 2,
                "a claim's side with fewer than 2 runs an agent");
  }
  return 0;
}

// The coordination game's file (W1): an accepted game has segments that tile 1..rounds, each
// strategy two probabilities summing to 1, a strict best response, finite payoffs.
int fuzzGame(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchFile("game.toml", asText(data, size));
  std::optional<game::GameSpec> g;
  if (!accepts([&] { g = game::loadGame(path); })) return 0;
  require(g->rounds >= 2 && !g->segments.empty() && g->segments.front().fromRound == 1 &&
              g->segments.back().lastRound == g->rounds,
          "segments that do not cover the rounds");
  for (std::size_t j = 0; j < g->segments.size(); ++j) {
    const auto& s = g->segments[j];
    require(s.fromRound <= s.lastRound && (j == 0 || s.fromRound == g->segments[j - 1].lastRound + 1), "segments out of order");
    require(s.strategy[0] >= 0 && s.strategy[0] <= 1 && s.strategy[1] >= 0 && s.strategy[1] <= 1 &&
                std::fabs(s.strategy[0] + s.strategy[1] - 1) <= 1e-12,
            "a strategy that is not a distribution");
    const double e0 = g->payoff[0][0] * s.strategy[0] + g->payoff[0][1] * s.strategy[1];
    const double e1 = g->payoff[1][0] * s.strategy[0] + g->payoff[1][1] * s.strategy[1];
    require(s.bestResponse == 0 ? e0 > e1 : e1 > e0, "a best response that is not the strict best");
  }
  for (const auto& row : g->payoff)
    require(std::fabs(row[0]) <= 1e6 && std::fabs(row[1]) <= 1e6, "a payoff outside [-1e6, 1e6] (or not finite)");
  require(g->recoordinationRun >= 1 && g->epochRounds >= 0 && g->epochRounds <= g->rounds, "a run or epoch out of range");
  return 0;
}

}  // namespace twofacets::fuzz
