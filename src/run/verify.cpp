#include "run/verify.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "io/staged_files.hpp"
#include "run/steps_table.hpp"
#include "run/chunks.hpp"
#include "run/results_check.hpp"

namespace twofacets {
namespace fs = std::filesystem;
namespace {

void verifyFile(const fs::path& p, VerifySummary& s) {
  const std::string path = p.string();
  const std::string ext = p.extension().string();
  if (ext == ".csv") {
    const std::string text = readFileText(path);
    (void)unsealCsv(text, path);
    ++s.csvFiles;
    if (p.filename() == "epochs.csv") {
      // The rows name their pair; the manifest beside them must be of the same pair.
      const std::string_view body = unsealCsv(text, path).body;
      const auto firstRow = body.find('\n') + 1;
      const auto row = parseEpochRow(body.substr(firstRow, body.find('\n', firstRow) - firstRow));
      if (!row) throw InputError(path + ":2: not an epochs.csv row");
      (void)readCheckedEpochs(path, std::string(row->scenario), std::string(row->agent));
      ++s.resultPairs;
    } else if (p.filename() == "steps.csv") {
      // O9: the same check for a run under the time-step budget; its reader checks the manifest.
      const std::string_view body = unsealCsv(text, path).body;
      const auto firstRow = body.find('\n') + 1;
      const std::string_view row = body.substr(firstRow, body.find('\n', firstRow) - firstRow);
      const auto c1 = row.find(','), c2 = c1 == std::string_view::npos ? c1 : row.find(',', c1 + 1);
      if (firstRow == 0 || c2 == std::string_view::npos) throw InputError(path + ":2: not a steps.csv row");
      (void)twofacets::readStepTable(path, std::string(row.substr(0, c1)), std::string(row.substr(c1 + 1, c2 - c1 - 1)));
      ++s.resultPairs;
    }
  } else if (ext == ".json") {
    (void)unsealJson(readFileText(path), path);
    ++s.jsonFiles;
  } else {
    throw InputError(path + ": not a file the suite seals (.csv or .json)");
  }
}

}  // namespace

VerifySummary verifyPath(const std::string& path) {
  VerifySummary s;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path + ": no such file or folder");
  if (!fs::is_directory(st)) {
    verifyFile(path, s);
    return s;
  }
  std::vector<fs::path> files, folders{path};
  for (auto it = fs::recursive_directory_iterator(path, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind('.', 0) == 0) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    const std::string ext = it->path().extension().string();
    if (it->is_directory()) folders.push_back(it->path());
    else if (it->is_regular_file() && (ext == ".csv" || ext == ".json")) files.push_back(it->path());
  }
  if (ec) throw InputError(path + ": cannot list the folder: " + ec.message());
  // The first problem reported is the same every time; a write a kill left half done comes
  // first, since it explains whatever its files show (O8).
  std::sort(folders.begin(), folders.end());
  for (const auto& f : folders) requireNoInterruptedCommit(f.string());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) verifyFile(f, s);
  return s;
}

}  // namespace twofacets
