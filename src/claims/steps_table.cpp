#include "claims/steps_table.hpp"

#include <charconv>
#include <limits>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json_seal.hpp"
#include "core/seal.hpp"
#include "run/results_check.hpp"

namespace twofacets::claims {
namespace {

// What the manifest beside a steps.csv records about it (O9), checked against the file's seal
// as readCheckedEpochs (run/results_check.cpp) does for an epochs.csv.
struct Recorded {
  std::uint64_t firstSeed = 0, lastSeed = 0;
  long long steps = 0;
};

Recorded checkManifest(const std::string& path, const Seal& seal, const std::string& scenario, const std::string& agent) {
  const std::string mpath = manifestPathOf(path);
  const auto mtext = readFileIfPresent(mpath);
  if (!mtext) throw InputError(mpath + ": missing: every steps.csv needs the manifest.json that `run` wrote beside it");
  const auto m = unsealJson(*mtext, mpath);
  auto fail = [&](const std::string& why) { throw InputError(mpath + ": " + why); };
  Recorded r;
  try {
    if (m.at("scenario").get<std::string>() != scenario || m.at("agent").get<std::string>() != agent)
      fail("the manifest of " + m.at("scenario").get<std::string>() + "/" + m.at("agent").get<std::string>() +
           ", not of " + scenario + "/" + agent);
    if (!m.contains("outputs") || !m.at("outputs").contains("steps.csv"))
      fail("records no steps.csv (not a run under a time-step budget?)");
    const auto& o = m.at("outputs").at("steps.csv");
    if (o.at("lines").get<std::uint64_t>() != seal.lines || o.at("inputs").get<std::string>() != seal.inputs ||
        o.at("sha256").get<std::string>() != seal.sha256)
      fail("does not match " + path + " (the steps.csv it records has another seal: replaced or mixed)");
    if (m.at("params_sha256").get<std::string>() != seal.inputs)
      fail("its parameters are not those " + path + " was made with");
    r.firstSeed = o.at("seeds").at("first").get<std::uint64_t>();
    r.lastSeed = o.at("seeds").at("last").get<std::uint64_t>();
    r.steps = o.at("steps").get<long long>();
    if (r.firstSeed > r.lastSeed || r.steps < 1) fail("the seeds or steps it records are out of range");
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("not a run's manifest (") + e.what() + ")");
  }
  return r;
}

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

StepTable readStepTable(const std::string& path, const std::string& scenario, const std::string& agent) {
  auto text = readFileIfPresent(path);
  if (!text) throw InputError(path + ": cannot open file (results of scenario " + scenario + ", agent " + agent + ")");
  const Unsealed u = unsealCsv(*text, path);
  const Recorded rec = checkManifest(path, u.seal, scenario, agent);
  const std::uint64_t seedCount = rec.lastSeed - rec.firstSeed + 1;
  if (seedCount == 0 || seedCount > std::numeric_limits<std::size_t>::max() / static_cast<std::uint64_t>(rec.steps) ||
      seedCount * static_cast<std::uint64_t>(rec.steps) > u.seal.lines)
    throw InputError(manifestPathOf(path) + ": records seeds " + std::to_string(rec.firstSeed) + "-" +
                     std::to_string(rec.lastSeed) + " x " + std::to_string(rec.steps) + " steps, more rows than " + path +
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
  t.steps = rec.steps;
  t.seeds.reserve(seedCount);
  t.cumulative.reserve(static_cast<std::size_t>(seedCount * static_cast<std::uint64_t>(rec.steps)));

  const std::string prefix = scenario + "," + agent + ",";
  std::uint64_t seed = rec.firstSeed;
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
           std::to_string(rec.firstSeed) + "-" + std::to_string(rec.lastSeed) + " x " + std::to_string(rec.steps) +
           " steps");
    if (rowSeed != seed || rowStep != step)
      fail("seed " + std::to_string(rowSeed) + " step " + std::to_string(rowStep) + ", expected seed " +
           std::to_string(seed) + " step " + std::to_string(step) +
           " (every seed of the manifest's range in ascending order, each with its steps 1.." + std::to_string(rec.steps) +
           " in order)");
    if (cum < previous) fail("cumulative_reward " + std::to_string(cum) + " falls from " + std::to_string(previous));
    if (cum > previous + 1)
      fail("cumulative_reward " + std::to_string(cum) + " rises from " + std::to_string(previous) +
           " by more than one goal in a step");
    t.cumulative.push_back(cum);
    previous = cum;
    if (step == rec.steps) {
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
                     ", its manifest records seeds " + std::to_string(rec.firstSeed) + "-" +
                     std::to_string(rec.lastSeed) + " x " + std::to_string(rec.steps) + " steps");
  return t;
}

}  // namespace twofacets::claims
