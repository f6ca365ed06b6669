#pragma once
// What the environment's loop (agent/episodes.hpp) talks to: an agent seen only through the
// protocol's messages. ProcessPolicy (agent/session.hpp) sends them to a process; an in-process
// Policy (agent/uniform_policy.hpp) answers them directly, which is how the protocol's own cost
// is measured (bench/) and how the pipe is checked to change nothing (tests/agent/).
#include <cstdint>
#include <string>
#include <vector>

#include "agent/protocol.hpp"

namespace twofacets::agent {

class Policy {
 public:
  virtual ~Policy() = default;
  // The handshake, once per process (agent/endpoint.hpp's serve calls it; in process, whoever
  // makes the policy): what the task is. Returns the extra columns the agent will record.
  virtual std::vector<std::string> hello(const Hello&) { return {}; }
  // A new seed: the agent forgets everything and seeds its generator with `agentSeed`.
  virtual void start(std::uint64_t seed, std::uint64_t agentSeed) = 0;
  // The first state of an epoch; returns the first action.
  virtual int reset(int epoch, int state) = 0;
  // The outcome of the last action when the epoch goes on; returns the next action.
  virtual int step(double reward, int state) = 0;
  // The outcome of the epoch's last action: it entered the goal (`terminated`) or the epoch was
  // cut off (the cap, or the time-step budget). Returns what the agent reports of the epoch.
  virtual EpochReport end(double reward, int state, bool terminated) = 0;
};

}  // namespace twofacets::agent
