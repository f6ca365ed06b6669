// O5a (spec/algorithms.md): on disk a sealed CSV is two files, the plain body and its seal line
// beside it; the file layer splits on write and joins on read, so readers see the sealed text.
#include "io/files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "io/seal.hpp"
#include "io/staged_files.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {
namespace fs = std::filesystem;

const std::string kInputs(64, 'a');
const std::string kBody = "x,y\n1,2\n3,4\n";

TEST(SealSidecar, O5a_AWriteKeepsTheBodyPlainAndTheSealBeside) {
  test::TempDir d;
  const std::string sealed = sealCsv(kBody, kInputs);
  writeFileAtomic(d.path() + "/t.csv", sealed);
  EXPECT_EQ(test::readFile(d.path() + "/t.csv"), kBody);
  EXPECT_EQ(test::readFile(d.path() + "/t.csv.seal"), sealed.substr(kBody.size()));
  EXPECT_EQ(readFileText(d.path() + "/t.csv"), sealed);
  EXPECT_EQ(sha256File(d.path() + "/t.csv"), sha256Hex(sealed));  // what manifests record is unchanged
  EXPECT_EQ(unsealCsv(readFileText(d.path() + "/t.csv"), "t.csv").body, kBody);
}

TEST(SealSidecar, O5a_AChangedByteOfEitherFileIsRefused) {
  test::TempDir d;
  writeFileAtomic(d.path() + "/t.csv", sealCsv(kBody, kInputs));
  d.write("t.csv", "x,y\n1,2\n3,5\n");
  EXPECT_NE(test::inputErrorOf([&] { unsealCsv(readFileText(d.path() + "/t.csv"), "t.csv"); }).find("does not match its seal"),
            std::string::npos);
  writeFileAtomic(d.path() + "/t.csv", sealCsv(kBody, kInputs));
  std::string seal = test::readFile(d.path() + "/t.csv.seal");
  seal[seal.find("lines=3")] = 'L';
  d.write("t.csv.seal", seal);
  EXPECT_NE(test::inputErrorOf([&] { unsealCsv(readFileText(d.path() + "/t.csv"), "t.csv"); }).find("malformed seal"),
            std::string::npos);
}

TEST(SealSidecar, O5a_AMissingSealFileOrABodyCutInsideALineIsRefused) {
  test::TempDir d;
  writeFileAtomic(d.path() + "/t.csv", sealCsv(kBody, kInputs));
  fs::remove(d.path() + "/t.csv.seal");
  EXPECT_NE(test::inputErrorOf([&] { unsealCsv(readFileText(d.path() + "/t.csv"), "t.csv"); }).find("no seal line"),
            std::string::npos);
  writeFileAtomic(d.path() + "/t.csv", sealCsv(kBody, kInputs));
  d.write("t.csv", "x,y\n1,2\n3,");
  EXPECT_NE(test::inputErrorOf([&] { unsealCsv(readFileText(d.path() + "/t.csv"), "t.csv"); }).find("cut short"),
            std::string::npos);
}

TEST(SealSidecar, O5a_APlainWriteRemovesAStaleSealAndOtherFilesHaveNone) {
  test::TempDir d;
  writeFileAtomic(d.path() + "/t.csv", sealCsv(kBody, kInputs));
  writeFileAtomic(d.path() + "/t.csv", kBody);
  EXPECT_FALSE(fs::exists(d.path() + "/t.csv.seal"));
  EXPECT_EQ(readFileText(d.path() + "/t.csv"), kBody);
  const std::string sealed = sealCsv(kBody, kInputs);
  writeFileAtomic(d.path() + "/t.dat", sealed);  // only CSV files keep the seal beside them
  EXPECT_EQ(test::readFile(d.path() + "/t.dat"), sealed);
  EXPECT_FALSE(fs::exists(d.path() + "/t.dat.seal"));
}

TEST(SealSidecar, O5a_ACommitWritesAndRemovesBothFiles) {
  test::TempDir d;
  const std::string sealed = sealCsv(kBody, kInputs);
  writeFiles(d.path(), {{"a/t.csv", sealed}});
  EXPECT_EQ(test::readFile(d.path() + "/a/t.csv"), kBody);
  EXPECT_EQ(readFileText(d.path() + "/a/t.csv"), sealed);
  StagedFiles replace(d.path());
  replace.add("a/u.csv", sealed);
  replace.remove("a/t.csv");
  replace.commit();
  EXPECT_FALSE(fs::exists(d.path() + "/a/t.csv"));
  EXPECT_FALSE(fs::exists(d.path() + "/a/t.csv.seal"));
  EXPECT_TRUE(fs::exists(d.path() + "/a/u.csv.seal"));
  writeFiles(d.path(), {{"a/u.csv", kBody}});  // the same table written unsealed: no stale seal
  EXPECT_FALSE(fs::exists(d.path() + "/a/u.csv.seal"));
}

}  // namespace
}  // namespace twofacets
