#include "fuzz/contract.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace twofacets::fuzz {
namespace {

ViolationHandler handler = nullptr;

// The folder is per process because libFuzzer may run several processes (-jobs, -fork) in
// one temporary folder. Never destroyed: the exit handler that removes it runs after the
// destructors of statics initialised before it was registered.
const std::filesystem::path& scratchDir() {
  static const auto* dir = [] {
    auto* d = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                        ("twofacets-fuzz-" + std::to_string(::getpid())));
    std::filesystem::create_directories(*d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratchDir(), ec);
    });
    return d;
  }();
  return *dir;
}

}  // namespace

void setViolationHandler(ViolationHandler h) {
  handler = h;
}

void violation(const std::string& what) {
  if (handler != nullptr) handler(what);
  std::fprintf(stderr, "fuzz contract violated: %s\n", what.c_str());
  std::abort();
}

void checkMessage(const char* what) {
  const std::string_view m(what);
  require(!m.empty(), "an InputError with an empty message");
  require(m.find('\n') == std::string_view::npos, "an InputError of several lines: " + std::string(m));
}

std::string scratchFile(const std::string& relative, std::string_view content) {
  const auto path = scratchDir() / relative;
  std::filesystem::create_directories(path.parent_path());
  // A plain stream, not writeFileAtomic: the file is ours alone and rewritten for every
  // input, so an fsync and a rename each time would only slow the fuzzer down.
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) violation("cannot write the scratch file " + path.string());
  return path.string();
}

}  // namespace twofacets::fuzz
