#pragma once
// P6 (spec/algorithms.md): one seed of an agent the suite sees only through the protocol, on the
// suite's own environment and protocol: the mazes and their change (P1, P5, E1-E3), the cap, the
// metrics (P3) from what the agent reports. Nothing tells the agent that the maze changed; it
// sees the change only in the states and rewards that follow its actions.
#include <cstdint>
#include <string>
#include <vector>

#include "agent/policy.hpp"
#include "core/rng.hpp"
#include "run/runner.hpp"
#include "run/sweep.hpp"

namespace twofacets::agent {

// What every seed of a run shares: the scenario, the V* of each phase at the discount the
// agent was told (P3).
struct EpisodeTask {
  const Scenario* scenario = nullptr;
  double discount = 0;
  std::vector<std::vector<double>> vstar;  // per phase
};
EpisodeTask makeEpisodeTask(const Scenario& scenario, double discount);
Hello helloFor(const EpisodeTask& task);

struct ExternalSeed {
  SeedResult result;
  std::vector<double> extras;  // epochs x the declared columns, row-major; NaN where not recorded
};

// The seed's run. `rng` is the seed's stream R1 (run/sweep.cpp derives it the same way for
// every agent): its first output is the agent's seed (the handshake's agent_seed), then E3's
// draws if the maze slips. Records as runSeed's, with NaN (no values reported) for the
// estimation error, and NaN or -1 for what the agent did not record.
ExternalSeed runExternalSeed(const EpisodeTask& task, Policy& agent, std::uint64_t seed, Rng rng);

}  // namespace twofacets::agent
