#pragma once
// Independent tasks over a few threads. Each task writes only its own result slot and uses its
// own random stream, so results never depend on the thread count or the finishing order.
#include <cstddef>
#include <functional>

namespace twofacets::claims {

// Runs task(i) for every i in [0, n) on `threads` threads (at least one, the caller's): the
// pool of core/parallel.hpp. A failing task stops the indices above it; the exception of the
// lowest failing index is rethrown after all threads have finished. A thread that cannot be
// created is a ResourceError.
void forEachIndex(std::size_t n, int threads, const std::function<void(std::size_t)>& task);

}  // namespace twofacets::claims
