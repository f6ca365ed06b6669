#pragma once
// toml11 parses arrays and inline tables by recursion and builds dotted keys in time that grows
// with the square of their length: 10 kB of '[' overflows the stack (a crash, not an error) and
// a header of 20,000 dotted parts takes a minute before it does. Found by fuzz/ (fuzz_agent).
// This scan runs before toml11 and refuses a document nested deeper than any spec file needs.
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace twofacets {

// Spec files nest 3 deep at most ([[claim]] windows = [[1, 80]]).
inline constexpr int kMaxTomlNesting = 64;

// Throws InputError "file:line:col: ..." at the first place where arrays, inline tables and
// the parts of dotted keys (a table header's and the key's) nest more than kMaxTomlNesting
// deep. It follows TOML's strings and comments, so brackets and dots inside them do not count;
// after the first place a document stops being TOML it may count wrongly, but toml11 stops
// reading there as well.
inline void checkTomlNesting(std::string_view text, const std::string& file) {
  struct Frame {
    char open;         // '[' array, '{' inline table, 'h' table header
    int keyDots = 0;   // dots of the key being read at this level
    bool key = false;  // reading a key (not a value) at this level
  };
  std::vector<Frame> frames;
  int headerDots = 0, topDots = 0;
  bool topKey = true;
  int line = 1, col = 0;
  auto depth = [&] {
    int d = static_cast<int>(frames.size()) + headerDots + topDots;
    for (const auto& f : frames) d += f.keyDots;
    return d;
  };
  auto inKey = [&]() -> bool& { return frames.empty() ? topKey : frames.back().key; };
  auto check = [&] {
    if (depth() > kMaxTomlNesting)
      throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(col) +
                       ": arrays, inline tables and dotted keys nested more than " +
                       std::to_string(kMaxTomlNesting) + " deep");
  };
  const std::size_t n = text.size();
  auto at = [&](std::size_t i) { return i < n ? text[i] : '\0'; };
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    ++col;
    if (c == '\n') {
      ++line;
      col = 0;
      if (!frames.empty() && frames.back().open == 'h') frames.clear();  // not TOML; toml11 stops here
      if (frames.empty()) {
        topDots = 0;
        topKey = true;
      }
      continue;
    }
    if (c == '#') {
      while (i + 1 < n && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const bool multi = at(i + 1) == c && at(i + 2) == c;
      const bool escapes = c == '"';
      i += multi ? 3 : 1;
      for (; i < n; ++i) {
        if (text[i] == '\n') {
          ++line;
          col = 0;
          if (!multi) break;  // not TOML
          continue;
        }
        ++col;
        if (escapes && text[i] == '\\') {
          ++i;
          if (at(i) == '\n')
            ++line, col = 0;
          else
            ++col;
          continue;
        }
        if (text[i] != c) continue;
        if (!multi) break;
        if (at(i + 1) == c && at(i + 2) == c) {
          i += 2;
          while (at(i + 1) == c) ++i;  // up to two quotes may end the content
          break;
        }
      }
      continue;
    }
    bool& key = inKey();
    if (c == '[' && frames.empty() && topKey && topDots == 0) {
      headerDots = 0;  // a table header: its parts count for every key under it
      frames.push_back({'h', 0, true});
      if (at(i + 1) == '[') ++i, ++col;
      check();
    } else if (c == ']' && !frames.empty() && frames.back().open == 'h') {
      headerDots = frames.back().keyDots;
      frames.pop_back();
      if (at(i + 1) == ']') ++i, ++col;
    } else if (c == '.' && key) {
      ++(frames.empty() ? topDots : frames.back().keyDots);
      check();
    } else if (c == '=' && key) {
      key = false;
    } else if ((c == '[' || c == '{') && !key) {
      frames.push_back({c, 0, c == '{'});
      check();
    } else if ((c == ']' || c == '}') && !frames.empty() && frames.back().open != 'h') {
      frames.pop_back();
    } else if (c == ',' && !frames.empty() && frames.back().open == '{') {
      frames.back().key = true;
      frames.back().keyDots = 0;
    }
  }
}

}  // namespace twofacets
