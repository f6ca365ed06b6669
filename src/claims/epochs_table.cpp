#include "claims/epochs_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "io/files.hpp"
#include "run/results_check.hpp"

#include "core/error.hpp"

namespace twofacets::claims {
namespace {

struct Row {
  std::uint64_t seed;
  std::int32_t epoch;
  std::int32_t steps;
  std::uint8_t reached;
  double error;
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

template <class T>
bool parseNumber(std::string_view s, T& out) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

double EpochTable::value(Metric metric, std::size_t seedIndex, int epoch) const {
  const std::size_t i = index(seedIndex, epoch);
  switch (metric) {
    case Metric::steps: return static_cast<double>(steps[i]);
    case Metric::estimationError: return estimationError[i];
    case Metric::capped: return reachedGoal[i] == 0 ? 1.0 : 0.0;
    case Metric::goals: break;  // a time-step metric: steps.csv, never an epochs.csv
  }
  throw std::logic_error("EpochTable::value: metric " + std::string(metricName(metric)) + " is not an epoch metric");
  return 0.0;
}

std::string epochsPath(const std::string& resultsDir, const std::string& scenario, const std::string& agent) {
  return resultsDir + "/" + scenario + "/" + agent + "/epochs.csv";
}

EpochTable readEpochTable(const std::string& path, const std::string& scenario, const std::string& agent,
                          const ExpectedRuns& expected) {
  const CheckedEpochs checked = readCheckedEpochs(path, scenario, agent, expected);
  const std::string_view all = checked.body();

  std::size_t pos = 0, lineNo = 0;
  auto nextLine = [&](std::string_view& line) {
    if (pos >= all.size()) return false;
    const auto end = all.find('\n', pos);
    line = all.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end == std::string_view::npos ? all.size() : end + 1;
    ++lineNo;
    return true;
  };
  auto fail = [&](const std::string& why) -> void {
    throw InputError(path + ":" + std::to_string(lineNo) + ": " + why);
  };

  std::string_view line;
  if (!nextLine(line)) fail("empty file, expected a header line");
  const auto header = split(line);
  auto column = [&](std::string_view name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) fail("the header lacks the column '" + std::string(name) + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t cScenario = column("scenario"), cAgent = column("agent"), cSeed = column("seed"),
                    cEpoch = column("epoch"), cSteps = column("steps"), cReached = column("reached_goal"),
                    cError = column("estimation_error");

  std::vector<Row> rows;
  while (nextLine(line)) {
    if (line.empty()) continue;
    const auto f = split(line);
    if (f.size() != header.size())
      fail("expected " + std::to_string(header.size()) + " fields, got " + std::to_string(f.size()));
    if (f[cScenario] != scenario) fail("scenario '" + std::string(f[cScenario]) + "', expected '" + scenario + "'");
    if (f[cAgent] != agent) fail("agent '" + std::string(f[cAgent]) + "', expected '" + agent + "'");
    Row r{};
    int reached = 0;
    if (!parseNumber(f[cSeed], r.seed)) fail("seed '" + std::string(f[cSeed]) + "' is not a whole number");
    if (!parseNumber(f[cEpoch], r.epoch) || r.epoch < 1) fail("epoch '" + std::string(f[cEpoch]) + "' is not a whole number >= 1");
    if (!parseNumber(f[cSteps], r.steps) || r.steps < 0) fail("steps '" + std::string(f[cSteps]) + "' is not a whole number >= 0");
    if (!parseNumber(f[cReached], reached) || (reached != 0 && reached != 1))
      fail("reached_goal '" + std::string(f[cReached]) + "' is not 0 or 1");
    if (!parseNumber(f[cError], r.error) || !std::isfinite(r.error))
      fail("estimation_error '" + std::string(f[cError]) + "' is not a finite number");
    r.reached = static_cast<std::uint8_t>(reached);
    rows.push_back(r);
  }
  lineNo = 0;
  if (rows.empty()) throw InputError(path + ": no rows");
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.seed != b.seed ? a.seed < b.seed : a.epoch < b.epoch;
  });

  EpochTable t;
  t.path = path;
  t.sha256 = sha256Hex(checked.text);
  t.scenario = scenario;
  t.agent = agent;
  // The epochs of the first seed fix E; every seed must have exactly 1..E.
  std::size_t e = 0;
  while (e < rows.size() && rows[e].seed == rows[0].seed) ++e;
  t.epochs = static_cast<int>(e);
  if (rows.size() % e != 0)
    throw InputError(path + ": seeds have different numbers of epochs (seed " + std::to_string(rows[0].seed) +
                     " has " + std::to_string(e) + ")");
  const std::size_t seedCount = rows.size() / e;
  t.seeds.reserve(seedCount);
  t.steps.reserve(rows.size());
  t.reachedGoal.reserve(rows.size());
  t.estimationError.reserve(rows.size());
  for (std::size_t s = 0; s < seedCount; ++s) {
    const std::uint64_t seed = rows[s * e].seed;
    for (std::size_t k = 0; k < e; ++k) {
      const Row& r = rows[s * e + k];
      if (r.seed != seed || r.epoch != static_cast<std::int32_t>(k + 1))
        throw InputError(path + ": seed " + std::to_string(seed) + " does not have exactly the epochs 1.." +
                         std::to_string(e) + " (duplicate, missing or extra epoch)");
      t.steps.push_back(r.steps);
      t.reachedGoal.push_back(r.reached);
      t.estimationError.push_back(r.error);
    }
    if (!t.seeds.empty() && t.seeds.back() == seed)
      throw InputError(path + ": seed " + std::to_string(seed) + " has duplicate epochs");
    t.seeds.push_back(seed);
  }
  // The rows hold what the manifest says they hold: no seed missing, added or cut short.
  if (t.epochs != checked.epochs)
    throw InputError(path + ": " + std::to_string(t.epochs) + " epochs a seed, its manifest records " +
                     std::to_string(checked.epochs));
  if (t.seeds.front() != checked.seeds.first || t.seeds.back() != checked.seeds.last ||
      t.seeds.size() != checked.seeds.count())
    throw InputError(path + ": seeds " + seedRanges(t.seeds) + ", its manifest records " +
                     std::to_string(checked.seeds.first) + "-" + std::to_string(checked.seeds.last));
  return t;
}

std::string seedRanges(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(seeds[i]);
    if (j > i) {
      out += '-';
      out += std::to_string(seeds[j]);
    }
    i = j + 1;
  }
  return out;
}

}  // namespace twofacets::claims
