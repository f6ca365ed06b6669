#include "claims/parallel.hpp"

#include "core/parallel.hpp"

namespace twofacets::claims {

void forEachIndex(std::size_t n, int threads, const std::function<void(std::size_t)>& task) {
  twofacets::forEachIndex(n, threads, task);
}

}  // namespace twofacets::claims
