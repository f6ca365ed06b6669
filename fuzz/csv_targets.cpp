// The readers of what the suite writes and reads back: the studies' CSV parser, the report's
// tables, epochs.csv with its manifest, sweep chunks, and the seals. Every such file is sealed
// (core/seal.hpp), so a fuzzed body would never get past the hash: these targets seal the
// input themselves, as the writer would, and the seal target alone feeds raw bytes to the
// seal checks.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "claims/epochs_table.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "fuzz/contract.hpp"
#include "fuzz/targets.hpp"
#include "run/chunks.hpp"
#include "run/output.hpp"
#include "run/results_check.hpp"
#include "io/csv.hpp"
#include "io/csv_table.hpp"

namespace twofacets::fuzz {
namespace {

const std::string kInputs(64, 'a');  // the parameters' hash the harness seals with

// The input as complete lines, the shape every writer produces.
std::string bodyOf(const std::uint8_t* data, std::size_t size) {
  std::string body(asText(data, size));
  if (!body.empty() && body.back() != '\n') body += '\n';
  return body;
}

// A name `run` accepts for a scenario or agent (spec/algorithms.md R1), so one a manifest holds.
bool validName(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  });
}

// What a chunk or an epochs.csv of `body` would have been made for: the scenario, agent and
// first seed of its first row, its last seed, and the epochs of its first seed. Kept to what
// the writers can make (names of R1, kMaxSeeds seeds, a scenario's 1,000,000 epochs).
struct Made {
  std::string scenario = "S1", agent = "dae";
  SeedRange seeds;
  int epochs = 1;
};
Made madeFor(std::string_view body) {
  Made m;
  bool first = true;
  for (std::size_t pos = body.find('\n'); pos != std::string_view::npos && pos + 1 < body.size();) {
    const auto end = body.find('\n', pos + 1);
    const auto row = parseEpochRow(body.substr(pos + 1, end - pos - 1));
    pos = end;
    if (!row) continue;
    if (first) {
      if (validName(row->scenario)) m.scenario = std::string(row->scenario);
      if (validName(row->agent)) m.agent = std::string(row->agent);
      m.seeds = {row->seed, row->seed};
      first = false;
    }
    if (row->seed > m.seeds.last) m.seeds.last = row->seed;
    if (row->seed == m.seeds.first) m.epochs = std::max(m.epochs, row->epoch);
  }
  m.seeds.last = std::min(m.seeds.last, m.seeds.first + (kMaxSeeds - 1));
  m.epochs = std::clamp(m.epochs, 1, 1'000'000);
  return m;
}

}  // namespace

int fuzzSeal(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = asText(data, size);
  std::optional<Unsealed> u;
  if (accepts([&] { u = unsealCsv(text, "fuzz.csv"); }))
    require(sealCsv(std::string(u->body), u->seal.inputs) == text,
            "a CSV seal accepted that sealCsv would not write");
  std::optional<nlohmann::ordered_json> j;
  if (accepts([&] { j = unsealJson(text, "fuzz.json"); })) {
    std::optional<nlohmann::ordered_json> again;
    require(accepts([&] { again = unsealJson(sealJson(*j), "again.json"); }) && *again == *j,
            "a JSON document that does not survive sealJson and unsealJson");
  }
  return 0;
}

int fuzzCsv(const std::uint8_t* data, std::size_t size) {
  const std::string text(asText(data, size));
  std::vector<std::vector<std::string>> records;
  if (!accepts([&] { records = twofacets::parseCsv(text, "fuzz.csv"); })) return 0;
  // What was read, written back field by field as the studies write, reads back the same.
  std::string written;
  for (const auto& r : records) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i > 0) written += ',';
      written += twofacets::csvField(r[i]);
    }
    written += '\n';
  }
  std::vector<std::vector<std::string>> again;
  require(accepts([&] { again = twofacets::parseCsv(written, "again.csv"); }) && again == records,
          "records that do not read back as written by csvField");
  return 0;
}

int fuzzCsvTable(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchFile("table.csv", sealCsv(bodyOf(data, size), kInputs));
  std::optional<twofacets::CsvTable> t;
  if (!accepts([&] { t = twofacets::readCsvTable(path); })) return 0;
  for (const auto& row : t->rows)
    require(row.size() == t->header.size(), "a row of another width than the header");
  for (std::size_t r = 0; r < t->rows.size(); ++r)
    for (const auto& name : t->header) {
      (void)accepts([&] { (void)t->number(r, name); });
      require(accepts([&] { (void)t->text(r, name); }), "a cell of the header's column that cannot be read");
    }
  return 0;
}

// The input is the body of an epochs.csv; its manifest.json is written beside it, recording
// what madeFor finds, so that the reader's own checks of the rows are what is fuzzed.
int fuzzEpochs(const std::uint8_t* data, std::size_t size) {
  const std::string body = bodyOf(data, size);
  const Made m = madeFor(body);
  const std::string sealed = sealCsv(body, kInputs);
  Seal seal;  // stays empty for a body that holds a seal line itself, which the reader refuses
  (void)accepts([&] { seal = unsealCsv(sealed, "fuzz").seal; });
  nlohmann::ordered_json manifest{{"scenario", m.scenario}, {"agent", m.agent}, {"params_sha256", kInputs}};
  manifest["outputs"]["epochs.csv"] = {{"lines", seal.lines},
                                       {"inputs", seal.inputs},
                                       {"sha256", seal.sha256},
                                       {"seeds", {{"first", m.seeds.first}, {"last", m.seeds.last}}},
                                       {"epochs", m.epochs}};
  scratchFile("results/manifest.json", sealJson(manifest));
  const std::string path = scratchFile("results/epochs.csv", sealed);
  std::optional<claims::EpochTable> t;
  if (!accepts([&] { t = claims::readEpochTable(path, m.scenario, m.agent); })) return 0;
  const std::size_t cells = t->seeds.size() * static_cast<std::size_t>(t->epochs);
  require(t->epochs >= 1 && !t->seeds.empty() && std::is_sorted(t->seeds.begin(), t->seeds.end()) &&
              std::adjacent_find(t->seeds.begin(), t->seeds.end()) == t->seeds.end(),
          "seeds not ascending and distinct, or no epochs");
  require(t->steps.size() == cells && t->reachedGoal.size() == cells && t->estimationError.size() == cells,
          "columns of another size than seeds x epochs");
  for (std::size_t i = 0; i < cells; ++i)
    require(t->steps[i] >= 0 && t->reachedGoal[i] <= 1 && std::isfinite(t->estimationError[i]),
            "a value out of range");
  return 0;
}

// The input is the body of a sweep chunk, checked against the chunk madeFor finds in it.
int fuzzChunk(const std::uint8_t* data, std::size_t size) {
  const std::string body = bodyOf(data, size);
  const Made m = madeFor(body);
  const ChunkSpec spec{m.scenario, m.agent, m.seeds, m.epochs, kInputs};
  const std::string sealed = sealCsv(body, kInputs);
  std::string problem;
  require(accepts([&] { problem = chunkProblem(sealed, spec); }), "chunkProblem threw");
  require(problem.find('\n') == std::string::npos, "a chunk problem of several lines");
  const bool merges = accepts([&] { (void)checkedChunkBody(sealed, spec, "fuzz.csv"); });
  require(merges == problem.empty(), "sweep and merge disagree on a chunk");
  if (!problem.empty()) return 0;
  // Accepted: the header, then exactly the seeds and epochs of the spec, in order.
  std::size_t pos = body.find('\n') + 1;
  require(body.substr(0, pos) == std::string(kEpochsHeader) + "\n",
          "a chunk accepted without epochs.csv's header");
  for (std::uint64_t seed = spec.seeds.first; seed <= spec.seeds.last; ++seed)
    for (int epoch = 1; epoch <= spec.epochs; ++epoch) {
      const auto end = body.find('\n', pos);
      const auto row = parseEpochRow(std::string_view(body).substr(pos, end - pos));
      require(end != std::string::npos && row && row->scenario == spec.scenario && row->agent == spec.agent &&
                  row->seed == seed && row->epoch == epoch,
              "a chunk accepted with a row that is not the spec's");
      pos = end + 1;
    }
  require(pos == body.size(), "a chunk accepted with rows after its last seed");
  return 0;
}

// The input is a manifest.json (sealed here if it is a JSON object) beside an epochs.csv of S1,
// dae, seeds 0-1 and 2 epochs.
int fuzzManifest(const std::uint8_t* data, std::size_t size) {
  static const std::string epochs = [] {
    std::string body = std::string(kEpochsHeader) + "\n";
    for (const char* row : {"0,1", "0,2", "1,1", "1,2"})
      body += std::string("S1,dae,") + row + ",M1,12,1,0.5,0,0.05,1\n";
    return sealCsv(body, kInputs);
  }();
  const std::string_view text = asText(data, size);
  // Deeper than unsealJson takes, the text goes as it is: sealJson's dump would recurse itself.
  bool deep = false;
  const auto doc = nlohmann::ordered_json::parse(
      text,
      [&](int depth, nlohmann::ordered_json::parse_event_t, nlohmann::ordered_json&) {
        if (depth > 64) deep = true;
        return !deep;
      },
      false);
  scratchFile("results/manifest.json", doc.is_object() && !deep ? sealJson(doc) : std::string(text));
  const std::string path = scratchFile("results/epochs.csv", epochs);
  std::optional<CheckedEpochs> c;
  if (!accepts([&] { c = readCheckedEpochs(path, "S1", "dae"); })) return 0;
  require(
      c->seeds.first <= c->seeds.last && c->epochs >= 1 && c->paramsSha256 == kInputs && c->text == epochs,
      "a manifest accepted with seeds, epochs or parameters out of range");
  return 0;
}

}  // namespace twofacets::fuzz
