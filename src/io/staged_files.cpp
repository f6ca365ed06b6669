#include "io/staged_files.hpp"

#include <unistd.h>

#include <filesystem>
#include <random>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/folder_lock.hpp"

namespace twofacets {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kStagingPrefix = ".twofacets-staging.";
constexpr const char* kListName = ".commit-list";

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
  files_.emplace_back(std::move(relativePath), std::move(content));
}

void finishInterruptedCommits(const std::string& folder) {
  std::error_code ec;
  std::vector<fs::path> staging;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().filename().string().rfind(kStagingPrefix, 0) == 0) staging.push_back(e.path());
  for (const auto& dir : staging) {
    const fs::path list = dir / kListName;
    if (fs::exists(list)) {
      for (const auto& rel : readList(list.string())) {
        if (!safeRelative(rel)) continue;
        if (fs::exists(dir / rel)) moveInto(dir / rel, fs::path(folder) / rel);
      }
    }
    fs::remove_all(dir, ec);
    if (ec) throw ResourceError(dir.string() + ": cannot remove an interrupted write's staging folder: " + ec.message());
  }
}

void StagedFiles::commit(const std::function<void()>& check) {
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
      writeFileAtomic((staging / rel).string(), content);
      list += rel;
      list += '\n';
    }
    writeFileAtomic((staging / kListName).string(), list);  // the commit point
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }
  for (const auto& [rel, content] : files_) moveInto(staging / rel, fs::path(folder_) / rel);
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
