#pragma once
#include <stdexcept>
#include <string>

namespace twofacets {

// Bad input from a user: a file, a flag or a value. The message is one line that starts with
// where the problem is ("file:line:col: ..." or "--flag: ..."); the command line prints it and
// exits with status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace twofacets
