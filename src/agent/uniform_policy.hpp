#pragma once
// The smallest agent there is: every action uniform from its own pcg64, seeded with the
// handshake's agent_seed at every start, reporting nothing. The benchmark's echo agent serves
// it through the protocol and runs it in process (bench/), and tests/agent/ checks that the two
// write the same epochs.csv byte for byte: the protocol passes states and seeds unchanged.
#include "agent/policy.hpp"
#include "core/rng.hpp"
#include "env/environment.hpp"

namespace twofacets::agent {

class UniformPolicy final : public Policy {
 public:
  std::vector<std::string> hello(const Hello& h) override {
    actions_ = static_cast<std::uint64_t>(h.actions);
    return {};
  }
  void start(std::uint64_t, std::uint64_t agentSeed) override { rng_ = Rng(agentSeed); }
  int reset(int, int) override { return draw(); }
  int step(double, int) override { return draw(); }
  EpochReport end(double, int, bool) override { return {}; }

 private:
  int draw() { return static_cast<int>(uniformBelow(rng_, actions_)); }
  Rng rng_;
  std::uint64_t actions_ = kActions;
};

}  // namespace twofacets::agent
