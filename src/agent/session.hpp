#pragma once
// The suite's side of the protocol with one agent process: the handshake when it starts, then
// the seeds it is given in turn, each message answered within the timeout. Anything that goes
// wrong ends the run with one line naming the command, the seed, the epoch and step, what went
// wrong (the offending line quoted, cut to kQuoteBytes) and the agent's stderr log: ProtocolError
// (exit 2) or AgentCrashed (exit 1), agent/errors.hpp.
#include <chrono>
#include <string>
#include <vector>

#include "agent/command.hpp"
#include "agent/policy.hpp"
#include "agent/process.hpp"

namespace twofacets::agent {

struct SessionOptions {
  std::chrono::steady_clock::duration timeout = std::chrono::seconds(30);  // per answer
  std::string timeoutFlag = "--agent-timeout";
  std::string commandFlag = "--agent-cmd";
};

// --agent-timeout's seconds as a session's timeout: above 0 and at most a day per answer, else
// an InputError naming the flag (`run --agent-cmd` and `cross run --agent-cmd`).
std::chrono::steady_clock::duration agentTimeout(double seconds);

class ProcessPolicy final : public Policy {
 public:
  // Starts the process (stderr to `logPath`) and does the handshake.
  ProcessPolicy(const AgentCommand& command, const std::string& logPath, const Hello& hello,
                const SessionOptions& options);
  // The extra columns the agent declared in its ready answer.
  const std::vector<std::string>& columns() const { return columns_; }

  void start(std::uint64_t seed, std::uint64_t agentSeed) override;
  int reset(int epoch, int state) override;
  int step(double reward, int state) override;
  EpochReport end(double reward, int state, bool terminated) override;
  // Says bye, closes the agent's stdin and waits for it to exit with status 0.
  void finish();

 private:
  int askAction();
  void send(std::string_view line);
  std::string_view receive();
  std::string where() const;
  [[noreturn]] void violation(const std::string& what, std::string_view line);
  [[noreturn]] void crashed(const std::string& when);

  std::string commandText_;
  SessionOptions options_;
  int states_, actions_;
  AgentProcess process_;
  std::vector<std::string> columns_;
  std::string line_;  // the step message, reused
  // Where the conversation is, for messages: the handshake, or a seed's epoch and step.
  enum class Phase { Handshake, Seeds, Bye } phase_ = Phase::Handshake;
  std::uint64_t seed_ = 0;
  int epoch_ = 0, step_ = 0;
  bool reporting_ = false;
};

// "30 s", "0.5 s": a timeout as its flag was given.
std::string describeSeconds(std::chrono::steady_clock::duration d);

}  // namespace twofacets::agent
