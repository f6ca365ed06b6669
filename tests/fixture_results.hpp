#pragma once
// Hand-written results fixtures (plain epochs.csv bodies under a data folder) turned into a
// results folder as `run` writes one: each epochs.csv sealed (spec/algorithms.md O5) and a
// manifest.json beside it recording it (O6, O7). The fixtures' rows stay readable by hand in
// the repository; the suite only ever reads the sealed copies.
#include <algorithm>
#include <charconv>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "run/manifest_document.hpp"

namespace twofacets::test {

// DIR/epochs.csv (sealed) and DIR/manifest.json recording it with `seeds` and `epochs`, for a
// body of any content: the readers' checks behind the seal are reached with a valid seal.
inline void writeSealedEpochs(const std::string& dir, const std::string& scenario, const std::string& agent,
                              const std::string& body, SeedRange seeds, int epochs) {
  namespace fs = std::filesystem;
  const std::string params = sha256Hex("fixture " + dir);
  const std::string sealed = sealCsv(body, params);
  fs::create_directories(dir);
  nlohmann::ordered_json m = {
      {"tool", "twofacets test fixture"}, {"scenario", scenario}, {"agent", agent}, {"params_sha256", params}};
  m["outputs"] = {{"epochs.csv", epochsOutputRecord(sealed, dir + "/epochs.csv", seeds, epochs)}};
  writeFileAtomic(dir + "/epochs.csv", sealed);
  writeFileAtomic(dir + "/manifest.json", sealJson(m));
}

// Copies every DATA/<scenario>/<agent>/epochs.csv into OUT/<scenario>/<agent>/, sealed, with a
// manifest. The fixture's seeds must be a contiguous range (its first and last rows' seeds).
inline void sealFixtureResults(const std::string& data, const std::string& out) {
  namespace fs = std::filesystem;
  for (const auto& sc : fs::directory_iterator(data)) {
    if (!sc.is_directory()) continue;
    for (const auto& ag : fs::directory_iterator(sc.path())) {
      const fs::path plain = ag.path() / "epochs.csv";
      if (!fs::is_regular_file(plain)) continue;
      const std::string body = readFileText(plain.string());
      std::uint64_t first = UINT64_MAX, last = 0;
      int epochs = 0;
      for (std::size_t pos = body.find('\n') + 1; pos < body.size();) {
        const auto end = body.find('\n', pos);
        const std::string_view line(body.data() + pos, end - pos);
        std::size_t c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1), c4 = line.find(',', c3 + 1);
        std::uint64_t seed = 0;
        int epoch = 0;
        std::from_chars(line.data() + c2 + 1, line.data() + c3, seed);
        std::from_chars(line.data() + c3 + 1, line.data() + c4, epoch);
        first = std::min(first, seed);
        last = std::max(last, seed);
        epochs = std::max(epochs, epoch);
        pos = end + 1;
      }
      writeSealedEpochs((fs::path(out) / sc.path().filename() / ag.path().filename()).string(),
                        sc.path().filename().string(), ag.path().filename().string(), body, {first, last}, epochs);
    }
  }
}

}  // namespace twofacets::test
