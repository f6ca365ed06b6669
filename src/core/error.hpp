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

// The input was fine but the machine could not do the work: a full disk, an I/O error, memory
// or threads that cannot be had. One line naming what failed; the command line exits with 1.
class ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace twofacets
