#include "run/verify.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "io/manifest.hpp"
#include "io/seal.hpp"
#include "io/staged_files.hpp"
#include "run/steps_table.hpp"
#include "run/chunks.hpp"
#include "run/merge.hpp"
#include "run/results_check.hpp"

namespace twofacets {
namespace fs = std::filesystem;
namespace {

// O11a: every point a study's manifest records holds the inputs it records for it (not a point
// of another run of the study copied in).
void verifyPoints(const fs::path& study, const std::string& manifest, const nlohmann::ordered_json& points) {
  for (const auto& [rel, sha] : points.items()) {
    const std::string path = (study / rel / "manifest.json").string();
    const auto text = readFileIfPresent(path);
    if (!text) throw InputError(path + ": missing: " + manifest + " records the point " + rel);
    const auto m = unsealJson(*text, path);
    if (!m.contains("inputs") || !sha.is_string() || pointInputsSha256(m.at("inputs")) != sha.get<std::string>())
      throw InputError(path + ": a point made with other inputs than " + manifest +
                       " records for it (a point of another run of the study?; spec/algorithms.md O11a)");
  }
}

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
    const auto m = unsealJson(readFileText(path), path);
    ++s.jsonFiles;
    if (p.filename() == "manifest.json" && m.is_object() && m.contains("point_inputs") && m.at("point_inputs").is_object())
      verifyPoints(p.parent_path(), path, m.at("point_inputs"));
  } else {
    throw InputError(path + ": not a file the suite seals (.csv or .json)");
  }
}

// What merge refuses of a sweep folder (it holds sweep.json): a pair folder whose parameters are
// not the sweep's record of the pair, or whose chunks are not a whole, sealed run of them.
void verifySweep(const fs::path& out) {
  const std::string record = (out / "sweep.json").string();
  const auto swept = unsealJson(readFileText(record), record);
  if (!swept.contains("pairs") || !swept.at("pairs").is_object()) throw InputError(record + ": not a sweep record");
  for (const auto& [key, params] : swept.at("pairs").items()) {
    const auto slash = key.find('/');
    if (slash == std::string::npos) throw InputError(record + ": a pair named '" + key + "', not scenario/agent");
    const PlanPair pair{key.substr(0, slash), key.substr(slash + 1), record};
    const std::string folder = pairDir(out.string(), pair);
    if (!fs::exists(folder + "/manifest.json")) continue;  // a pair of another plan swept into the folder, not here
    const PairManifest m = readSweptPair(out.string(), pair);
    if (fs::is_directory(folder + "/chunks")) (void)mergeChunks(folder, pair, m.seeds, m.epochs, m.paramsSha256);
  }
}

// The folders above `path` that a commit writing into them may have left half done: the deepest
// commit writes two levels below its folder (curves: OUT/scenario/agent/curves.csv).
std::vector<fs::path> enclosingFolders(const std::string& path) {
  std::vector<fs::path> out;
  fs::path p = fs::path(path).lexically_normal();
  for (int up = 0; up < 3; ++up) {
    if (p.empty() || p == "." || p == p.root_path()) break;
    p = p.parent_path();
    out.push_back(p.empty() ? fs::path(".") : p);
  }
  return out;
}

}  // namespace

VerifySummary verifyPath(const std::string& path) {
  VerifySummary s;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path + ": no such file or folder");
  for (const auto& f : enclosingFolders(path)) {
    requireNoInterruptedCommit(f.string());
    if (fs::is_regular_file(f / "sweep.json")) verifySweep(f);
  }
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
  for (const auto& f : folders)
    if (fs::is_regular_file(f / "sweep.json")) verifySweep(f);
  std::sort(files.begin(), files.end());
  for (const auto& f : files) verifyFile(f, s);
  return s;
}

}  // namespace twofacets
