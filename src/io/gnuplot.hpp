#pragma once
// Values written into the gnuplot scripts the report's figures read (report/*.gp).
#include <string>
#include <string_view>

namespace twofacets {

// A gnuplot string literal: single quotes take everything literally except '' for '.
inline std::string gnuplotString(std::string_view s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

}  // namespace twofacets
