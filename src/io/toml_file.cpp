#include "io/toml_file.hpp"

#include <charconv>
#include <cstdint>
#include <new>
#include <sstream>

#include "io/toml_nesting.hpp"
#include "io/toml_utf8.hpp"
#include "core/error.hpp"
#include "io/files.hpp"

namespace twofacets {
namespace {

// The first line of a toml11 message, without its "[error]" tag.
std::string firstLine(const std::string& s) {
  auto line = s.substr(0, s.find('\n'));
  const auto p = line.find("] ");
  if (line.rfind("[error", 0) == 0 && p != std::string::npos) line = line.substr(p + 2);
  return line;
}

// The value's text as written in the file.
std::string tokenOf(const toml::value& v) {
  const auto loc = v.location();
  const std::string& line = loc.line_str();
  const std::size_t from = loc.column() - 1;
  return from < line.size() ? line.substr(from, loc.region()) : std::string();
}

// toml11 reads numbers with an istream and ignores its overflow: 99999999999999999999 becomes
// 9223372036854775807 and 1e309 becomes 1.797e308, silently. Each number is read again from its
// text here, and one that does not fit is refused where it was written.
void checkNumber(const toml::value& v, const std::string& file) {
  const std::string written = tokenOf(v);
  std::string text;
  for (char c : written)
    if (c != '_') text += c;
  if (!text.empty() && text.front() == '+') text.erase(0, 1);
  const char* first = text.data();
  const char* last = first + text.size();
  std::errc ec{};
  if (v.is_integer()) {
    int base = 10;
    if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'o' || text[1] == 'b')) {
      base = text[1] == 'x' ? 16 : text[1] == 'o' ? 8 : 2;
      first += 2;
    }
    std::int64_t n = 0;
    const auto r = std::from_chars(first, last, n, base);
    ec = r.ec == std::errc() && r.ptr != last ? std::errc::invalid_argument : r.ec;
    if (ec == std::errc::result_out_of_range)
      throw InputError(tomlWhere(v, file) + ": " + written +
                       " does not fit a whole number (from -9223372036854775808 to 9223372036854775807)");
    if (ec == std::errc() && n != v.as_integer())
      throw InputError(tomlWhere(v, file) + ": " + written + " was not read as written");
  } else {
    const std::string word = !text.empty() && text.front() == '-' ? text.substr(1) : text;
    if (word == "inf" || word == "nan") return;  // refused or allowed by the key's reader
    double d = 0;
    const auto r = std::from_chars(first, last, d);
    ec = r.ec == std::errc() && r.ptr != last ? std::errc::invalid_argument : r.ec;
    if (ec == std::errc::result_out_of_range)
      throw InputError(tomlWhere(v, file) + ": " + written +
                       (v.as_floating() == 0 ? " is too small for a double (it would be read as 0)"
                                             : " is too large for a double (at most 1.7976931348623157e308)"));
  }
  // Text that toml11 accepted but that cannot be read back here would be a bug in one of the two.
  if (ec != std::errc()) throw InputError(tomlWhere(v, file) + ": " + written + ": cannot read this number");
}

void checkNumbers(const toml::value& v, const std::string& file) {
  if (v.is_table()) {
    for (const auto& [key, item] : v.as_table()) checkNumbers(item, file);
  } else if (v.is_array()) {
    for (const auto& item : v.as_array()) checkNumbers(item, file);
  } else if (v.is_integer() || v.is_floating()) {
    checkNumber(v, file);
  }
}

}  // namespace

std::string tomlWhere(const toml::value& v, const std::string& file) {
  const auto loc = v.location();
  return file + ":" + std::to_string(loc.line()) + ":" + std::to_string(loc.column());
}

toml::value parseTomlFile(const std::string& path, const std::string& openError) {
  // Bounded: a path to /dev/zero, a FIFO or a stray large file is refused, not read without end.
  // Only a missing file gets the caller's message; the others say what the path is.
  const auto bytes = readFileIfPresent(path, kSpecFileLimit);
  if (!bytes) throw InputError(openError);
  checkTomlUtf8(*bytes, path);     // before toml11, which would read out of bounds
  checkTomlNesting(*bytes, path);  // before toml11, which would overflow the stack
  std::istringstream in(*bytes);
  toml::value root;
  try {
    root = toml::parse(in, path);
  } catch (const toml::exception& e) {
    const auto loc = e.location();
    throw InputError(path + ":" + std::to_string(loc.line()) + ":" + std::to_string(loc.column()) +
                     ": " + firstLine(e.what()));
  } catch (const std::bad_alloc&) {
    throw;  // the machine's, not the file's
  } catch (const std::exception& e) {
    throw InputError(path + ": " + firstLine(e.what()));
  }
  checkNumbers(root, path);
  return root;
}

}  // namespace twofacets
