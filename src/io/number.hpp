#pragma once
#include <charconv>
#include <string>

namespace twofacets {

// Shortest text that reads back to the same double: outputs are byte-stable and exact.
inline std::string formatDouble(double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, p);
}

}  // namespace twofacets
