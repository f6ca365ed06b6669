#pragma once
// The fuzz targets: one plain function per reader of outside data. Each libFuzzer executable
// (fuzz/fuzz_main.cpp) wraps one; tests/fuzz_replay_test.cpp runs every seed and every
// regression input (tests/data/fuzz/<target>/) through the same functions in the normal test run.
//
// The contract every target checks: the reader returns a valid object, or throws
// twofacets::InputError whose what() is one non-empty line. Any other exception, a message of
// several lines, an object that breaks the reader's documented promises, a crash, a sanitizer
// report or a hang is a finding; the first three go to contract::violation (fuzz/contract.hpp),
// which aborts so that libFuzzer records the input.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace twofacets::fuzz {

using TargetFn = int (*)(const std::uint8_t* data, std::size_t size);

// Text readers (fuzz/text_targets.cpp).
int fuzzMaze(const std::uint8_t* data, std::size_t size);   // parseMaze
int fuzzSeeds(const std::uint8_t* data, std::size_t size);  // parseSeedRange (--seeds)
int fuzzShard(const std::uint8_t* data, std::size_t size);  // parseShard (--shard)
int fuzzSet(const std::uint8_t* data, std::size_t size);    // --set: applySets, then the params

// TOML readers (fuzz/toml_targets.cpp); the input is written to a scratch file first.
int fuzzAgent(const std::uint8_t* data, std::size_t size);        // an agent preset
int fuzzScenario(const std::uint8_t* data, std::size_t size);     // a scenario
int fuzzPlan(const std::uint8_t* data, std::size_t size);         // loadPlan
int fuzzClaims(const std::uint8_t* data, std::size_t size);       // readClaimsFile
int fuzzSensitivity(const std::uint8_t* data, std::size_t size);  // loadSensitivityPlan
int fuzzRobustness(const std::uint8_t* data, std::size_t size);   // loadRobustnessPlan
int fuzzStochastic(const std::uint8_t* data, std::size_t size);   // loadStochasticPlan
int fuzzScale(const std::uint8_t* data, std::size_t size);        // loadScalePlan
int fuzzGame(const std::uint8_t* data, std::size_t size);         // game::loadGame
// The other studies' plans (fuzz/plan_targets.cpp).
int fuzzMechanism(const std::uint8_t* data, std::size_t size);  // loadMechanismPlan
int fuzzTextbook(const std::uint8_t* data, std::size_t size);   // textbook::loadTextbookPlan
int fuzzCross(const std::uint8_t* data, std::size_t size);      // loadCrossPlan, then crossClaims

// Readers of the files the suite writes and reads back (fuzz/csv_targets.cpp). All but
// fuzzSeal seal the input as its writer would, so the fuzzer gets past the hash.
int fuzzCsv(const std::uint8_t* data, std::size_t size);       // twofacets::parseCsv
int fuzzCsvTable(const std::uint8_t* data, std::size_t size);  // twofacets::readCsvTable
int fuzzEpochs(const std::uint8_t* data, std::size_t size);    // claims::readEpochTable (and its manifest)
int fuzzChunk(const std::uint8_t* data, std::size_t size);     // chunkProblem, checkedChunkBody
int fuzzManifest(const std::uint8_t* data, std::size_t size);  // readCheckedEpochs's manifest checks
int fuzzSeal(const std::uint8_t* data, std::size_t size);      // unsealCsv, unsealJson on raw bytes

struct Target {
  std::string_view name;  // fuzz/CMakeLists.txt's name: executable fuzz_<name>, corpus corpus/<name>
  TargetFn fn;
};
// Every target, in the order `make -f Makefile.paper fuzz` runs them.
const std::vector<Target>& targets();

}  // namespace twofacets::fuzz
