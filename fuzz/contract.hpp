#pragma once
// What every fuzz target checks (fuzz/targets.hpp): a reader either returns or throws an
// InputError of one non-empty line; anything else is a violation.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

#include "core/error.hpp"

namespace twofacets::fuzz {

// By default a violation prints its reason to stderr and aborts, which libFuzzer records as a
// crash with the input. The replay test installs a handler that throws, to name the file.
using ViolationHandler = void (*)(const std::string& what);
void setViolationHandler(ViolationHandler handler);
[[noreturn]] void violation(const std::string& what);
inline void require(bool ok, const std::string& what) {
  if (!ok) violation(what);
}

// A message the command line can print as its one line.
void checkMessage(const char* what);

// Runs `read`: true if it returned, false if it threw an InputError with a good message.
// The caller checks what `read` produced outside this call, so a violation raised there is
// never mistaken for the reader's own exception.
template <class Read>
bool accepts(Read&& read) {
  try {
    read();
    return true;
  } catch (const InputError& e) {
    checkMessage(e.what());
    return false;
  } catch (const std::exception& e) {
    violation(std::string("an exception other than InputError (") + typeid(e).name() + "): " + e.what());
  } catch (...) {
    violation("an exception that is not a std::exception");
  }
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Writes the input to RELATIVE under this process's scratch folder (created on first use,
// removed at exit) and returns its path, for readers that take only a path.
std::string scratchFile(const std::string& relative, std::string_view content);

}  // namespace twofacets::fuzz
