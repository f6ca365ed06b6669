// The plans of the mechanism study, the textbook's figures and the cross-comparison (issue 23):
// read from a scratch file against the project's own spec and test plans, as their commands
// read them.
#include <algorithm>
#include <optional>
#include <set>
#include <string>

#include "claims/claims_file.hpp"
#include "fuzz/contract.hpp"
#include "fuzz/plan_contexts.hpp"
#include "fuzz/targets.hpp"
#include "fuzz/where.hpp"
#include "run/plan.hpp"
#include "studies/cross/study.hpp"
#include "studies/mechanism/plan.hpp"
#include "studies/textbook/plan.hpp"

namespace twofacets::fuzz {
namespace {

template <class T>
bool unique(const std::vector<T>& v) {
  return std::set<T>(v.begin(), v.end()).size() == v.size();
}

template <class V>
bool increasingIn(const V& values, double low, double high, bool highIncluded) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double x = values[i].value;
    if (!(x > low && (highIncluded ? x <= high : x < high))) return false;
    if (i > 0 && !(x > values[i - 1].value)) return false;
  }
  return true;
}

}  // namespace

// loadMechanismPlan's promises (study/mechanism_plan.hpp): floors in (0, 9] and gammas in
// (0, 1), each strictly increasing; floor agents the figures plan runs, none twice; windows
// inside the scenarios' epochs; the confirmation's seed ranges apart.
int fuzzMechanism(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchFile("mechanism.toml", asText(data, size));
  std::optional<study::MechanismPlan> p;
  // The stochastic test plan runs the four agents the real plan varies the floor of, so every
  // grid point resolves four pairs, not the figures' ten (ASan's -timeout).
  if (!accepts([&] { p = study::loadMechanismPlan(path, slipContext()); })) return 0;
  require(!p->floors.empty() && !p->gammas.empty() && !p->floorAgents.empty(), "a grid without floors, gammas or agents");
  require(increasingIn(p->floors, 0.0, 9.0, true), "floors outside (0, 9] or not increasing");
  require(increasingIn(p->gammas, 0.0, 1.0, false), "gammas outside (0, 1) or not increasing");
  require(unique(p->floorAgents), "a floor agent named twice");
  const auto pairs = slipContext().plan.pairs();
  for (const auto& a : p->floorAgents)
    require(std::any_of(pairs.begin(), pairs.end(), [&](const PlanPair& q) { return q.agent == a; }),
            "a floor agent no pair runs");
  for (const auto& w : {p->pre, p->post}) require(w.first >= 1 && w.first <= w.last, "an empty probe window");
  require(p->probeSeeds >= 1 && p->bootstrap >= 100 && p->powerReplicates >= 1, "probe seeds or replicates out of range");
  require(validRange(p->confirmSeeds) && validRange(p->confirmTestSeeds), "a confirm seed range out of its bounds");
  require(p->confirmSeeds.last < p->confirmTestSeeds.first || p->confirmTestSeeds.last < p->confirmSeeds.first,
          "confirm seeds and test seeds overlap");
  return 0;
}

// loadTextbookPlan's promises (textbook/plan.hpp): time-step scenarios whose budget and change
// step `every` divides; agents and scenarios once each; figures on the plan's scenarios, panels
// of 1-4 of its agents; two seeds at least.
int fuzzTextbook(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchFile("textbook.toml", asText(data, size));
  std::optional<textbook::TextbookPlan> p;
  if (!accepts([&] { p = textbook::loadTextbookPlan(path, specDir()); })) return 0;
  require(validRange(p->seeds) && validRange(p->testSeeds) && p->seeds.count() >= 2 && p->testSeeds.count() >= 2,
          "seed ranges out of bounds or of fewer than 2 seeds");
  require(!p->scenarios.empty() && !p->agents.empty() && unique(p->agents), "no scenarios, no agents or one twice");
  require(p->every >= 1, "every below 1");
  std::vector<std::string> scenarios;
  for (const auto& s : p->scenarios) {
    require(s.budget > 0 && s.changeAfter >= 0 && s.changeAfter <= s.budget, "a budget or change step out of range");
    require(s.budget % p->every == 0 && s.changeAfter % p->every == 0, "every does not divide a budget or change step");
    scenarios.push_back(s.name);
  }
  require(unique(scenarios), "a scenario named twice");
  require(!p->figures.empty(), "a plan without figures");
  for (const auto& f : p->figures) {
    require(std::find(scenarios.begin(), scenarios.end(), f.scenario) != scenarios.end(), "a figure of no scenario");
    require(!f.panels.empty() && f.panels.size() <= 26, "a figure without panels or with more than 26");
    for (const auto& panel : f.panels) {
      require(!panel.agents.empty() && panel.agents.size() <= 4 && unique(panel.agents), "a panel's agents");
      for (const auto& a : panel.agents)
        require(std::find(p->agents.begin(), p->agents.end(), a) != p->agents.end(), "a panel draws an agent not run");
    }
  }
  return 0;
}

// loadCrossPlan's promises (study/cross.hpp), then the substituted claims it makes of the
// paper's claims file: each a claim of a plan scenario with one agent swapped for a learner.
int fuzzCross(const std::uint8_t* data, std::size_t size) {
  static const claims::ClaimsFile paper = claims::readClaimsFile(specDir() + "/claims.toml");
  const std::string path = scratchFile("cross.toml", asText(data, size));
  std::optional<study::CrossPlan> p;
  if (!accepts([&] { p = study::loadCrossPlan(path, specDir()); })) return 0;
  require(!p->scenarios.empty() && !p->learners.empty() && !p->standFor.empty(), "an empty list");
  require(unique(p->scenarios) && unique(p->learners) && unique(p->standFor), "a name twice");
  for (const auto& l : p->learners)
    require(std::find(p->standFor.begin(), p->standFor.end(), l) == p->standFor.end(), "a learner standing for itself");
  std::optional<claims::ClaimsFile> swapped;
  if (!accepts([&] { swapped = study::crossClaims(paper, *p); })) return 0;
  require(!swapped->claims.empty(), "no substituted claims");
  std::set<std::string> ids;
  for (const auto& c : swapped->claims) {
    require(ids.insert(c.id).second, "a substituted claim id twice");
    require(std::find(p->scenarios.begin(), p->scenarios.end(), c.scenario) != p->scenarios.end(),
            "a substituted claim of another scenario");
    require(std::any_of(c.agents.begin(), c.agents.end(),
                        [&](const std::string& a) {
                          return std::find(p->learners.begin(), p->learners.end(), a) != p->learners.end();
                        }),
            "a substituted claim without a learner");
  }
  return 0;
}

}  // namespace twofacets::fuzz
