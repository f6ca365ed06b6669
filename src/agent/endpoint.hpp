#pragma once
// The agent's side of the protocol, for agents written in C++ against the library (the
// installed package's twofacets::core): serve() reads the suite's messages from a file
// descriptor, calls a Policy for each and writes its answers, one line each, one write a line.
// The same Policy object runs in process (agent/episodes.hpp), which is how the pipe's cost is
// measured against no pipe at all (bench/).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/policy.hpp"

namespace twofacets::agent {

// One message of the suite, as read by the agent.
struct SuiteMessage {
  enum class Type { Hello, Start, Reset, Step, Bye };
  Type type = Type::Bye;
  Hello hello;                 // Hello (with `protocol` checked against kProtocolVersion)
  int protocol = 0;            // Hello
  std::uint64_t seed = 0;      // Start
  std::uint64_t agentSeed = 0;  // Start
  int epoch = 0;               // Reset
  int state = 0;               // Reset, Step
  double reward = 0;           // Step
  bool terminated = false;     // Step
  bool truncated = false;      // Step
};

// Reads one line of the suite; std::nullopt with `why` set when it is not one of its messages.
std::optional<SuiteMessage> parseSuiteMessage(std::string_view line, std::string& why);

// The answers as lines (without '\n').
std::string readyLine(const std::vector<std::string>& columns);
std::string actionLine(int action);
std::string reportLine(const EpochReport& report, const std::vector<std::string>& columns);

// Plays `policy` on the suite's messages from `in`, answering on `out`, until bye or the end of
// the input. Returns 0, or 2 after a line to stderr when the input is not the protocol.
int serve(Policy& policy, int in = 0, int out = 1);

}  // namespace twofacets::agent
