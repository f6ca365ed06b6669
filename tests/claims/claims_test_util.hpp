#pragma once
// Helpers of the claims tests on top of tests/test_util.hpp: synthetic results paths and
// temporary files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "claims/claims_row.hpp"

#include "fixture_results.hpp"
#include "test_util.hpp"

namespace twofacets::claims::test {

using twofacets::test::dataPath;
using twofacets::test::inputErrorOf;

// "stem<k>ext", built by appending (GCC 12 gives a false -Wrestrict on "literal" + string).
inline std::string numbered(const char* stem, int k, const char* ext) {
  std::string s = stem;
  s += std::to_string(k);
  s += ext;
  return s;
}

// data/results as the suite writes results (sealed, with manifests), made once per process in
// a folder of its own (ctest runs the cases of one executable in several processes at once)
// and removed when the process ends.
inline const std::string& sealedResults() {
  struct Folder {
    std::string path;
    Folder() {
      path = (std::filesystem::path(::testing::TempDir()) /
              ("twofacets_claims_results_" + std::to_string(::getpid())))
                 .string();
      std::filesystem::remove_all(path);
      twofacets::test::sealFixtureResults(dataPath("claims/results"), path);
    }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder folder;
  return folder.path;
}

// The synthetic results file of one agent.
inline std::string resultsPath(const std::string& scenario, const std::string& agent) {
  std::string s = sealedResults();
  s += '/';
  s += scenario;
  s += '/';
  s += agent;
  s += "/epochs.csv";
  return s;
}

// A results folder TMP/NAME/S1/x holding `body` as epochs.csv, sealed, with its manifest
// (seeds and epochs as recorded there); returns the epochs.csv path.
inline std::string writeResults(const std::string& name, const std::string& body, SeedRange seeds = {0, 1},
                                int epochs = 2) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "twofacets_claims_test" / name / "S1" / "x";
  std::filesystem::remove_all(dir);
  twofacets::test::writeSealedEpochs(dir.string(), "S1", "x", body, seeds, epochs);
  return (dir / "epochs.csv").string();
}

// A file under the test's temporary folder with `content`; returns its path.
inline std::string writeTemp(const std::string& name, const std::string& content) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "twofacets_claims_test";
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
  return path;
}

}  // namespace twofacets::claims::test
