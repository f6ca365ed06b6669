// The partition of seeds into chunks, of chunks into shards, and the check a sweep applies
// to a chunk file before it trusts it (src/run/chunks.hpp).
#include "run/chunks.hpp"

#include "io/seal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>

#include "core/error.hpp"
#include "run/output.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

TEST(ChunkPartition, CutsTheRangeIntoFixedBlocksWithAShortLastOne) {
  const SeedRange seeds{0, 19};
  ASSERT_EQ(chunkCount(seeds, 3), 7u);
  EXPECT_EQ(chunkRange(seeds, 3, 0).first, 0u);
  EXPECT_EQ(chunkRange(seeds, 3, 0).last, 2u);
  EXPECT_EQ(chunkRange(seeds, 3, 5).first, 15u);
  EXPECT_EQ(chunkRange(seeds, 3, 6).first, 18u);
  EXPECT_EQ(chunkRange(seeds, 3, 6).last, 19u);
  EXPECT_EQ(chunkCount({0, 999}, 50), 20u);
  EXPECT_EQ(chunkCount({7, 7}, 50), 1u);
}

TEST(ChunkPartition, CoversEverySeedExactlyOnce) {
  for (const SeedRange seeds : {SeedRange{0, 0}, SeedRange{0, 19}, SeedRange{5, 104}, SeedRange{13, 13 + 49}})
    for (std::uint64_t size : {1u, 2u, 3u, 7u, 50u, 1000u}) {
      std::uint64_t next = seeds.first;
      for (std::uint64_t c = 0; c < chunkCount(seeds, size); ++c) {
        const SeedRange r = chunkRange(seeds, size, c);
        EXPECT_EQ(r.first, next);
        EXPECT_LE(r.last, seeds.last);
        EXPECT_LE(r.count(), size);
        next = r.last + 1;
      }
      EXPECT_EQ(next, seeds.last + 1) << seeds.first << "-" << seeds.last << " by " << size;
    }
}

TEST(ChunkPartition, DoesNotOverflowAtTheTopOfTheSeedSpace) {
  constexpr auto top = std::numeric_limits<std::uint64_t>::max();
  const SeedRange seeds{top - 9, top};
  ASSERT_EQ(chunkCount(seeds, 4), 3u);
  EXPECT_EQ(chunkRange(seeds, 4, 2).first, top - 1);
  EXPECT_EQ(chunkRange(seeds, 4, 2).last, top);
}

TEST(ChunkFileName, IsZeroPaddedSoThatNamesSortInSeedOrder) {
  EXPECT_EQ(chunkFileName({0, 49}), "0000000-0000049.csv");
  EXPECT_EQ(chunkFileName({950, 999}), "0000950-0000999.csv");
  EXPECT_LT(chunkFileName({50, 99}), chunkFileName({100, 149}));
  const auto r = parseChunkFileName(chunkFileName({950, 999}));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->first, 950u);
  EXPECT_EQ(r->last, 999u);
  for (const char* bad : {"notes.txt", "0-1", "0-1.csv.tmp.123", "1-0.csv", "a-1.csv", "-1-2.csv", ".csv", "12.csv"})
    EXPECT_FALSE(parseChunkFileName(bad).has_value()) << bad;
}

TEST(Shard, ParsesIOverN) {
  const Shard s = parseShard("2/5", "--shard");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  for (const char* bad : {"5/5", "1/0", "x/2", "1", "-1/2", "1/2/3", "", "/2", "1/"})
    EXPECT_THROW(parseShard(bad, "--shard"), InputError) << bad;
}

TEST(Shard, ShardsPartitionTheChunksOfAllPairs) {
  const SeedRange seeds{0, 19};
  const auto all = shardJobs(2, seeds, 3, Shard{0, 1});
  ASSERT_EQ(all.size(), 14u);
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].global, i);
  EXPECT_EQ(all[7].pair, 1u);  // pairs in plan order, then chunks
  EXPECT_EQ(all[7].seeds.first, 0u);
  for (std::uint64_t n : {1u, 2u, 3u, 5u, 14u, 20u}) {
    std::multiset<std::uint64_t> seen;
    for (std::uint64_t i = 0; i < n; ++i)
      for (const auto& job : shardJobs(2, seeds, 3, Shard{i, n})) {
        EXPECT_EQ(job.global % n, i);
        seen.insert(job.global);
      }
    EXPECT_EQ(seen.size(), 14u) << n << " shards";
    EXPECT_EQ(std::set<std::uint64_t>(seen.begin(), seen.end()).size(), 14u) << n << " shards";
  }
}

TEST(EpochRow, ReadsTheFieldsTheChecksNeed) {
  const auto r = parseEpochRow("S1,dae,12,3,M1,15,1,0.5,0,0.05,1");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->scenario, "S1");
  EXPECT_EQ(r->agent, "dae");
  EXPECT_EQ(r->seed, 12u);
  EXPECT_EQ(r->epoch, 3);
  EXPECT_FALSE(parseEpochRow("S1,dae,12,3,M1,15,1,0.5,0,0.05").has_value());
  EXPECT_FALSE(parseEpochRow("S1,dae,12,3,M1,15,1,0.5,0,0.05,1,9").has_value());
  EXPECT_FALSE(parseEpochRow("S1,dae,x,3,M1,15,1,0.5,0,0.05,1").has_value());
  EXPECT_FALSE(parseEpochRow("S1,dae,-1,3,M1,15,1,0.5,0,0.05,1").has_value());
  EXPECT_FALSE(parseEpochRow("").has_value());
}

const std::string kParams(64, 'e');

// The rows of a chunk of `seeds` with `epochs` epochs each, in the format epochsCsv writes.
std::string chunkBody(SeedRange seeds, int epochs, const std::string& agent = "dae") {
  std::string t = std::string(kEpochsHeader) + "\n";
  for (std::uint64_t s = seeds.first; s <= seeds.last; ++s)
    for (int e = 1; e <= epochs; ++e)
      t += "S1," + agent + "," + std::to_string(s) + "," + std::to_string(e) + ",M1,15,1,0.5,0,0.05,1\n";
  return t;
}
// The chunk file as a sweep writes it: the rows sealed with the pair's parameters (O5).
std::string chunkText(SeedRange seeds, int epochs, const std::string& agent = "dae") {
  return sealCsv(chunkBody(seeds, epochs, agent), kParams);
}

// Every check behind the seal is reached with a valid seal on rows that are wrong.
TEST(ChunkProblem, AcceptsExactlyTheChunkItShouldBe) {
  const ChunkSpec spec{"S1", "dae", {3, 5}, 4, kParams};
  EXPECT_EQ(chunkProblem(chunkText({3, 5}, 4), spec), "");
  EXPECT_NE(chunkProblem(chunkText({3, 4}, 4), spec), "");  // a seed short
  EXPECT_NE(chunkProblem(chunkText({3, 6}, 4), spec), "");  // a seed too many
  EXPECT_NE(chunkProblem(chunkText({4, 6}, 4), spec), "");  // other seeds
  EXPECT_NE(chunkProblem(chunkText({3, 5}, 3), spec), "");  // a short run
  EXPECT_NE(chunkProblem(chunkText({3, 5}, 5), spec), "");
  EXPECT_NE(chunkProblem(chunkText({3, 5}, 4, "rbe"), spec), "");
  EXPECT_NE(chunkProblem("", spec), "");
  EXPECT_NE(chunkProblem(sealCsv(std::string(kEpochsHeader) + "\n", kParams), spec), "");
  std::string header = chunkBody({3, 5}, 4);
  header[0] = 'S';
  EXPECT_NE(chunkProblem(sealCsv(header, kParams), spec), "");
  // Two rows swapped: the same rows, out of order.
  std::string swapped = chunkBody({3, 5}, 4);
  const auto a = swapped.find("S1,dae,3,2,");
  const auto b = swapped.find("S1,dae,3,3,");
  const std::string rowA = swapped.substr(a, b - a);
  swapped.erase(a, rowA.size());
  swapped.insert(swapped.find("S1,dae,3,4,"), rowA);
  EXPECT_NE(chunkProblem(sealCsv(swapped, kParams), spec), "");
}

// The seal: what the rows cannot show (an edit, a cut, another run's parameters).
TEST(ChunkProblem, RefusesABrokenSealOrOtherParameters) {
  const ChunkSpec spec{"S1", "dae", {3, 5}, 4, kParams};
  std::string cut = chunkText({3, 5}, 4);
  cut.pop_back();
  EXPECT_NE(chunkProblem(cut, spec).find("cut short"), std::string::npos);
  EXPECT_NE(chunkProblem(chunkBody({3, 5}, 4), spec).find("no seal line"), std::string::npos);
  std::string edited = chunkText({3, 5}, 4);
  edited[edited.find(",15,")+1] = '9';
  EXPECT_NE(chunkProblem(edited, spec).find("does not match its seal"), std::string::npos);
  EXPECT_NE(chunkProblem(sealCsv(chunkBody({3, 5}, 4), std::string(64, 'f')), spec).find("made from other inputs"),
            std::string::npos);
  const std::string msg = test::inputErrorOf([&] { (void)checkedChunkBody(edited, spec, "c/0000003-0000005.csv"); });
  EXPECT_TRUE(test::startsWith(msg, "c/0000003-0000005.csv: ")) << msg;
  EXPECT_EQ(checkedChunkBody(chunkText({3, 5}, 4), spec, "c"), chunkBody({3, 5}, 4));
}

}  // namespace
}  // namespace twofacets
