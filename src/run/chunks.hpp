#pragma once
// The partition of a sweep into chunk files and of the chunks into shards. Both are pure
// functions of the plan (its pairs and chunk_seeds) and the seed range, never of the thread
// count or of which process runs, so every process of a sweep agrees on which file holds
// which seed, and a chunk file that exists can be trusted or recomputed on its own.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "run/sweep.hpp"

namespace twofacets {

// Chunk c holds seeds [first + c * size, first + (c + 1) * size - 1], the last one clipped.
std::uint64_t chunkCount(SeedRange seeds, std::uint64_t size);
SeedRange chunkRange(SeedRange seeds, std::uint64_t size, std::uint64_t c);

// "0000000-0000049.csv": zero-padded to 7 digits (a range of kMaxSeeds seeds from 0) so
// that a listing sorts in seed order.
std::string chunkFileName(SeedRange chunk);
// The range a chunk file's name states; nullopt for a name that is not a chunk's.
std::optional<SeedRange> parseChunkFileName(std::string_view name);

// Shard i of N takes the chunks whose global index is congruent to i mod N.
struct Shard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
  bool takes(std::uint64_t globalIndex) const { return globalIndex % count == index; }
};
// "i/N" with 0 <= i < N. Throws InputError naming `flag`.
Shard parseShard(const std::string& text, const std::string& flag);

struct ChunkJob {
  std::size_t pair;         // index into the plan's pairs
  std::uint64_t global;     // index over all pairs' chunks: pairs in plan order, then chunks
  SeedRange seeds;
};
// The chunks `shard` runs, in global order.
std::vector<ChunkJob> shardJobs(std::size_t pairs, SeedRange seeds, std::uint64_t size, Shard shard);

// One row of epochs.csv, the fields a chunk's checks need.
struct EpochRow {
  std::string_view scenario;
  std::string_view agent;
  std::uint64_t seed = 0;
  int epoch = 0;
};
// nullopt unless the line has the header's 11 fields with a whole-number seed and epoch.
std::optional<EpochRow> parseEpochRow(std::string_view line);

// What one chunk file must hold: an intact seal (core/seal.hpp) made with these parameters
// (run/identity.hpp), then the header, every seed of `seeds` in order, each with epochs
// 1..epochs in order, every row of this scenario and agent.
struct ChunkSpec {
  std::string scenario;
  std::string agent;
  SeedRange seeds;
  int epochs = 0;
  std::string paramsSha256;
};
// Why `text` is not such a chunk, or "" if it is. A sweep recomputes a chunk that fails.
std::string chunkProblem(std::string_view text, const ChunkSpec& spec);
// The same checks; the chunk's header and rows (the seal removed), or an InputError naming
// `path` and the first problem. Merge reads chunks with it.
std::string_view checkedChunkBody(std::string_view text, const ChunkSpec& spec, const std::string& path);

}  // namespace twofacets
