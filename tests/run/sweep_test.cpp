// P4 (src/run/sweep.hpp): seed ranges and many seeds over threads.
#include "run/sweep.hpp"

#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <latch>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "config/spec.hpp"
#include "core/parallel.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

using test::inputErrorOf;

SeedRange parse(const std::string& s) { return parseSeedRange(s, "--seeds"); }
std::string parseError(const std::string& s) {
  return inputErrorOf([&] { (void)parse(s); });
}

bool same(const std::vector<SeedResult>& a, const std::vector<SeedResult>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].seed != b[i].seed || a[i].epochs.size() != b[i].epochs.size()) return false;
    for (std::size_t j = 0; j < a[i].epochs.size(); ++j) {
      const EpochRecord &x = a[i].epochs[j], &y = b[i].epochs[j];
      if (x.epoch != y.epoch || x.phase != y.phase || x.steps != y.steps || x.reachedGoal != y.reachedGoal ||
          x.estimationError != y.estimationError || x.detections != y.detections ||
          x.temperature != y.temperature || x.learningRate != y.learningRate)
        return false;
    }
  }
  return true;
}

TEST(Sweep, P4_SeedRangeAccepted) {
  const SeedRange r = parse("0-4");
  EXPECT_EQ(r.first, 0u);
  EXPECT_EQ(r.last, 4u);
  EXPECT_EQ(r.count(), 5u);
  const SeedRange one = parse("7");
  EXPECT_EQ(one.first, 7u);
  EXPECT_EQ(one.last, 7u);
  EXPECT_EQ(one.count(), 1u);
  EXPECT_EQ(parse("3-3").count(), 1u);
  EXPECT_EQ(parse("0-9999999").count(), kMaxSeeds);  // exactly the most seeds allowed
  EXPECT_EQ(parse("18446744073709551615").count(), 1u);
}

TEST(Sweep, P4_SeedRangeRejected) {
  EXPECT_EQ(parseError("4-0"), "--seeds 4-0: the first seed is greater than the last");
  EXPECT_EQ(parseError("-1-3"), "--seeds -1-3: expected A-B with whole numbers A <= B");
  EXPECT_EQ(parseError("a-b"), "--seeds a-b: expected A-B with whole numbers A <= B");
  EXPECT_EQ(parseError(""), "--seeds : expected A-B with whole numbers A <= B");
  EXPECT_EQ(parseError("1-2-3"), "--seeds 1-2-3: expected A-B with whole numbers A <= B");
  EXPECT_EQ(parseError("abc"), "--seeds abc: expected A-B with whole numbers A <= B");
  EXPECT_EQ(parseError("1-"), "--seeds 1-: expected A-B with whole numbers A <= B");
  EXPECT_EQ(parseError("-3"), "--seeds -3: expected A-B with whole numbers A <= B");
  EXPECT_EQ(parseError("+1-3"), "--seeds +1-3: expected A-B with whole numbers A <= B");
  EXPECT_EQ(parseError("1 -3"), "--seeds 1 -3: expected A-B with whole numbers A <= B");
  EXPECT_EQ(parseError("99999999999999999999"),
            "--seeds 99999999999999999999: expected A-B with whole numbers A <= B");
  EXPECT_EQ(parseError("0-10000000"), "--seeds 0-10000000: more than 10000000 seeds");
  EXPECT_EQ(parseError("0-18446744073709551615"), "--seeds 0-18446744073709551615: more than 10000000 seeds");
  EXPECT_THAT(inputErrorOf([] { (void)parseSeedRange("x", "--flag"); }), ::testing::StartsWith("--flag x: "));
}

struct Fixture {
  RunConfig config = resolveRun(test::specDir(), "S1", "rbdae", {"epoch.count=100"});
  Scenario scenario = buildScenario(config.scenario);
  std::vector<SeedResult> run(SeedRange seeds, int threads, const ProgressFn& progress = {}) const {
    return runSeeds(scenario, config.agent, config.rootSeed, seeds, threads, progress);
  }
};

TEST(Sweep, P4_OneAndTwoThreadsGiveIdenticalResults) {
  const Fixture f;
  const auto one = f.run({0, 5}, 1);
  const auto two = f.run({0, 5}, 2);
  const auto many = f.run({0, 5}, 8);  // more threads than seeds
  ASSERT_EQ(one.size(), 6u);
  EXPECT_TRUE(same(one, two));
  EXPECT_TRUE(same(one, many));
  EXPECT_TRUE(same(one, f.run({0, 5}, 0)));  // 0 and negative mean one thread here
}

TEST(Sweep, P4_ResultsInSeedOrderFromTheirOwnStreams) {
  const Fixture f;
  const auto r = f.run({3, 6}, 2);
  ASSERT_EQ(r.size(), 4u);
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_EQ(r[i].seed, 3 + i);
    const auto alone = runSeed(f.scenario, f.config.agent, makeStream(f.config.rootSeed, "S1", "rbdae", r[i].seed));
    EXPECT_TRUE(same({r[i]}, {SeedResult{r[i].seed, alone}})) << "seed " << r[i].seed;
  }
  // A seed's result does not depend on the range it is run in.
  const auto sub = f.run({5, 5}, 1);
  EXPECT_TRUE(same(sub, {r[2]}));
}

TEST(Sweep, P4_ProgressCountsEverySeed) {
  const Fixture f;
  std::vector<std::uint64_t> seen;
  f.run({0, 4}, 2, [&](std::uint64_t done, std::uint64_t total) {
    EXPECT_EQ(total, 5u);
    seen.push_back(done);
  });
  std::sort(seen.begin(), seen.end());  // two threads may report in either order
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
}

// Issue 17: an exception escaping a std::thread called std::terminate (exit 134). Here the
// progress report of a seed run by the other thread throws; the caller's own reports are slowed
// so that the other thread certainly runs some of the 200 seeds.
TEST(Sweep, P4_AnExceptionInAWorkerThreadReachesTheCaller) {
  RunConfig config = resolveRun(test::specDir(), "S1", "q_tmin2", {"epoch.count=2", "maze.change_epoch=2"});
  const Scenario scenario = buildScenario(config.scenario);
  const auto caller = std::this_thread::get_id();
  const ProgressFn progress = [&](std::uint64_t, std::uint64_t) {
    if (std::this_thread::get_id() != caller) throw std::runtime_error("from a worker thread");
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  };
  try {
    (void)runSeeds(scenario, config.agent, config.rootSeed, {0, 199}, 2, progress);
    ADD_FAILURE() << "nothing was thrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "from a worker thread");
  }
}

// Two tasks that each wait for the other run on two threads: index 1 is the other thread's.
TEST(Sweep, P4_PoolRethrowsAWorkerThreadsException) {
  std::latch bothStarted(2);
  const auto caller = std::this_thread::get_id();
  std::atomic<int> finished{0};
  try {
    forEachIndex(2, 2, [&](std::size_t) {
      bothStarted.arrive_and_wait();
      ++finished;
      if (std::this_thread::get_id() != caller) throw std::logic_error("worker");
    });
    ADD_FAILURE() << "nothing was thrown";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "worker");
  }
  EXPECT_EQ(finished.load(), 2);  // the caller's task finished too before the rethrow
}

// The lowest failing index's exception, whatever the threads; no index above it starts.
TEST(Sweep, P4_PoolStopsAtTheLowestFailingIndex) {
  for (int threads : {1, 2, 4}) {
    std::vector<std::atomic<bool>> ran(1000);
    try {
      forEachIndex(ran.size(), threads, [&](std::size_t i) {
        ran[i] = true;
        if (i == 10 || i == 500) throw std::runtime_error("task " + std::to_string(i));
      });
      ADD_FAILURE() << "nothing was thrown";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 10") << threads << " threads";
    }
    for (std::size_t i = 0; i <= 10; ++i) EXPECT_TRUE(ran[i]) << i;
    const auto count = std::count_if(ran.begin(), ran.end(), [](const auto& r) { return r.load(); });
    if (threads == 1) {
      EXPECT_EQ(count, 11);
    }
    EXPECT_LT(count, 1000);
  }
}

// Issue 17: `--threads 100000` aborted: the threads already started were destroyed joinable
// (std::terminate). Thread creation fails here at the third thread (as RLIMIT_NPROC or the
// address space would make it; tests/cli_test.sh does it for real with ulimit -v).
TEST(Sweep, P4_ThreadsThatCannotStartAreAResourceErrorAfterTheOthersJoin) {
  std::atomic<int> started{0};
  std::atomic<std::size_t> tasks{0};
  const StartThread failAtThird = [&](std::function<void()> worker) {
    if (++started == 3) throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again));
    return std::thread(std::move(worker));
  };
  try {
    forEachIndex(
        100, 6, [&](std::size_t) { ++tasks; std::this_thread::sleep_for(std::chrono::milliseconds(1)); },
        failAtThird);
    ADD_FAILURE() << "nothing was thrown";
  } catch (const ResourceError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith("cannot start 6 threads: "));
  }
  EXPECT_EQ(started.load(), 3);
  EXPECT_LT(tasks.load(), 100u);  // the two started threads stopped early
}

}  // namespace
}  // namespace twofacets
