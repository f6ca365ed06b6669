#pragma once
// Numbers as the suite's files hold them.
#include <charconv>
#include <cmath>
#include <string>

namespace twofacets {

// Shortest text that reads back to the same double: outputs are byte-stable and exact.
inline std::string formatDouble(double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, p);
}

// The same, and "nan" for a value that is not finite (a mean of nothing, a ratio over zero).
inline std::string formatFinite(double v) { return std::isfinite(v) ? formatDouble(v) : std::string("nan"); }

}  // namespace twofacets
