// The paper's Q-learner with Boltzmann exploration as a process of the agent protocol
// (docs/agent-protocol.md), built from the library's own pieces: its parameters are a preset of
// spec/agents read by the library (default q_tmin0.05), L1's initial table, B1's draw, B2's
// schedule and L2-L3's update are the library's functions, and twofacets::agent::serve speaks
// the protocol. Its generator is a pcg64 seeded with the handshake's agent_seed.
//
//   boltzmann_q_agent [PRESET] [SPEC_DIR]
//
// PRESET names a file of SPEC_DIR/agents (default q_tmin0.05); SPEC_DIR defaults to
// $TWOFACETS_SPEC_DIR or the spec folder of the source tree the library was built from.
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <string>

#include "agent/endpoint.hpp"
#include "config/spec.hpp"
#include "core/rng.hpp"
#include "explore/boltzmann.hpp"
#include "learn/q_table.hpp"
#include "learn/q_update.hpp"
#include "learn/temperature.hpp"

namespace {

using namespace twofacets;

class BoltzmannQ final : public agent::Policy {
 public:
  explicit BoltzmannQ(AgentParams p) : p_(std::move(p)) {}

  std::vector<std::string> hello(const agent::Hello& h) override {
    states_ = h.states;
    return {};
  }
  void start(std::uint64_t, std::uint64_t agentSeed) override {
    rng_ = Rng(agentSeed);
    q_ = initialQ(states_, p_.qInit, rng_);  // L1
    t_ = p_.temperature.t0;
    rate_ = p_.rate.initial;
  }
  int reset(int, int state) override {
    if (p_.temperature.reset == TemperatureReset::Episode) t_ = p_.temperature.t0;  // A1
    return choose(state);
  }
  int step(double reward, int state) override {
    learn(reward, state, false);
    return choose(state);
  }
  agent::EpochReport end(double reward, int state, bool terminated) override {
    learn(reward, state, terminated);
    agent::EpochReport r;
    for (int s = 0; s < states_; ++s) r.values.push_back(q_.value(s));  // V for P3
    r.temperature = t_;
    r.learningRate = rate_;
    return r;
  }

 private:
  int choose(int state) {
    state_ = state;
    action_ = sampleBoltzmann(q_.row(state), t_, rng_);  // B1 at T before this choice's decrease
    t_ = nextTemperature(t_, p_.temperature);            // B2
    return action_;
  }
  // L2 from what the protocol says: a terminal step's target is its reward; any other bootstraps
  // from V(s') (s' = s after a bump). L3, then L4.
  void learn(double reward, int next, bool terminated) {
    const double target = terminated ? reward : reward + p_.gamma * q_.value(next);
    q_.at(state_, action_) = blend(q_.at(state_, action_), target, rate_);
    rate_ = nextRate(rate_, p_.rate);
  }

  AgentParams p_;
  Rng rng_;
  QTable q_;
  double t_ = 0, rate_ = 0;
  int states_ = 0, state_ = 0, action_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string preset = argc > 1 ? argv[1] : "q_tmin0.05";
    const std::string spec = argc > 2 ? argv[2] : defaultSpecDir();
    const Layered layer = loadAgentSettings(spec, preset, "PRESET");
    const AgentParams params = agentFromSettings(layer.name, layer.settings);
    if (params.recency.enabled || params.detector.enabled || params.planning.enabled ||
        params.explore.rule != SelectionRule::Boltzmann) {
      std::fprintf(stderr, "boltzmann_q_agent: %s is not a plain Boltzmann Q-learner (q_tmin0.05, q_tmin1.5, q_tmin2)\n",
                   preset.c_str());
      return 2;
    }
    BoltzmannQ policy(params);
    return agent::serve(policy);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "boltzmann_q_agent: %s\n", e.what());
    return 2;
  }
}
