#include "agent/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/time.h>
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

timeval toTimeval(Clock::duration d) {
  const auto us = std::max<long long>(1, std::chrono::duration_cast<std::chrono::microseconds>(d).count());
  return {static_cast<time_t>(us / 1000000), static_cast<suseconds_t>(us % 1000000)};  // {0, 0} would mean forever
}

void setTimeout(int fd, int option, Clock::duration d) {
  const timeval tv = toTimeval(d);
  setsockopt(fd, SOL_SOCKET, option, &tv, sizeof tv);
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

AgentProcess::AgentProcess(const std::vector<std::string>& words, const std::string& logPath, Duration timeout)
    : timeout_(timeout), logPath_(logPath) {
  if (words.empty()) throw AgentCrashed("cannot start an agent from an empty command");
  int in[2] = {-1, -1}, out[2] = {-1, -1};
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in) != 0 ||
      socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, out) != 0) {
    const int err = errno;
    for (int fd : {in[0], in[1], out[0], out[1]})
      if (fd >= 0) ::close(fd);
    throw AgentCrashed("cannot start '" + joinWords(words) + "': cannot make its stdin and stdout: " + std::strerror(err));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[1], 0);  // dup2 clears close-on-exec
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
  ::close(in[1]);
  ::close(out[1]);
  if (rc != 0) {
    ::close(in[0]);
    ::close(out[0]);
    pid_ = -1;
    throw AgentCrashed("cannot start '" + joinWords(words) + "': " + std::strerror(rc) +
                       (rc == ENOENT ? " (no such program, or the log " + logPath + " cannot be created)" : ""));
  }
  toAgent_ = in[0];
  fromAgent_ = out[0];
  shutdown(toAgent_, SHUT_RD);  // each socket carries one direction, as a pipe would
  shutdown(fromAgent_, SHUT_WR);
  setTimeout(toAgent_, SO_SNDTIMEO, timeout_);
  receiveTimeout(timeout_);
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

void AgentProcess::receiveTimeout(Duration d) {
  if (d == receiveTimeoutSet_) return;
  setTimeout(fromAgent_, SO_RCVTIMEO, d);
  receiveTimeoutSet_ = d;
}

ProcessEvent AgentProcess::send(std::string_view line) {
  if (toAgent_ < 0) return ProcessEvent::Closed;
  char newline = '\n';
  iovec parts[2] = {{const_cast<char*>(line.data()), line.size()}, {&newline, 1}};
  std::size_t left = line.size() + 1;
  msghdr m{};
  m.msg_iov = parts;
  m.msg_iovlen = 2;
  for (;;) {
    const ssize_t n = ::sendmsg(toAgent_, &m, MSG_NOSIGNAL);  // a gone reader is EPIPE, not SIGPIPE
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno == EAGAIN || errno == EWOULDBLOCK ? ProcessEvent::Timeout : ProcessEvent::Closed;
    }
    auto done = static_cast<std::size_t>(n);
    left -= done;
    if (left == 0) return ProcessEvent::Ok;
    for (iovec& p : parts) {  // a partial write: what is left of the two parts
      const std::size_t take = std::min(done, p.iov_len);
      p.iov_base = static_cast<char*>(p.iov_base) + take;
      p.iov_len -= take;
      done -= take;
    }
    if (parts[0].iov_len == 0) m.msg_iov = &parts[1], m.msg_iovlen = 1;
  }
}

ProcessEvent AgentProcess::receive(std::string_view& line) {
  // buffer_[consumed_, filled_) holds what was read and not returned; [consumed_, scanned_) has
  // no '\n'. The returned line is left in place until the next call.
  if (consumed_ == filled_) consumed_ = scanned_ = filled_ = 0;
  const auto deadline = Clock::now() + timeout_;
  receiveTimeout(timeout_);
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
    if (filled_ > consumed_) {  // a partial line: the rest must come within what is left of the wait
      const auto left = deadline - Clock::now();
      if (left <= Duration::zero()) return ProcessEvent::Timeout;
      receiveTimeout(left);
    }
    const ssize_t n = ::recv(fromAgent_, buffer_.data() + filled_, buffer_.size() - filled_, 0);
    if (n > 0) {
      filled_ += static_cast<std::size_t>(n);
      continue;
    }
    if (n == 0) return ProcessEvent::Closed;
    if (errno == EINTR) continue;
    return errno == EAGAIN || errno == EWOULDBLOCK ? ProcessEvent::Timeout : ProcessEvent::Closed;
  }
}

int AgentProcess::finish() {
  closeFd(toAgent_);  // the agent reads EOF
  char sink[4096];
  receiveTimeout(timeout_);
  for (;;) {  // what it still writes is not read; its EOF, or the timeout, ends the wait
    const ssize_t n = ::recv(fromAgent_, sink, sizeof sink, 0);
    if (n > 0 || (n < 0 && errno == EINTR)) continue;
    break;
  }
  closeFd(fromAgent_);
  return reap();
}

int AgentProcess::reap() {
  if (reaped_) return status_;
  const auto deadline = Clock::now() + timeout_;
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
