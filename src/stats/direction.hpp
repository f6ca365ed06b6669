#pragma once
// The side of a one-sided test: H1 says the first sample (or the sample against a reference
// value) is greater, or less.
#include <string_view>

namespace twofacets::stats {

enum class Direction { greater, less };

inline constexpr std::string_view directionName(Direction d) noexcept {
  return d == Direction::greater ? "greater" : "less";
}

// +1 for greater, -1 for less: multiplies an effect so that "in the claimed direction" is "> 0".
inline constexpr double directionSign(Direction d) noexcept {
  return d == Direction::greater ? 1.0 : -1.0;
}

}  // namespace twofacets::stats
