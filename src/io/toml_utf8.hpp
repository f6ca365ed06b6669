#pragma once
// TOML documents are UTF-8 (TOML 1.0, "Spec"). toml11 3.7.1 checks this itself, but when a
// literal string ('...') holds an invalid sequence it rewinds a location over the wrong buffer
// (parser.hpp, parse_literal_string: inner_loc.reset(first)) and reads out of bounds, a heap
// overflow under AddressSanitizer. Found by fuzz/ (fuzz_claims). This scan runs before toml11
// and refuses the document at the first byte that does not start a well-formed sequence.
#include <cstddef>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace twofacets {

// The length of the well-formed UTF-8 sequence (RFC 3629: no overlong forms, no surrogates,
// nothing above U+10FFFF) that starts at text[i], or 0 if none does.
inline std::size_t utf8SequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t len = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) len = 2;
  else if (b0 == 0xE0) len = 3, lo = 0xA0;
  else if (b0 == 0xED) len = 3, hi = 0x9F;
  else if (b0 >= 0xE1 && b0 <= 0xEF) len = 3;
  else if (b0 == 0xF0) len = 4, lo = 0x90;
  else if (b0 == 0xF4) len = 4, hi = 0x8F;
  else if (b0 >= 0xF1 && b0 <= 0xF3) len = 4;
  else return 0;
  if (i + len > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < len; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return len;
}

// Throws InputError "file:line:col: ..." at the first byte that is not valid UTF-8; the column
// counts characters, as toml11's do.
inline void checkTomlUtf8(std::string_view text, const std::string& file) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t len = utf8SequenceLength(text, i);
    if (len == 0)
      throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(col) +
                       ": not UTF-8 (a TOML document must be UTF-8 text)");
    if (text[i] == '\n') ++line, col = 0;
    ++col;
    i += len;
  }
}

}  // namespace twofacets
