// One libFuzzer executable per target: TWOFACETS_FUZZ_TARGET names it (fuzz/CMakeLists.txt).
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz/targets.hpp"

namespace {

twofacets::fuzz::TargetFn target() {
  for (const auto& t : twofacets::fuzz::targets())
    if (t.name == std::string_view(TWOFACETS_FUZZ_TARGET)) return t.fn;
  std::fprintf(stderr, "no fuzz target named %s\n", TWOFACETS_FUZZ_TARGET);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const twofacets::fuzz::TargetFn fn = target();
  return fn(data, size);
}
