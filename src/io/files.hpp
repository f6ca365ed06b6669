#pragma once
// Every file the suite reads or writes goes through these: reads are bounded (a path to
// /dev/zero, a FIFO or a stray 1 GB file is refused, not read without end) and writes are
// atomic (a temporary file in the same folder, flushed to disk, then renamed), so a file is
// either the old one or the whole new one.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace twofacets {

// What may be read, by kind of file. Spec inputs (mazes, TOML, the register) are small text;
// results (epochs.csv, chunks, manifests, tables) grow with the seeds: 1,000 seeds x 200 epochs
// of epochs.csv are about 12 MB, so 16 GiB leaves room for a million seeds.
inline constexpr std::uint64_t kSpecFileLimit = std::uint64_t{4} << 20;
inline constexpr std::uint64_t kResultsFileLimit = std::uint64_t{16} << 30;

// The whole regular file. A CSV's seal line kept beside it (NAME.csv.seal, O5a in io/seal.hpp)
// is joined to its end, so the text is what was written. InputError "<path>: cannot open file", "<path>: not a regular file",
// "<path>: larger than the N bytes allowed for <what>".
std::string readFileText(const std::string& path, std::uint64_t limit = kResultsFileLimit);
// The same, or nullopt when nothing is at `path` (an output that may not exist yet). A path
// that exists but cannot be read, or is not a regular file or too large, still throws.
std::optional<std::string> readFileIfPresent(const std::string& path, std::uint64_t limit = kResultsFileLimit);

// Writes `content` to `path` atomically. A full disk or an I/O error is a ResourceError, a
// folder that cannot be written an InputError; either way the old file, if any, is untouched.
// A CSV whose last line is a seal line is written as two files (O5a): the body to `path`, the
// seal line to `path`.seal (a kill between the two renames leaves a pair whose seal does not
// match, which every reader refuses); a CSV without one removes a stale seal file.
void writeFileAtomic(const std::string& path, std::string_view content);
// Exactly `content` at `path`, atomically, with no seal file (the staging of io/staged_files.hpp,
// which splits a sealed CSV itself so that both files are in its commit).
void writeBytesAtomic(const std::string& path, std::string_view content);

// Letters, digits, '.', '_', '-' only, not starting with '.': safe as a file or folder name.
bool isFileNameSafe(const std::string& id);

// Lower-case hex SHA-256.
std::string sha256Hex(std::string_view data);
std::string sha256File(const std::string& path, std::uint64_t limit = kResultsFileLimit);

}  // namespace twofacets
