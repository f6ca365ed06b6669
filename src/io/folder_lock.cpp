#include "io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/error.hpp"

namespace twofacets {
namespace {

int openLockFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int err = errno;
    const std::string msg = path + ": cannot create the lock file: " + std::strerror(err);
    if (err == ENOSPC || err == EIO || err == EDQUOT) throw ResourceError(msg);
    throw InputError(msg);
  }
  return fd;
}

std::string lockPath(const std::string& folder, std::string_view name) {
  return folder + "/.twofacets-" + std::string(name) + ".lock";
}

int lockFlags(FolderLock::Mode mode) { return mode == FolderLock::Mode::shared ? LOCK_SH : LOCK_EX; }

}  // namespace

FolderLock FolderLock::take(const std::string& folder, std::string_view name, Mode mode, const std::string& busy) {
  if (std::optional<FolderLock> lock = tryTake(folder, name, mode)) return std::move(*lock);
  throw ResourceError(busy + " (" + lockPath(folder, name) + " is held)");
}

std::optional<FolderLock> FolderLock::tryTake(const std::string& folder, std::string_view name, Mode mode) {
  std::string path = lockPath(folder, name);
  const int fd = openLockFile(path);
  while (::flock(fd, lockFlags(mode) | LOCK_NB) != 0) {
    const int err = errno;
    if (err == EINTR) continue;
    ::close(fd);
    if (err == EWOULDBLOCK) return std::nullopt;
    throw ResourceError(path + ": cannot lock: " + std::strerror(err));
  }
  return FolderLock(fd, std::move(path));
}

FolderLock FolderLock::wait(const std::string& folder, std::string_view name, Mode mode) {
  std::string path = lockPath(folder, name);
  const int fd = openLockFile(path);
  while (::flock(fd, lockFlags(mode)) != 0) {
    const int err = errno;
    if (err == EINTR) continue;
    ::close(fd);
    throw ResourceError(path + ": cannot lock: " + std::strerror(err));
  }
  return FolderLock(fd, std::move(path));
}

FolderLock::FolderLock(FolderLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), path_(std::move(other.path_)) {}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    path_ = std::move(other.path_);
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

}  // namespace twofacets
