#pragma once
// O11 (spec/algorithms.md): shard i of N of a study. The points of a study are numbered in the
// order the study asks for them; shard i computes the points whose number is congruent to i mod N
// and stops where the rest would need results it does not have. The same command without
// --shard (the finishing pass) reuses every complete point, computes what is left and writes
// the study's tables, so the folder ends as an unsharded run leaves it.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "io/folder_lock.hpp"
#include "run/chunks.hpp"

namespace twofacets::study {

// Shared by every copy of one study's context (a study copies it for its confirmation seeds),
// so that the numbering runs on through them.
struct StudyShard {
  Shard shard;
  std::string command;           // the study's command name, for the closing line
  std::size_t next = 0;          // the number the next point gets
  std::size_t computed = 0, found = 0, left = 0;
  std::map<std::string, std::string> inputsOf;  // folder -> its inputs (dumped): the copies' sources
  std::optional<FolderLock> shardLock;  // OUT/.twofacets-study-shard-<i>-of-<N>.lock (lockStudyFolder(ctx, out))
};

// Thrown where a shard's part ends: at awaitEarlierPoints with points left to other shards, or
// when the study builds its tables' manifest (studyManifest, manifestHead). Not an error: the
// command exits 0 with what() on stderr.
// Not a std::exception, so that no handler of errors takes it for one.
struct ShardFinished {
  std::string summary;
};

}  // namespace twofacets::study
