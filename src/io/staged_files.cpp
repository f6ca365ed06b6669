#include "io/staged_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/folder_lock.hpp"
#include "io/seal.hpp"

namespace twofacets {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kStagingPrefix = ".twofacets-staging.";
constexpr const char* kListName = ".commit-list";
// The files the commit removes, one a line; written before the list, so it counts only once the
// list is there.
constexpr const char* kRemovalsName = ".commit-removals";

void createFolders(const fs::path& folder, const std::string& context) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) throw InputError(context + ": cannot create the folder " + folder.string());
}

void moveInto(const fs::path& from, const fs::path& to) {
  createFolders(to.parent_path(), to.string());
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) throw ResourceError(to.string() + ": cannot rename into place: " + ec.message());
}

// The list: one relative path a line. A path never holds a newline (add() refuses one).
std::vector<std::string> readList(const std::string& path) {
  const std::string text = readFileText(path, kSpecFileLimit);
  std::vector<std::string> out;
  for (std::size_t pos = 0; pos < text.size();) {
    const auto end = text.find('\n', pos);
    if (end == std::string::npos) break;  // the list is written whole or not at all
    out.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

bool safeRelative(const std::string& p) {
  if (p.empty() || p.find('\n') != std::string::npos || p.front() == '/') return false;
  for (const auto& part : fs::path(p))
    if (part == ".." || part == "." || part.string().rfind(kStagingPrefix, 0) == 0) return false;
  return true;
}

}  // namespace

void StagedFiles::add(std::string relativePath, std::string content) {
  if (!safeRelative(relativePath)) throw std::logic_error("StagedFiles: not a plain relative path: " + relativePath);
  // O5a: a sealed CSV is two files of the commit; a CSV without a seal replaces a stale one.
  if (hasSealSidecar(relativePath)) {
    std::string sidecar = relativePath + std::string(kSealSidecarSuffix);
    if (const auto split = splitSealLine(content)) {
      std::string seal(split->sealLine);
      content.resize(split->body.size());
      files_.emplace_back(std::move(relativePath), std::move(content));
      files_.emplace_back(std::move(sidecar), std::move(seal));
      return;
    }
    removals_.push_back(std::move(sidecar));
  }
  files_.emplace_back(std::move(relativePath), std::move(content));
}

void StagedFiles::remove(std::string relativePath) {
  if (!safeRelative(relativePath)) throw std::logic_error("StagedFiles: not a plain relative path: " + relativePath);
  if (hasSealSidecar(relativePath)) removals_.push_back(relativePath + std::string(kSealSidecarSuffix));
  removals_.push_back(std::move(relativePath));
}

namespace {

std::vector<fs::path> stagingFolders(const std::string& folder) {
  std::error_code ec;
  std::vector<fs::path> staging;
  for (const auto& e : fs::directory_iterator(folder.empty() ? "." : folder, ec))
    if (e.path().filename().string().rfind(kStagingPrefix, 0) == 0) staging.push_back(e.path());
  std::sort(staging.begin(), staging.end());
  return staging;
}

void removeFile(const fs::path& path) {
  std::error_code ec;
  fs::remove(path, ec);
  if (ec) throw ResourceError(path.string() + ": cannot remove the file a write replaces: " + ec.message());
}

// After the commit point: the new files into place, then the files the commit removes.
void finishCommit(const fs::path& staging, const std::string& folder, const std::vector<std::string>& files,
                  const std::vector<std::string>& removals) {
  for (const auto& rel : files)
    if (safeRelative(rel) && fs::exists(staging / rel)) moveInto(staging / rel, fs::path(folder) / rel);
  for (const auto& rel : removals)
    if (safeRelative(rel)) removeFile(fs::path(folder) / rel);
}

}  // namespace

void finishInterruptedCommits(const std::string& folder) {
  std::error_code ec;
  for (const auto& dir : stagingFolders(folder)) {
    const fs::path list = dir / kListName;
    if (fs::exists(list)) {
      const fs::path removals = dir / kRemovalsName;
      finishCommit(dir, folder, readList(list.string()),
                   fs::exists(removals) ? readList(removals.string()) : std::vector<std::string>{});
    }
    fs::remove_all(dir, ec);
    if (ec) throw ResourceError(dir.string() + ": cannot remove an interrupted write's staging folder: " + ec.message());
  }
}

void finishInterruptedWrites(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec) || stagingFolders(folder).empty()) return;
  const FolderLock lock = FolderLock::wait(folder, kCommitLock, FolderLock::Mode::exclusive);
  finishInterruptedCommits(folder);
}

void requireNoInterruptedCommit(const std::string& folder) {
  for (const auto& dir : stagingFolders(folder)) {
    std::error_code ec;
    if (!fs::exists(dir / kListName, ec)) continue;  // before its commit point: the old files stand
    bool busy = false;
    try {
      busy = !FolderLock::tryTake(folder, kCommitLock, FolderLock::Mode::shared).has_value();
    } catch (const InputError&) {  // a folder we may not write into: no writer is at work there
    } catch (const ResourceError&) {
    }
    if (busy)
      throw ResourceError(folder + ": a command is writing into the folder (" + folder + "/.twofacets-" + kCommitLock +
                          ".lock is held); read it when that command has ended");
    throw InputError(dir.string() + ": a write into " + folder +
                     " was interrupted after its commit point, so the folder's files may be part old, part new; "
                     "the next command that writes into the folder finishes it (rerun the one that was interrupted)");
  }
}

void StagedFiles::commit(const std::function<void()>& check) {
  for (const auto& [rel, content] : files_)
    if (std::find(removals_.begin(), removals_.end(), rel) != removals_.end())
      throw std::logic_error("StagedFiles: a file both written and removed: " + rel);
  createFolders(folder_, folder_);
  const FolderLock lock = FolderLock::wait(folder_, kCommitLock, FolderLock::Mode::exclusive);
  finishInterruptedCommits(folder_);
  if (check) check();
  std::random_device rd;
  const fs::path staging = fs::path(folder_) / (std::string(kStagingPrefix) + std::to_string(::getpid()) + "." +
                                                std::to_string(rd()));
  createFolders(staging, folder_);
  try {
    std::string list;
    for (const auto& [rel, content] : files_) {
      createFolders((staging / rel).parent_path(), folder_);
      writeBytesAtomic((staging / rel).string(), content);
      list += rel;
      list += '\n';
    }
    if (!removals_.empty()) {
      std::string removals;
      for (const auto& rel : removals_) removals += rel + '\n';
      writeFileAtomic((staging / kRemovalsName).string(), removals);
    }
    writeFileAtomic((staging / kListName).string(), list);  // the commit point
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }
  std::vector<std::string> names;
  for (const auto& [rel, content] : files_) names.push_back(rel);
  finishCommit(staging, folder_, names, removals_);
  std::error_code ec;
  fs::remove_all(staging, ec);
}

void writeFiles(const std::string& folder, const Files& files, const std::function<void()>& check) {
  StagedFiles staged(folder);
  for (const auto& [name, content] : files) staged.add(name, content);
  staged.commit(check);
}

void writeFilesTogether(const std::vector<std::pair<std::string, std::string>>& files) {
  if (files.empty()) return;
  const fs::path folder = fs::path(files.front().first).parent_path();
  StagedFiles staged(folder.empty() ? "." : folder.string());
  for (const auto& [path, content] : files) {
    if (fs::path(path).parent_path() != folder) throw std::logic_error("writeFilesTogether: files of several folders");
    staged.add(fs::path(path).filename().string(), content);
  }
  staged.commit();
}

}  // namespace twofacets
