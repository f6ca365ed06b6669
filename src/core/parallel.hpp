#pragma once
// Independent tasks over a few threads: the seeds of a run (run/sweep.cpp) and the claims'
// tests (claims/parallel.hpp). Each task writes only its own result slot, so results never
// depend on the thread count. An exception must never escape a std::thread (that calls
// std::terminate) nor leave one joinable when the pool is destroyed (the same): both reach the
// caller here as ordinary exceptions.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "core/error.hpp"

namespace twofacets {

// How a worker thread is created. The tests pass one that fails, to play a machine that cannot
// create more threads (RLIMIT_NPROC, which would do it for real, does not bind root).
using StartThread = std::function<std::thread(std::function<void()>)>;

// Runs task(i) for every i in [0, n) on min(threads, n) threads, the caller's among them
// (at least one). When a task throws, no higher index starts, the tasks running finish, and the
// exception of the lowest failing index is rethrown: every lower index is handed out before it
// and still runs, so which error is reported does not depend on the threads either. When a
// thread cannot be created, those already started finish their current task and are joined,
// then ResourceError "cannot start N threads: why" is thrown.
inline void forEachIndex(std::size_t n, int threads, const std::function<void(std::size_t)>& task,
                         const StartThread& start = {}) {
  const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), n);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> stopAt{n};  // no index at or above it starts
  auto lowerStop = [&](std::size_t to) {
    for (std::size_t at = stopAt.load(); to < at && !stopAt.compare_exchange_weak(at, to);) {
    }
  };
  std::mutex failureLock;
  std::size_t failedIndex = n;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < stopAt.load();) {
      try {
        task(i);
      } catch (...) {
        lowerStop(i);
        const std::lock_guard lock(failureLock);
        if (i < failedIndex) {
          failedIndex = i;
          failure = std::current_exception();
        }
      }
    }
  };
  std::vector<std::thread> pool;
  auto stopAndJoin = [&] {
    lowerStop(0);
    for (auto& th : pool) th.join();
  };
  try {
    pool.reserve(count > 0 ? count - 1 : 0);
    for (std::size_t k = 1; k < count; ++k) pool.push_back(start ? start(worker) : std::thread(worker));
  } catch (const std::system_error& e) {
    stopAndJoin();
    throw ResourceError("cannot start " + std::to_string(count) + " threads: " + e.what());
  } catch (...) {
    stopAndJoin();
    throw;
  }
  worker();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace twofacets
