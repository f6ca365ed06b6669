#pragma once
// The agent protocol (docs/agent-protocol.md, version kProtocolVersion): the suite's messages as
// text, and the agent's answers read and checked. One JSON object a line each way, in strict
// alternation: every suite message but `start` and `bye` is answered by exactly one line.
// Pure functions of text, so that every refusal is a unit test (tests/agent/protocol_test).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace twofacets::agent {

inline constexpr int kProtocolVersion = 1;
// The longest line either side may send, its '\n' excluded: an epoch report of a 10,000-state
// maze's values fits with room to spare; a runaway writer is cut off here, not buffered.
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;
// How much of an offending line a message quotes.
inline constexpr std::size_t kQuoteBytes = 200;
// Extra columns an agent may declare, and the length of their names.
inline constexpr std::size_t kMaxColumns = 32;
inline constexpr std::size_t kMaxColumnName = 32;

// What the handshake tells the agent about the task.
struct Hello {
  std::string scenario;
  int states = 0;
  int actions = 0;
  double discount = 0;  // learning.gamma: the discount P3's V* is computed with
};

// The suite's messages, each one line without its '\n'.
std::string helloLine(const Hello& h);
std::string startLine(std::uint64_t seed, std::uint64_t agentSeed);
std::string resetLine(int epoch, int state);
std::string byeLine();
// A step's message is the hot path: written into `out` (cleared first) without allocating once
// `out` has grown to a line's size.
void stepLine(std::string& out, double reward, int state, bool terminated, bool truncated);

// A protocol violation found in an answer: `what` says which rule ("not JSON", "the action 7 is
// not from 0 to 3"); the caller adds the seed, the step and the quoted line.
struct Violation {
  std::string what;
};

// The answer to hello. `columns` are the names the agent will record at epoch ends besides the
// standard ones (kStandardRecords).
struct Ready {
  std::vector<std::string> columns;
};
// The standard columns of epochs.csv an epoch report may fill (O1); any other name must be
// declared in the ready answer.
inline constexpr std::string_view kStandardRecords[] = {"detections", "temperature", "learning_rate"};

// Every field that can be wrong is checked; a failure returns the Violation.
struct ReadyOrViolation {
  std::optional<Ready> ready;
  Violation violation;
};
ReadyOrViolation parseReady(std::string_view line);

// The answer to reset or a step that did not end the epoch: an action in [0, actions).
struct ActionOrViolation {
  int action = -1;  // -1 with `violation` set
  Violation violation;
};
ActionOrViolation parseAction(std::string_view line, int actions);

// The answer to the step that ended an epoch. NaN stands for "not reported" in every field.
struct EpochReport {
  std::vector<double> values;  // V(s) for every state, or empty
  double detections = -1;      // a whole number >= 0, or -1
  double temperature = std::numeric_limits<double>::quiet_NaN();
  double learningRate = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> extras;  // one per declared column, NaN where not recorded
};
struct ReportOrViolation {
  std::optional<EpochReport> report;
  Violation violation;
};
ReportOrViolation parseEpochReport(std::string_view line, int states, const std::vector<std::string>& columns);

// `line` cut to kQuoteBytes, "... (N bytes)" when longer; for messages.
std::string quoteLine(std::string_view line);

}  // namespace twofacets::agent
