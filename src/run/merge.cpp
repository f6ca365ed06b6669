#include "run/merge.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/folder_lock.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "io/staged_files.hpp"
#include "run/manifest_document.hpp"
#include "run/sweep_job.hpp"
#include "run/chunks.hpp"
#include "run/output.hpp"

namespace twofacets {
namespace fs = std::filesystem;
namespace {

struct ChunkFile {
  SeedRange named;
  std::string path;
};

// Every chunk file of the pair, in the order of the seeds their names state. Temporary files
// of an interrupted write (name.csv.tmp.PID) are not chunks and are skipped; anything else is
// an error, so that nothing in the folder is silently ignored.
std::vector<ChunkFile> listChunks(const std::string& folder, const std::string& pairName) {
  std::vector<ChunkFile> files;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return files;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos) continue;
    if (name.size() > kSealSidecarSuffix.size() && name.ends_with(kSealSidecarSuffix)) continue;  // read with its chunk (O5a)
    const auto range = parseChunkFileName(name);
    if (!range || !e.is_regular_file())
      throw InputError("merge " + pairName + ": " + e.path().string() + " is not a chunk file (expected A-B.csv)");
    files.push_back({*range, e.path().string()});
  }
  if (ec) throw InputError("merge " + pairName + ": cannot list " + folder + ": " + ec.message());
  std::sort(files.begin(), files.end(), [](const ChunkFile& a, const ChunkFile& b) {
    return a.named.first != b.named.first ? a.named.first < b.named.first : a.named.last < b.named.last;
  });
  return files;
}

// Walks the rows of the chunks in order and keeps the invariant: the first `seen_` seeds of
// the range have each been seen exactly once, with all their epochs, and nothing else has.
class SeedSequence {
 public:
  SeedSequence(std::string pairName, SeedRange seeds, int epochs)
      : pair_(std::move(pairName)), seeds_(seeds), epochs_(epochs) {}

  void row(const EpochRow& r, const std::string& at) {
    if (open_ && r.seed == seed_) {
      if (r.epoch == 1 && epoch_ == epochs_) fail(r.seed, "appears twice (" + at + ")");
      if (r.epoch != epoch_ + 1)
        fail(r.seed, "has epoch " + std::to_string(r.epoch) + " after epoch " + std::to_string(epoch_) + " (" + at + ")");
      if (++epoch_ > epochs_) fail(r.seed, "has more than " + std::to_string(epochs_) + " epochs (" + at + ")");
      return;
    }
    close(at);
    if (r.seed < seeds_.first || r.seed > seeds_.last)
      fail(r.seed, "is outside the seed range " + range(seeds_) + " (" + at + ")");
    const std::uint64_t offset = r.seed - seeds_.first;
    if (offset < seen_) fail(r.seed, "appears twice (again in " + at + ")");
    if (offset > seen_) fail(seeds_.first + seen_, "is missing (" + at + " goes on with seed " + std::to_string(r.seed) + ")");
    if (r.epoch != 1) fail(r.seed, "starts at epoch " + std::to_string(r.epoch) + " (" + at + ")");
    open_ = true;
    seed_ = r.seed;
    epoch_ = 1;
  }

  // The end of a chunk file ends the seed in progress: a seed never spans two files.
  void close(const std::string& at) {
    if (!open_) return;
    if (epoch_ != epochs_)
      fail(seed_, "has " + std::to_string(epoch_) + " of " + std::to_string(epochs_) + " epochs (" + at + ")");
    open_ = false;
    ++seen_;
  }

  void finish(const std::string& folder) {
    if (seen_ < seeds_.count()) fail(seeds_.first + seen_, "is missing (no chunk in " + folder + " holds it)");
  }

  [[noreturn]] void fail(std::uint64_t seed, const std::string& what) const {
    throw InputError("merge " + pair_ + ": seed " + std::to_string(seed) + " " + what);
  }

  static std::string range(SeedRange r) { return std::to_string(r.first) + "-" + std::to_string(r.last); }

 private:
  std::string pair_;
  SeedRange seeds_;
  int epochs_;
  std::uint64_t seen_ = 0;
  bool open_ = false;
  std::uint64_t seed_ = 0;
  int epoch_ = 0;
};

}  // namespace

std::string pairDir(const std::string& out, const PlanPair& pair) {
  return (fs::path(out) / pair.scenario / pair.agent).string();
}

PairManifest readPairManifest(const std::string& pairFolder, const PlanPair& pair) {
  const std::string path = pairFolder + "/manifest.json";
  const std::string pairName = pair.scenario + "/" + pair.agent;
  const auto text = readFileIfPresent(path);
  if (!text) throw InputError("merge " + pairName + ": no " + path + " (has the sweep run for this pair?)");
  try {
    auto j = unsealJson(*text, path);
    if (j.at("scenario").get<std::string>() != pair.scenario || j.at("agent").get<std::string>() != pair.agent)
      throw InputError("merge " + pairName + ": " + path + " is the manifest of another pair");
    const auto epochs = j.at("scenario_parameters").at("epoch.count").get<long long>();
    if (epochs < 1 || epochs > 1'000'000'000) throw InputError("merge " + pairName + ": " + path + ": epoch.count out of range");
    const auto& seeds = j.at("seeds");
    PairManifest m{static_cast<int>(epochs),
                   {seeds.at("first").get<std::uint64_t>(), seeds.at("last").get<std::uint64_t>()},
                   j.at("params_sha256").get<std::string>(),
                   ""};
    j.erase("outputs");
    m.document = j.dump();
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw InputError("merge " + pairName + ": " + path + ": not a sweep manifest (" + e.what() + ")");
  }
}

PairManifest readSweptPair(const std::string& out, const PlanPair& pair) {
  const std::string folder = pairDir(out, pair);
  const PairManifest m = readPairManifest(folder, pair);
  const auto record = readFileIfPresent(out + "/sweep.json");
  if (!record) return m;
  const auto swept = unsealJson(*record, out + "/sweep.json");
  const std::string key = pair.scenario + "/" + pair.agent;
  if (!swept.is_object() || !swept.contains("pairs") || !swept["pairs"].contains(key) || swept["pairs"][key] != m.paramsSha256)
    throw InputError("merge " + key + ": " + folder + "/manifest.json: its parameters are not those " + out +
                     "/sweep.json records for the pair (mixed folders?)");
  return m;
}

std::string mergeChunks(const std::string& pairFolder, const PlanPair& pair, SeedRange seeds, int epochs,
                        const std::string& paramsSha256) {
  const std::string pairName = pair.scenario + "/" + pair.agent;
  const std::string folder = (fs::path(pairFolder) / "chunks").string();
  const std::string_view header = kEpochsHeader;
  std::string out(header);
  out += '\n';
  SeedSequence sequence(pairName, seeds, epochs);
  for (const auto& f : listChunks(folder, pairName)) {
    const std::string file = readFileText(f.path);
    const std::string_view text =
        unsealCsv(file, "merge " + pairName + ": " + f.path, paramsSha256,
                  "the sweep's parameters in " + pairFolder + "/manifest.json (another run's chunk?)")
            .body;
    if (text.compare(0, header.size(), header) != 0 || text.size() == header.size() || text[header.size()] != '\n')
      throw InputError("merge " + pairName + ": " + f.path + " does not start with the epochs.csv header");
    std::optional<std::uint64_t> low, high;
    std::size_t pos = header.size() + 1, line = 2;
    for (; pos < text.size(); ++line) {
      const std::size_t end = text.find('\n', pos);
      const std::string at = f.path + ":" + std::to_string(line);
      if (end == std::string::npos) {
        // A row without its newline: the file was cut short (a killed copy, a full disk).
        const auto partial = parseEpochRow(text.substr(pos));
        sequence.fail(partial ? partial->seed : (high ? *high : f.named.first),
                      "is cut short: the last row of " + f.path + " has no newline");
      }
      const std::string_view rowText(text.data() + pos, end - pos);
      const auto r = parseEpochRow(rowText);
      if (!r) throw InputError("merge " + pairName + ": " + at + ": malformed row");
      if (r->scenario != pair.scenario || r->agent != pair.agent)
        throw InputError("merge " + pairName + ": " + at + ": a row of " + std::string(r->scenario) + "/" +
                         std::string(r->agent));
      sequence.row(*r, at);
      if (r->seed < f.named.first || r->seed > f.named.last)
        sequence.fail(r->seed, "is in " + f.path + ", outside the seeds its name states");
      if (!low) low = r->seed;
      high = r->seed;
      out.append(rowText);
      out += '\n';
      pos = end + 1;
    }
    sequence.close(f.path);
    // Rows are in order and inside the name's range, so only the ends can be short of it.
    if (!low || *low != f.named.first || *high != f.named.last)
      sequence.fail(!low || *low != f.named.first ? f.named.first : *high + 1,
                    "is missing from " + f.path + ", whose name states seeds " + SeedSequence::range(f.named));
  }
  sequence.finish(folder);
  return sealCsv(std::move(out), paramsSha256);
}

MergeSummary mergePlan(const Plan& plan, const std::string& out, SeedRange seeds) {
  // A folder that does not exist has no sweep to wait for: the first pair's manifest says so.
  std::optional<FolderLock> alone;
  if (fs::is_directory(out))
    alone = FolderLock::take(out, kSweepLock, FolderLock::Mode::exclusive,
                             out + ": a sweep is writing into this folder; merge after it has finished");
  MergeSummary s;
  StagedFiles staged(out);
  for (const auto& pair : plan.pairs()) {
    const std::string folder = pairDir(out, pair);
    const PairManifest m = readSweptPair(out, pair);
    std::string text;
    try {
      text = mergeChunks(folder, pair, seeds, m.epochs, m.paramsSha256);
    } catch (const InputError& e) {
      if (m.seeds.first == seeds.first && m.seeds.last == seeds.last) throw;
      throw InputError(std::string(e.what()) + "; the sweep ran seeds " + std::to_string(m.seeds.first) + "-" +
                       std::to_string(m.seeds.last) + ", give merge the same --seeds");
    }
    // The manifest says which epochs.csv it belongs to, so readers find a replaced or stale one.
    auto manifest = nlohmann::ordered_json::parse(m.document);
    manifest["outputs"] = {{"epochs.csv", epochsOutputRecord(text, folder + "/epochs.csv", seeds, m.epochs)}};
    const std::string rel = pair.scenario + "/" + pair.agent;
    staged.add(rel + "/epochs.csv", std::move(text));
    staged.add(rel + "/manifest.json", sealJson(std::move(manifest)));
    ++s.pairs;
    s.rows += seeds.count() * static_cast<std::uint64_t>(m.epochs);
  }
  staged.commit();
  return s;
}

}  // namespace twofacets
