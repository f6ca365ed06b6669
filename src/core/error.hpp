#pragma once
#include <stdexcept>
#include <string>

namespace twofacets {

namespace detail {
// A message as one line: a line break or other control byte that it quotes from the input (a
// key, a name, a flag's value) is shown escaped ("\n", "\r", "\t", "\x00"), so no input can
// split the message or cut it short.
inline std::string oneLineMessage(const std::string& s) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else {
      out += '\\';
      if (c == '\n') out += 'n';
      else if (c == '\r') out += 'r';
      else if (c == '\t') out += 't';
      else out += {'x', hex[u >> 4], hex[u & 15]};
    }
  }
  return out;
}
}  // namespace detail

// Bad input from a user: a file, a flag or a value. The message is one line that starts with
// where the problem is ("file:line:col: ..." or "--flag: ..."); the command line prints it and
// exits with status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(detail::oneLineMessage(what)) {}
  explicit InputError(const char* what) : InputError(std::string(what)) {}
};

// The input was fine but the machine could not do the work: a full disk, an I/O error, memory
// or threads that cannot be had. One line naming what failed; the command line exits with 1.
class ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace twofacets
