#pragma once
// One agent process: started from its words (no shell), its stdin and stdout the ends of two
// Unix stream socket pairs (a pipe each way to the agent: read, write and EOF as on a pipe), its
// stderr a log file. Sockets rather than pipes because they let a step cost the suite one system
// call each way: a send that cannot raise SIGPIPE (MSG_NOSIGNAL) and a blocking receive bounded
// by the timeout (SO_RCVTIMEO), where a pipe needs a signal mask around every write and a poll
// before every read (docs/performance.md, "The agent protocol"). Lines are read back bounded
// (kMaxLineBytes). What goes wrong is returned as a ProcessEvent, never thrown, so that the
// caller (agent/session.hpp) words the one-line error with the seed and step it was at.
#include <sys/types.h>

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace twofacets::agent {

enum class ProcessEvent {
  Ok,
  Closed,    // the agent closed its stdout or its stdin (it exited or is exiting)
  Timeout,   // no byte, or no room to write, for the timeout
  TooLong,   // a line passed kMaxLineBytes without its '\n'
};

class AgentProcess {
 public:
  using Duration = std::chrono::steady_clock::duration;
  // Starts `words` (words[0] looked up on PATH as execvp does) with stderr written to `logPath`.
  // `timeout` bounds every send and every wait for a line. Throws AgentCrashed (agent/errors.hpp)
  // when it cannot be started at all.
  AgentProcess(const std::vector<std::string>& words, const std::string& logPath, Duration timeout);
  ~AgentProcess();  // a process still running is killed (SIGKILL) and reaped
  AgentProcess(const AgentProcess&) = delete;
  AgentProcess& operator=(const AgentProcess&) = delete;

  // Writes `line` and a '\n'.
  ProcessEvent send(std::string_view line);
  // The next line without its '\n' (valid until the next call), waiting at most the timeout
  // from the call. On TooLong, `line` is the first kMaxLineBytes bytes received.
  ProcessEvent receive(std::string_view& line);
  // Closes stdin, discards what the agent still writes, and waits up to the timeout for it to
  // exit, then kills it. Returns the wait status (waitpid's), or -1 when it had to be killed.
  int finish();
  // After Closed: waits up to the timeout for the exit, kills it then; the wait status, or -1.
  int reap();

  pid_t pid() const { return pid_; }
  const std::string& logPath() const { return logPath_; }

 private:
  void closeFd(int& fd);
  void kill();
  // Sets SO_RCVTIMEO when the wait allowed differs from the one set (only after a partial line).
  void receiveTimeout(Duration d);

  pid_t pid_ = -1;
  int toAgent_ = -1;    // our end of its stdin
  int fromAgent_ = -1;  // our end of its stdout
  Duration timeout_;
  Duration receiveTimeoutSet_{};
  std::string logPath_;
  std::vector<char> buffer_;  // [consumed_, filled_): read and not yet returned
  std::size_t consumed_ = 0, scanned_ = 0, filled_ = 0;
  int status_ = 0;
  bool reaped_ = false;
};

// "exited with status 3", "was killed by signal 9 (Killed)", "did not exit in time and was killed".
std::string describeWaitStatus(int status);

}  // namespace twofacets::agent
