#include "agent/session.hpp"

#include <charconv>

#include "agent/errors.hpp"
#include "core/error.hpp"
#include "io/number.hpp"

namespace twofacets::agent {

namespace {
using Clock = std::chrono::steady_clock;
// The longest --agent-timeout: a day per answer.
constexpr double kMaxAgentTimeout = 86400;
}  // namespace

Clock::duration agentTimeout(double seconds) {
  if (!(seconds > 0) || seconds > kMaxAgentTimeout)
    throw InputError("--agent-timeout " + formatDouble(seconds) + ": must be above 0 and at most 86400 seconds");
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

std::string describeSeconds(Clock::duration d) {
  const double s = std::chrono::duration<double>(d).count();
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, s);
  return std::string(buf, r.ptr) + " s";
}

ProcessPolicy::ProcessPolicy(const AgentCommand& command, const std::string& logPath, const Hello& hello,
                             const SessionOptions& options)
try : commandText_(command.text),
      options_(options),
      states_(hello.states),
      actions_(hello.actions),
      process_(command.words, logPath, options.timeout) {
  send(helloLine(hello));
  const std::string_view line = receive();
  auto r = parseReady(line);
  if (!r.ready) violation(r.violation.what, line);
  columns_ = std::move(r.ready->columns);
} catch (const AgentCrashed& e) {
  const std::string prefix = options.commandFlag + " '" + command.text + "': ";
  if (std::string_view(e.what()).starts_with(prefix)) throw;
  throw AgentCrashed(prefix + e.what());  // the process could not be started
}

std::string ProcessPolicy::where() const {
  std::string at = options_.commandFlag + " '" + commandText_ + "': ";
  if (phase_ == Phase::Handshake) return at + "the handshake";
  if (phase_ == Phase::Bye) return at + "after its last seed";
  at += "seed " + std::to_string(seed_);
  if (epoch_ == 0) return at + ", before its first epoch";
  at += ", epoch " + std::to_string(epoch_);
  return at + (reporting_ ? ", its report at the end of the epoch" : ", step " + std::to_string(step_));
}

void ProcessPolicy::violation(const std::string& what, std::string_view line) {
  throw ProtocolError(where() + ": " + what + ": " + quoteLine(line) + " (the agent's stderr is in " +
                      process_.logPath() + ")");
}

void ProcessPolicy::crashed(const std::string& when) {
  const int status = process_.reap();
  throw AgentCrashed(where() + ": the agent " + describeWaitStatus(status) + " " + when + " (its stderr is in " +
                     process_.logPath() + ")");
}

void ProcessPolicy::send(std::string_view line) {
  switch (process_.send(line)) {
    case ProcessEvent::Ok: return;
    case ProcessEvent::Timeout:
      throw ProtocolError(where() + ": the agent read none of its input for " + describeSeconds(options_.timeout) +
                          " (" + options_.timeoutFlag + "; its stderr is in " + process_.logPath() + ")");
    default: crashed("before the suite was done with it");
  }
}

std::string_view ProcessPolicy::receive() {
  std::string_view line;
  switch (process_.receive(line)) {
    case ProcessEvent::Ok: return line;
    case ProcessEvent::Timeout:
      throw ProtocolError(where() + ": no answer within " + describeSeconds(options_.timeout) + " (" +
                          options_.timeoutFlag + "; the agent's stderr is in " + process_.logPath() + ")");
    case ProcessEvent::TooLong:
      violation("a line longer than " + std::to_string(kMaxLineBytes) + " bytes", line);
    case ProcessEvent::Closed: break;
  }
  crashed("instead of answering");
}

void ProcessPolicy::start(std::uint64_t seed, std::uint64_t agentSeed) {
  phase_ = Phase::Seeds;
  seed_ = seed;
  epoch_ = step_ = 0;
  reporting_ = false;
  send(startLine(seed, agentSeed));
}

int ProcessPolicy::askAction() {
  const std::string_view line = receive();
  const auto r = parseAction(line, actions_);
  if (r.action < 0) violation(r.violation.what, line);
  return r.action;
}

int ProcessPolicy::reset(int epoch, int state) {
  epoch_ = epoch;
  step_ = 1;
  reporting_ = false;
  send(resetLine(epoch, state));
  return askAction();
}

int ProcessPolicy::step(double reward, int state) {
  ++step_;
  stepLine(line_, reward, state, false, false);
  send(line_);
  return askAction();
}

EpochReport ProcessPolicy::end(double reward, int state, bool terminated) {
  reporting_ = true;
  stepLine(line_, reward, state, terminated, !terminated);
  send(line_);
  const std::string_view line = receive();
  auto r = parseEpochReport(line, states_, columns_);
  if (!r.report) violation(r.violation.what, line);
  return std::move(*r.report);
}

void ProcessPolicy::finish() {
  phase_ = Phase::Bye;
  send(byeLine());
  const int status = process_.finish();
  if (status != 0)
    throw AgentCrashed(where() + ": the agent " + describeWaitStatus(status) + " (its stderr is in " +
                       process_.logPath() + ")");
}

}  // namespace twofacets::agent
