#include "run/steps_table.hpp"

#include <charconv>
#include <limits>
#include <string_view>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/seal.hpp"
#include "run/results_check.hpp"

namespace twofacets {
namespace {

template <class T>
bool parseNumber(std::string_view s, T& out) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

std::string stepsPath(const std::string& resultsDir, const std::string& scenario, const std::string& agent) {
  return resultsDir + "/" + scenario + "/" + agent + "/steps.csv";
}

StepTable readStepTable(const std::string& path, const std::string& scenario, const std::string& agent,
                        const ExpectedRuns& expected) {
  auto text = readFileIfPresent(path);
  if (!text) throw InputError(path + ": cannot open file (results of scenario " + scenario + ", agent " + agent + ")");
  const Unsealed u = unsealCsv(*text, path);
  const RecordedResults rec = checkRecordedResults(path, u.seal, kStepsKind, scenario, agent, expected);
  const std::uint64_t seedCount = rec.seeds.last - rec.seeds.first + 1;
  if (seedCount == 0 || seedCount > std::numeric_limits<std::size_t>::max() / static_cast<std::uint64_t>(rec.count) ||
      seedCount * static_cast<std::uint64_t>(rec.count) > u.seal.lines)
    throw InputError(manifestPathOf(path) + ": records seeds " + std::to_string(rec.seeds.first) + "-" +
                     std::to_string(rec.seeds.last) + " x " + std::to_string(rec.count) + " steps, more rows than " + path +
                     " has lines");

  const std::string_view all = u.body;
  std::size_t pos = 0, lineNo = 0;
  std::string_view line;
  auto nextLine = [&] {
    if (pos >= all.size()) return false;
    const auto end = all.find('\n', pos);
    line = all.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end == std::string_view::npos ? all.size() : end + 1;
    ++lineNo;
    return true;
  };
  auto fail = [&](const std::string& why) { throw InputError(path + ":" + std::to_string(lineNo) + ": " + why); };

  if (!nextLine()) fail("empty file, expected a header line");
  // The writer's columns exactly: the reader relies on their order.
  if (line != "scenario,agent,seed,step,cumulative_reward")
    fail("the header is not 'scenario,agent,seed,step,cumulative_reward'");

  StepTable t;
  t.path = path;
  t.scenario = scenario;
  t.agent = agent;
  t.sha256 = sha256Hex(*text);
  t.steps = rec.count;
  t.seeds.reserve(seedCount);
  t.cumulative.reserve(static_cast<std::size_t>(seedCount * static_cast<std::uint64_t>(rec.count)));

  const std::string prefix = scenario + "," + agent + ",";
  std::uint64_t seed = rec.seeds.first;
  long long step = 1;  // the (seed, step) the next row must hold
  std::int32_t previous = 0;
  std::string_view f[3];
  while (nextLine()) {
    if (line.empty()) continue;
    if (line.substr(0, prefix.size()) != prefix) {
      const auto c1 = line.find(',');
      const auto c2 = c1 == std::string_view::npos ? c1 : line.find(',', c1 + 1);
      if (c2 == std::string_view::npos) fail("expected 5 fields");
      if (line.substr(0, c1) != scenario) fail("scenario '" + std::string(line.substr(0, c1)) + "', expected '" + scenario + "'");
      fail("agent '" + std::string(line.substr(c1 + 1, c2 - c1 - 1)) + "', expected '" + agent + "'");
    }
    const std::string_view rest = line.substr(prefix.size());
    const auto a = rest.find(','), b = a == std::string_view::npos ? a : rest.find(',', a + 1);
    if (b == std::string_view::npos || rest.find(',', b + 1) != std::string_view::npos) fail("expected 5 fields");
    f[0] = rest.substr(0, a);
    f[1] = rest.substr(a + 1, b - a - 1);
    f[2] = rest.substr(b + 1);
    std::uint64_t rowSeed = 0;
    long long rowStep = 0;
    std::int32_t cum = 0;
    if (!parseNumber(f[0], rowSeed)) fail("seed '" + std::string(f[0]) + "' is not a whole number");
    if (!parseNumber(f[1], rowStep) || rowStep < 1) fail("step '" + std::string(f[1]) + "' is not a whole number >= 1");
    if (!parseNumber(f[2], cum) || cum < 0)
      fail("cumulative_reward '" + std::string(f[2]) + "' is not a whole number >= 0");
    if (t.seeds.size() == seedCount)
      fail("seed " + std::to_string(rowSeed) + " step " + std::to_string(rowStep) + ": more rows than the manifest's seeds " +
           std::to_string(rec.seeds.first) + "-" + std::to_string(rec.seeds.last) + " x " + std::to_string(rec.count) +
           " steps");
    if (rowSeed != seed || rowStep != step)
      fail("seed " + std::to_string(rowSeed) + " step " + std::to_string(rowStep) + ", expected seed " +
           std::to_string(seed) + " step " + std::to_string(step) +
           " (every seed of the manifest's range in ascending order, each with its steps 1.." + std::to_string(rec.count) +
           " in order)");
    if (cum < previous) fail("cumulative_reward " + std::to_string(cum) + " falls from " + std::to_string(previous));
    if (cum > previous + 1)
      fail("cumulative_reward " + std::to_string(cum) + " rises from " + std::to_string(previous) +
           " by more than one goal in a step");
    t.cumulative.push_back(cum);
    previous = cum;
    if (step == rec.count) {
      t.seeds.push_back(seed);
      ++seed;
      step = 1;
      previous = 0;
    } else {
      ++step;
    }
  }
  if (t.seeds.size() != seedCount)
    throw InputError(path + ": ends at seed " + std::to_string(seed) + " step " + std::to_string(step) +
                     ", its manifest records seeds " + std::to_string(rec.seeds.first) + "-" +
                     std::to_string(rec.seeds.last) + " x " + std::to_string(rec.count) + " steps");
  return t;
}

}  // namespace twofacets
