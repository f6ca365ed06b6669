#include "io/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <utility>

#include <openssl/evp.h>

#include "core/error.hpp"
#include "io/seal.hpp"

namespace twofacets {
namespace {

// Full disks and I/O failures are the machine's; a path that cannot be written is the user's.
[[noreturn]] void writeFailed(const std::string& path, const char* what, int err) {
  const std::string msg = path + ": " + what + ": " + std::strerror(err);
  if (err == ENOSPC || err == EDQUOT || err == EIO || err == ENOMEM || err == EFBIG) throw ResourceError(msg);
  throw InputError(msg);
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

}  // namespace

namespace {

std::optional<std::string> readBytesIfPresent(const std::string& path, std::uint64_t limit) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  if (fd.get() < 0) {
    if (errno == ENOENT) return std::nullopt;
    throw InputError(path + ": cannot open file: " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw InputError(path + ": cannot open file: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a folder, expected a file");
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": not a regular file");
  if (static_cast<std::uint64_t>(st.st_size) > limit)
    throw InputError(path + ": " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(limit) +
                     " allowed for this kind of file");
  std::string data;
  data.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  // The size is re-checked while reading: the file may grow between fstat and read.
  for (;;) {
    if (got == data.size()) {
      if (data.size() >= limit) break;
      data.resize(std::min<std::uint64_t>(limit, data.size() + 65536));
    }
    const ssize_t n = ::read(fd.get(), data.data() + got, data.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path + ": read failed: " + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got == limit) {
    char extra;
    if (::read(fd.get(), &extra, 1) > 0)
      throw InputError(path + ": more than the " + std::to_string(limit) + " bytes allowed for this kind of file");
  }
  data.resize(got);
  return data;
}

}  // namespace

std::optional<std::string> readFileIfPresent(const std::string& path, std::uint64_t limit) {
  auto text = readBytesIfPresent(path, limit);
  if (!text || !hasSealSidecar(path)) return text;
  // A body cut inside a line is left alone, so that it reads as cut short, not as a row glued
  // to the seal line.
  if (!text->empty() && text->back() != '\n') return text;
  if (auto seal = readBytesIfPresent(path + std::string(kSealSidecarSuffix), kSpecFileLimit)) {
    if (text->size() + seal->size() > limit)
      throw InputError(path + ": more than the " + std::to_string(limit) + " bytes allowed for this kind of file");
    *text += *seal;
  }
  return text;
}

std::string readFileText(const std::string& path, std::uint64_t limit) {
  auto text = readFileIfPresent(path, limit);
  if (!text) throw InputError(path + ": cannot open file: no such file");
  return std::move(*text);
}

void writeBytesAtomic(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  Fd fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (fd.get() < 0) writeFailed(path, "cannot write file", errno);
  auto fail = [&](const char* what) {
    const int err = errno;
    ::close(fd.release());
    ::unlink(tmp.c_str());
    writeFailed(path, what, err);
  };
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t n = ::write(fd.get(), content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write failed");
    done += static_cast<std::size_t>(n);
  }
  // On disk before the rename, so that a crash of the machine leaves the old file or the new.
  if (::fsync(fd.get()) != 0) fail("write failed");
  if (::close(fd.release()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    writeFailed(path, "write failed", err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    writeFailed(path, "cannot rename into place", err);
  }
}

void writeFileAtomic(const std::string& path, std::string_view content) {
  if (!hasSealSidecar(path)) return writeBytesAtomic(path, content);
  const std::string sidecar = path + std::string(kSealSidecarSuffix);
  if (const auto split = splitSealLine(content)) {
    writeBytesAtomic(path, split->body);
    writeBytesAtomic(sidecar, split->sealLine);
    return;
  }
  writeBytesAtomic(path, content);
  if (::unlink(sidecar.c_str()) != 0 && errno != ENOENT) writeFailed(sidecar, "cannot remove a stale seal file", errno);
}

bool isFileNameSafe(const std::string& id) {
  if (id.empty() || id.front() == '.') return false;
  for (char c : id)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-'))
      return false;
  return true;
}

std::string sha256Hex(std::string_view data) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(data.data(), data.size(), md, &len, EVP_sha256(), nullptr);
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * len);
  for (unsigned int i = 0; i < len; ++i) {
    out += hex[md[i] >> 4];
    out += hex[md[i] & 15];
  }
  return out;
}

std::string sha256File(const std::string& path, std::uint64_t limit) { return sha256Hex(readFileText(path, limit)); }

}  // namespace twofacets
