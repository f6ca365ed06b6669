#include "agent/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

#include "agent/errors.hpp"
#include "agent/protocol.hpp"

extern char** environ;

namespace twofacets::agent {

namespace {

using Clock = std::chrono::steady_clock;

// poll's timeout for a deadline: at least 1 ms while any time is left, 0 once it has passed.
int pollMillis(Clock::time_point deadline) {
  const auto left = deadline - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return static_cast<int>(std::min<long long>(ms, 1 << 30));
}

// A write into a pipe whose reader has gone raises SIGPIPE, which would end the whole suite
// without a word. While a line is written SIGPIPE is blocked in this thread, and one the write
// raised is taken back, so the write just fails with EPIPE; the process-wide disposition is
// never touched (the library has no global state).
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    wasPending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlock() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;
  void takeBack() {
    if (wasPending_) return;  // not ours to take
    const timespec zero{};
    sigtimedwait(&pipe_, nullptr, &zero);
  }

 private:
  sigset_t pipe_{}, old_{};
  bool wasPending_ = false;
};

void setNonBlocking(int fd) {
  const int flags = fcntl(fd, F_GETFL);
  if (flags >= 0) fcntl(fd, F_SETFL, flags | O_NONBLOCK);
}

std::string joinWords(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

std::string describeWaitStatus(int status) {
  if (status == -1) return "did not exit in time and was killed";
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = strsignal(sig);
    return "was killed by signal " + std::to_string(sig) + (name ? " (" + std::string(name) + ")" : "");
  }
  return "ended with wait status " + std::to_string(status);
}

AgentProcess::AgentProcess(const std::vector<std::string>& words, const std::string& logPath) : logPath_(logPath) {
  if (words.empty()) throw AgentCrashed("cannot start an agent from an empty command");
  int in[2] = {-1, -1}, out[2] = {-1, -1};
  if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0) {
    const int err = errno;
    for (int fd : {in[0], in[1], out[0], out[1]})
      if (fd >= 0) ::close(fd);
    throw AgentCrashed("cannot start '" + joinWords(words) + "': cannot make its pipes: " + std::strerror(err));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);   // dup2 clears close-on-exec
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_addopen(&actions, 2, logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // The agent starts with no signal blocked and SIGPIPE at its default, whatever this thread has.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, pipe;
  sigemptyset(&none);
  sigemptyset(&pipe);
  sigaddset(&pipe, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &pipe);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv;
  for (const auto& w : words) argv.push_back(const_cast<char*>(w.c_str()));
  argv.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, argv[0], &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(in[0]);
  ::close(out[1]);
  if (rc != 0) {
    ::close(in[1]);
    ::close(out[0]);
    pid_ = -1;
    throw AgentCrashed("cannot start '" + joinWords(words) + "': " + std::strerror(rc) +
                       (rc == ENOENT ? " (no such program, or the log " + logPath + " cannot be created)" : ""));
  }
  toAgent_ = in[1];
  fromAgent_ = out[0];
  setNonBlocking(toAgent_);
  setNonBlocking(fromAgent_);
  buffer_.resize(std::size_t{64} << 10);
}

AgentProcess::~AgentProcess() {
  closeFd(toAgent_);
  closeFd(fromAgent_);
  kill();
}

void AgentProcess::closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

void AgentProcess::kill() {
  if (pid_ <= 0 || reaped_) return;
  ::kill(pid_, SIGKILL);
  while (waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
  }
  reaped_ = true;
}

ProcessEvent AgentProcess::send(std::string_view line, Clock::time_point deadline) {
  if (toAgent_ < 0) return ProcessEvent::Closed;
  char newline = '\n';
  iovec parts[2] = {{const_cast<char*>(line.data()), line.size()}, {&newline, 1}};
  std::size_t left = line.size() + 1;
  SigpipeBlock block;
  for (;;) {
    iovec* first = parts[0].iov_len > 0 ? &parts[0] : &parts[1];
    const int count = first == &parts[0] ? 2 : 1;
    const ssize_t n = ::writev(toAgent_, first, count);
    if (n >= 0) {
      auto done = static_cast<std::size_t>(n);
      left -= done;
      if (left == 0) return ProcessEvent::Ok;
      for (iovec& p : parts) {
        const std::size_t take = std::min(done, p.iov_len);
        p.iov_base = static_cast<char*>(p.iov_base) + take;
        p.iov_len -= take;
        done -= take;
      }
      continue;
    }
    if (errno == EINTR) continue;
    if (errno == EPIPE) {
      block.takeBack();
      return ProcessEvent::Closed;
    }
    if (errno != EAGAIN && errno != EWOULDBLOCK) return ProcessEvent::Closed;
    pollfd p{toAgent_, POLLOUT, 0};
    const int r = ::poll(&p, 1, pollMillis(deadline));
    if (r == 0) return ProcessEvent::Timeout;
    if (r < 0 && errno != EINTR) return ProcessEvent::Closed;
  }
}

ProcessEvent AgentProcess::receive(std::string_view& line, Clock::time_point deadline) {
  // buffer_[consumed_, filled_) holds what was read and not returned; [consumed_, scanned_) has
  // no '\n'. The returned line is left in place until the next call.
  if (consumed_ == filled_) consumed_ = scanned_ = filled_ = 0;
  for (;;) {
    const char* begin = buffer_.data();
    if (const void* nl = std::memchr(begin + scanned_, '\n', filled_ - scanned_)) {
      const auto at = static_cast<std::size_t>(static_cast<const char*>(nl) - begin);
      line = std::string_view(begin + consumed_, at - consumed_);
      consumed_ = scanned_ = at + 1;
      return ProcessEvent::Ok;
    }
    scanned_ = filled_;
    if (filled_ - consumed_ > kMaxLineBytes) {
      line = std::string_view(begin + consumed_, kMaxLineBytes);
      return ProcessEvent::TooLong;
    }
    if (filled_ == buffer_.size()) {  // make room: move the partial line to the front, then grow
      if (consumed_ > 0) {
        std::memmove(buffer_.data(), buffer_.data() + consumed_, filled_ - consumed_);
        filled_ -= consumed_;
        scanned_ -= consumed_;
        consumed_ = 0;
      }
      if (filled_ == buffer_.size()) buffer_.resize(std::min(buffer_.size() * 2, kMaxLineBytes + 2));
    }
    const ssize_t n = ::read(fromAgent_, buffer_.data() + filled_, buffer_.size() - filled_);
    if (n > 0) {
      filled_ += static_cast<std::size_t>(n);
      continue;
    }
    if (n == 0) return ProcessEvent::Closed;
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return ProcessEvent::Closed;
    pollfd p{fromAgent_, POLLIN, 0};
    const int r = ::poll(&p, 1, pollMillis(deadline));
    if (r == 0) return ProcessEvent::Timeout;
    if (r < 0 && errno != EINTR) return ProcessEvent::Closed;
  }
}

int AgentProcess::finish(Clock::time_point deadline) {
  closeFd(toAgent_);
  char sink[4096];
  while (fromAgent_ >= 0) {
    const ssize_t n = ::read(fromAgent_, sink, sizeof sink);
    if (n > 0) continue;
    if (n == 0) break;
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) break;
    pollfd p{fromAgent_, POLLIN, 0};
    if (::poll(&p, 1, pollMillis(deadline)) == 0) break;  // still open at the deadline
  }
  closeFd(fromAgent_);
  return reap(deadline);
}

int AgentProcess::reap(Clock::time_point deadline) {
  if (reaped_) return status_;
  auto pause = std::chrono::microseconds(100);
  for (;;) {
    const pid_t r = waitpid(pid_, &status_, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      return status_;
    }
    if (r < 0 && errno != EINTR) {  // not our child any more: nothing to wait for
      reaped_ = true;
      return status_ = -1;
    }
    if (Clock::now() >= deadline) {
      kill();
      return -1;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
  }
}

}  // namespace twofacets::agent
