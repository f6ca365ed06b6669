#include "run/steps_output.hpp"

#include <charconv>
#include <stdexcept>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "run/manifest_document.hpp"
#include "run/output.hpp"

namespace twofacets {

void requireStepsFit(const SeedRange& seeds, long long budget, const std::string& flag) {
  // A row is at least "a,b,0,1,0\n", 10 bytes.
  requireRowsFit(seeds, static_cast<std::uint64_t>(budget < 0 ? 0 : budget), 10, "time steps", "a steps.csv", flag);
}

std::string stepsCsvLines(const Scenario& scenario, const AgentParams& agent, const SeedResult& r) {
  const std::string prefix = scenario.params.name + "," + agent.name + "," + std::to_string(r.seed) + ",";
  std::string out;
  out.reserve(static_cast<std::size_t>(scenario.params.budgetSteps) * (prefix.size() + 12));
  long long step = 0, goals = 0;
  char buf[48];
  for (const auto& e : r.epochs) {
    for (int i = 1; i <= e.steps; ++i) {
      ++step;
      if (i == e.steps && e.reachedGoal) ++goals;
      // Two 64-bit integers are at most 20 characters each: the buffer cannot overflow.
      char* p = std::to_chars(buf, buf + 20, step).ptr;
      *p++ = ',';
      p = std::to_chars(p, p + 20, goals).ptr;
      *p++ = '\n';
      out += prefix;
      out.append(buf, p);
    }
  }
  // P5: the epochs of a budget run fill the budget exactly; anything else is a bug here.
  if (step != scenario.params.budgetSteps)
    throw std::logic_error("steps.csv: seed " + std::to_string(r.seed) + " has " + std::to_string(step) +
                           " steps, the budget is " + std::to_string(scenario.params.budgetSteps));
  return out;
}

namespace {
std::string joinSteps(const std::vector<std::string>& parts) {
  std::size_t size = std::char_traits<char>::length(kStepsHeader) + 1;
  for (const auto& p : parts) size += p.size();
  std::string out;
  out.reserve(size);
  out += kStepsHeader;
  out += '\n';
  for (const auto& p : parts) out += p;
  return out;
}
}  // namespace

std::string runStepsCsv(const Scenario& scenario, const AgentParams& agent, std::uint64_t rootSeed, SeedRange seeds,
                        int threads, const ProgressFn& progress) {
  const SeedFormatFn lines = [&](const SeedResult& r) { return stepsCsvLines(scenario, agent, r); };
  return joinSteps(runSeedsFormatted(scenario, agent, rootSeed, seeds, threads, lines, progress));
}

std::string stepsCsv(const Scenario& scenario, const AgentParams& agent, const std::vector<SeedResult>& results) {
  std::vector<std::string> parts;
  parts.reserve(results.size());
  for (const auto& r : results) parts.push_back(stepsCsvLines(scenario, agent, r));
  return joinSteps(parts);
}

std::string stepsManifestJson(const RunConfig& c, SeedRange seeds, int threads, const std::vector<std::string>& argv,
                              std::string_view sealedSteps) {
  auto j = manifestDocument(c, seeds, threads, argv);
  const Unsealed u = unsealCsv(sealedSteps, "steps.csv");
  j["outputs"] = {{"steps.csv",
                   {{"lines", u.seal.lines},
                    {"inputs", u.seal.inputs},
                    {"sha256", u.seal.sha256},
                    {"seeds", {{"first", seeds.first}, {"last", seeds.last}}},
                    {"steps", c.scenario.budgetSteps}}}};
  return sealJson(std::move(j));
}

}  // namespace twofacets
