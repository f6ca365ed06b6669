#include "run/run_folder.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "io/staged_files.hpp"

namespace twofacets {
namespace fs = std::filesystem;

void checkRunFolder(const std::string& dir, bool replace, const std::string& flag) {
  if (replace) return;
  std::string held;
  for (const char* name : {"epochs.csv", "steps.csv", "manifest.json"}) {
    std::error_code ec;
    if (fs::exists(fs::path(dir) / name, ec) || ec) held += (held.empty() ? "" : " and ") + std::string(name);
  }
  if (!held.empty())
    throw InputError(flag + " " + dir + ": the folder already holds results (" + held +
                     "); pass --replace to replace them, or choose another folder");
}

void prepareRunFolder(const std::string& dir, bool replace, const std::string& flag) {
  finishInterruptedWrites(dir);  // a kill after a commit point: the folder as that commit made it
  checkRunFolder(dir, replace, flag);
}

void writeRunFolder(const std::string& dir, bool replace, const std::string& flag, const std::string& dataName,
                    std::string sealedData, std::string manifest) {
  StagedFiles files(dir);
  files.add(dataName, std::move(sealedData));
  files.add("manifest.json", std::move(manifest));
  // A run replaced by one under the other protocol (O9) leaves no results of the old one.
  for (const char* name : {"epochs.csv", "steps.csv"})
    if (dataName != name) files.remove(name);
  files.commit([&] { checkRunFolder(dir, replace, flag); });
}

}  // namespace twofacets
