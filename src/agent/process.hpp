#pragma once
// One agent process: started from its words (no shell), its stdin and stdout pipes to us, its
// stderr to a log file. Lines are sent whole and read back bounded (kMaxLineBytes) within a
// deadline. What goes wrong is returned as a ProcessEvent, never thrown, so that the caller
// (agent/session.hpp) can word the one-line error with the seed and the step it was at.
#include <sys/types.h>

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace twofacets::agent {

enum class ProcessEvent {
  Ok,
  Closed,    // the agent closed its stdout or its stdin (it exited or is exiting)
  Timeout,   // no whole line, or no room to write, before the deadline
  TooLong,   // a line passed kMaxLineBytes without its '\n'
};

class AgentProcess {
 public:
  // Starts `words` (words[0] looked up on PATH as execvp does) with stderr appended to `logPath`.
  // Throws AgentCrashed (agent/errors.hpp) when it cannot be started at all.
  AgentProcess(const std::vector<std::string>& words, const std::string& logPath);
  ~AgentProcess();  // a process still running is killed (SIGKILL) and reaped
  AgentProcess(const AgentProcess&) = delete;
  AgentProcess& operator=(const AgentProcess&) = delete;

  // Writes `line` and a '\n' in one write where the pipe has room.
  ProcessEvent send(std::string_view line, std::chrono::steady_clock::time_point deadline);
  // The next line without its '\n' (valid until the next call). On TooLong, `line` is the
  // first kMaxLineBytes bytes received.
  ProcessEvent receive(std::string_view& line, std::chrono::steady_clock::time_point deadline);
  // Closes stdin, discards what the agent still writes, and waits for it to exit; kills it at
  // the deadline. Returns the wait status (waitpid's), or -1 when it had to be killed.
  int finish(std::chrono::steady_clock::time_point deadline);
  // After Closed: waits up to the deadline for the exit, kills it then; the wait status, or -1.
  int reap(std::chrono::steady_clock::time_point deadline);

  pid_t pid() const { return pid_; }
  const std::string& logPath() const { return logPath_; }

 private:
  void closeFd(int& fd);
  void kill();

  pid_t pid_ = -1;
  int toAgent_ = -1;    // our end of its stdin
  int fromAgent_ = -1;  // our end of its stdout
  std::string logPath_;
  std::vector<char> buffer_;  // [consumed_, filled_): read and not yet returned
  std::size_t consumed_ = 0, scanned_ = 0, filled_ = 0;
  int status_ = 0;
  bool reaped_ = false;
};

// "exited with status 3", "was killed by signal 9 (Killed)", "did not exit and was killed".
std::string describeWaitStatus(int status);

}  // namespace twofacets::agent
