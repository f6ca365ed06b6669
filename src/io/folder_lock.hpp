#pragma once
// O8 (spec/algorithms.md): advisory locks (flock(2)) on a file in a folder. The kernel drops a
// lock when its holder ends, however it ends (kill -9, a lost node's process), so a lock never
// outlives the process that took it and there is nothing to clean up after a crash.
#include <optional>
#include <string>
#include <string_view>

namespace twofacets {

class FolderLock {
 public:
  enum class Mode { shared, exclusive };

  // Takes the lock now or throws ResourceError "<busy> (<lock file> is held)". The folder must
  // exist; the lock file, FOLDER/.twofacets-NAME.lock, is created if missing and left in place.
  static FolderLock take(const std::string& folder, std::string_view name, Mode mode, const std::string& busy);
  // Takes the lock now, or nullopt when another holds it (a study shard leaves a point that
  // another shard is computing, O11).
  static std::optional<FolderLock> tryTake(const std::string& folder, std::string_view name, Mode mode);
  // Waits for the lock: for critical sections that last milliseconds.
  static FolderLock wait(const std::string& folder, std::string_view name, Mode mode);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  const std::string& path() const { return path_; }

 private:
  FolderLock(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  int fd_ = -1;
  std::string path_;
};

}  // namespace twofacets
