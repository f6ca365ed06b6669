#pragma once
// O8 (spec/algorithms.md): several files of one folder written as one. commit() writes every
// file into a staging folder inside FOLDER, flushed to disk, then writes the staging folder's
// list of files (the commit point, one atomic rename), then renames each file into place and
// removes those remove() names. A
// failure or a kill before the commit point leaves every old file as it was; a kill after it
// leaves the list, and the next commit into FOLDER (any command's) finishes the renames before
// it does anything else, so the folder ends with every new file. Commits into one folder are
// serialised by a lock; readers take none (each file they read is whole, and the seals of
// core/seal.hpp and the manifests' records find a folder caught between two commits).
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace twofacets {

class StagedFiles {
 public:
  explicit StagedFiles(std::string folder) : folder_(std::move(folder)) {}
  // A path relative to the folder ("epochs.csv", "S1/dae/epochs.csv"); its folders are created.
  void add(std::string relativePath, std::string content);
  // A file the commit removes, if it is there, once the new files are in place (a run replaced
  // by one that writes other files: `run --replace` from epochs.csv to steps.csv).
  void remove(std::string relativePath);
  // `check` runs under the folder's commit lock, after leftovers are finished and before
  // anything is written: a last chance to refuse (it throws) on what the folder holds now.
  void commit(const std::function<void()>& check = {});
  const std::string& folder() const { return folder_; }

 private:
  std::string folder_;
  std::vector<std::pair<std::string, std::string>> files_;
  std::vector<std::string> removals_;
};

// Files by path relative to a folder ("claims.tex", "fig/plot.gp"): what a command writes at once.
using Files = std::map<std::string, std::string>;
// Every file into FOLDER, or none: a StagedFiles commit (`check` as for commit()).
void writeFiles(const std::string& folder, const Files& files, const std::function<void()>& check = {});

// Files of one folder (paths with the same parent folder) written as one: a StagedFiles commit.
void writeFilesTogether(const std::vector<std::pair<std::string, std::string>>& pathsAndContents);

// Finishes or discards what an interrupted commit left in `folder`. The caller holds the
// folder's commit lock (commit() does this itself).
void finishInterruptedCommits(const std::string& folder);
// The same, taking the lock itself: a command that checks what a folder holds before it computes
// (`run` refuses a folder with results) finishes a commit a kill left there first, so that it
// sees the folder as the commit made it. Nothing happens when the folder does not exist.
void finishInterruptedWrites(const std::string& folder);
// For readers and `verify`: refuses a folder in which a commit passed its commit point and did
// not finish its renames (its files may be part old, part new): InputError naming the staging
// folder, or ResourceError while the writer is still at it (its commit lock is held).
void requireNoInterruptedCommit(const std::string& folder);

// The name of the lock commit() takes (core/folder_lock.hpp): FOLDER/.twofacets-commit.lock.
inline constexpr const char* kCommitLock = "commit";

}  // namespace twofacets
