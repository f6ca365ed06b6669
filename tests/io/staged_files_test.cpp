// O8 (spec/algorithms.md): several files written together, and folder locks.
#include "io/staged_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/folder_lock.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> names(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(fs::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(StagedFiles, O8_CommitWritesEveryFileAndLeavesNoStaging) {
  test::TempDir d;
  StagedFiles s(d.path());
  s.add("a.csv", "A");
  s.add("x/y/b.csv", "B");
  s.commit();
  EXPECT_EQ(test::readFile(d.path() + "/a.csv"), "A");
  EXPECT_EQ(test::readFile(d.path() + "/x/y/b.csv"), "B");
  EXPECT_EQ(names(d.path()), (std::vector<std::string>{".twofacets-commit.lock", "a.csv", "x", "x/y", "x/y/b.csv"}));
}

TEST(StagedFiles, O8_ACheckThatRefusesLeavesTheOldFiles) {
  test::TempDir d;
  d.write("a.csv", "old");
  StagedFiles s(d.path());
  s.add("a.csv", "new");
  s.add("b.csv", "new");
  EXPECT_THROW(s.commit([] { throw InputError("refused"); }), InputError);
  EXPECT_EQ(test::readFile(d.path() + "/a.csv"), "old");
  EXPECT_FALSE(fs::exists(d.path() + "/b.csv"));
}

// What a kill leaves, before and after the commit point, made by hand as commit() makes it.
TEST(StagedFiles, O8_AnInterruptedCommitIsFinishedAfterItsCommitPointAndDiscardedBefore) {
  test::TempDir d;
  d.write("a.csv", "old a");
  d.write("b.csv", "old b");
  // After the commit point: the list exists, a.csv was already moved, b.csv not yet.
  fs::create_directories(d.path() + "/.twofacets-staging.1.1");
  d.write(".twofacets-staging.1.1/b.csv", "new b");
  d.write(".twofacets-staging.1.1/.commit-list", "a.csv\nb.csv\n");
  d.write("a.csv", "new a");
  // Before the commit point: no list.
  fs::create_directories(d.path() + "/.twofacets-staging.2.2");
  d.write(".twofacets-staging.2.2/a.csv", "never");
  finishInterruptedCommits(d.path());
  EXPECT_EQ(test::readFile(d.path() + "/a.csv"), "new a");
  EXPECT_EQ(test::readFile(d.path() + "/b.csv"), "new b");
  EXPECT_EQ(names(d.path()), (std::vector<std::string>{"a.csv", "b.csv"}));
  // The next commit does the same by itself.
  fs::create_directories(d.path() + "/.twofacets-staging.3.3");
  d.write(".twofacets-staging.3.3/c.csv", "new c");
  d.write(".twofacets-staging.3.3/.commit-list", "c.csv\n");
  StagedFiles s(d.path());
  s.add("d.csv", "d");
  s.commit();
  EXPECT_EQ(test::readFile(d.path() + "/c.csv"), "new c");
}

// Issue 23: a commit removes what it replaces (run --replace from epochs.csv to steps.csv), also
// when a kill left the removal to the next commit.
TEST(StagedFiles, O8_ACommitRemovesTheFilesItReplacesAfterItsCommitPointOnly) {
  test::TempDir d;
  d.write("epochs.csv", "old");
  StagedFiles s(d.path());
  s.add("steps.csv", "new");
  s.remove("epochs.csv");
  s.remove("never-there.csv");
  s.commit();
  EXPECT_EQ(names(d.path()), (std::vector<std::string>{".twofacets-commit.lock", "steps.csv"}));

  d.write("epochs.csv", "old");
  fs::create_directories(d.path() + "/.twofacets-staging.1.1");
  d.write(".twofacets-staging.1.1/.commit-removals", "epochs.csv\n");
  finishInterruptedCommits(d.path());  // no list: before the commit point, nothing is removed
  EXPECT_TRUE(fs::exists(d.path() + "/epochs.csv"));
  fs::create_directories(d.path() + "/.twofacets-staging.2.2");
  d.write(".twofacets-staging.2.2/.commit-removals", "epochs.csv\n");
  d.write(".twofacets-staging.2.2/.commit-list", "steps.csv\n");
  finishInterruptedCommits(d.path());
  EXPECT_FALSE(fs::exists(d.path() + "/epochs.csv"));

  StagedFiles both(d.path());
  both.add("a.csv", "a");
  both.remove("a.csv");
  EXPECT_THROW(both.commit(), std::logic_error);
}

// A reader (and verify) refuses a folder in which a commit passed its commit point and did not
// finish; a staging folder before its commit point leaves the old files standing.
TEST(StagedFiles, O8_AFolderWithAnInterruptedCommitIsRefusedByReaders) {
  test::TempDir d;
  d.write("a.csv", "old");
  EXPECT_NO_THROW(requireNoInterruptedCommit(d.path()));
  fs::create_directories(d.path() + "/.twofacets-staging.1.1");
  d.write(".twofacets-staging.1.1/a.csv", "new");
  EXPECT_NO_THROW(requireNoInterruptedCommit(d.path()));
  d.write(".twofacets-staging.1.1/.commit-list", "a.csv\n");
  const std::string msg = test::inputErrorOf([&] { requireNoInterruptedCommit(d.path()); });
  EXPECT_TRUE(test::oneLine(msg)) << msg;
  EXPECT_NE(msg.find("interrupted after its commit point"), std::string::npos) << msg;
  {
    // While a writer holds the commit lock, the folder is busy, not damaged.
    const FolderLock writer = FolderLock::wait(d.path(), kCommitLock, FolderLock::Mode::exclusive);
    EXPECT_THROW(requireNoInterruptedCommit(d.path()), ResourceError);
  }
  finishInterruptedWrites(d.path());
  EXPECT_NO_THROW(requireNoInterruptedCommit(d.path()));
  EXPECT_EQ(test::readFile(d.path() + "/a.csv"), "new");
  EXPECT_NO_THROW(finishInterruptedWrites(d.path() + "/missing"));
}

TEST(StagedFiles, O8_PathsOutsideTheFolderAreRefused) {
  test::TempDir d;
  StagedFiles s(d.path());
  EXPECT_THROW(s.add("../x", "x"), std::logic_error);
  EXPECT_THROW(s.add("/etc/x", "x"), std::logic_error);
  EXPECT_THROW(s.add(".twofacets-staging.1/x", "x"), std::logic_error);
}

TEST(FolderLock, O8_ExclusiveExcludesEveryOtherAndSharedSharesWithShared) {
  test::TempDir d;
  {
    const FolderLock a = FolderLock::take(d.path(), "t", FolderLock::Mode::shared, "busy");
    const FolderLock b = FolderLock::take(d.path(), "t", FolderLock::Mode::shared, "busy");
    try {
      (void)FolderLock::take(d.path(), "t", FolderLock::Mode::exclusive, "the folder is busy");
      ADD_FAILURE() << "an exclusive lock was taken beside shared ones";
    } catch (const ResourceError& e) {
      EXPECT_NE(std::string(e.what()).find("the folder is busy (" + d.path() + "/.twofacets-t.lock is held)"),
                std::string::npos)
          << e.what();
    }
  }
  // Released with its holders: now it can be taken alone, and then nothing else can.
  const FolderLock x = FolderLock::take(d.path(), "t", FolderLock::Mode::exclusive, "busy");
  EXPECT_THROW((void)FolderLock::take(d.path(), "t", FolderLock::Mode::shared, "busy"), ResourceError);
  // Another name is another lock.
  EXPECT_NO_THROW((void)FolderLock::take(d.path(), "u", FolderLock::Mode::exclusive, "busy"));
}

TEST(Files, BoundedReadsRefuseWhatIsNotARegularFileOrTooLarge) {
  test::TempDir d;
  const std::string f = d.write("f", "0123456789");
  EXPECT_EQ(readFileText(f, 10), "0123456789");
  EXPECT_NE(test::inputErrorOf([&] { (void)readFileText(f, 9); }).find("10 bytes, more than the 9 allowed"), std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { (void)readFileText("/dev/zero"); }).find("not a regular file"), std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { (void)readFileText(d.path()); }).find("is a folder"), std::string::npos);
  EXPECT_FALSE(readFileIfPresent(d.path() + "/missing").has_value());
  EXPECT_NE(test::inputErrorOf([&] { (void)readFileText(d.path() + "/missing"); }).find("cannot open file"),
            std::string::npos);
}

}  // namespace
}  // namespace twofacets
