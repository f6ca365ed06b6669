#include "agent/external_run.hpp"

#include <filesystem>
#include <memory>
#include <mutex>

#include "agent/episodes.hpp"
#include "agent/errors.hpp"
#include "core/parallel.hpp"
#include "io/seal.hpp"
#include "run/identity.hpp"
#include "run/output.hpp"
#include "run/steps_output.hpp"

namespace twofacets::agent {

namespace fs = std::filesystem;

ExternalRunConfig resolveExternalRun(const std::string& specDir, const std::string& scenarioArg,
                                     const ExternalAgentOptions& o, const std::vector<std::string>& sets) {
  AgentCommand command = resolveAgentCommand(o.command, o.agentFile, "--agent-cmd", "--agent-file");
  const std::string name = o.name.empty() ? defaultAgentName(command) : o.name;
  const std::string nameFlag =
      o.name.empty() ? "--agent-cmd " + o.command + ": the agent file's stem '" + name + "'" : "--agent-name " + name;
  if (const std::string why = nameProblem(name); !why.empty())
    throw InputError(nameFlag + ": " + why + " (spec/algorithms.md R1; give a name with --agent-name)");
  for (const auto& preset : knownNames(specDir + "/agents"))
    if (preset == name)
      throw InputError(nameFlag + ": a preset of spec/agents has this name, and rows of two agents under one name "
                       "would be read as one agent's (give another with --agent-name)");
  RunConfig c = resolveRunWith(specDir, scenarioArg, baseAgentLayer(specDir, name), sets);
  constexpr const char* kGamma = "learning.gamma";
  for (const auto& [key, s] : c.agentLayer.settings.entries())
    if (key != kGamma && s.origin.starts_with("--set "))
      throw InputError(s.origin + ": an external agent (--agent-cmd) has no parameter '" + key +
                       "'; it takes only learning.gamma (the discount it is told) and the scenario's keys");
  c.agentLayer.settings = c.agentLayer.settings.only({kGamma});
  c.external = ExternalAgentInfo{command.text, command.identity, command.file, command.fileSha256, kProtocolVersion};
  return {std::move(c), std::move(command)};
}

namespace {

// The agent processes of a run: a seed borrows an idle one or starts a new one (at most one per
// worker thread, since a worker holds one at a time); a process whose seed failed is dropped,
// which kills it. Every process must declare the columns the first one declared.
class ProcessPool {
 public:
  ProcessPool(const AgentCommand& command, const Hello& hello, const SessionOptions& options, std::string logDir)
      : command_(command), hello_(hello), options_(options), logDir_(std::move(logDir)) {}

  std::unique_ptr<ProcessPolicy> take() {
    int k = 0;
    {
      std::lock_guard lock(mutex_);
      if (!idle_.empty()) {
        auto p = std::move(idle_.back());
        idle_.pop_back();
        return p;
      }
      k = ++started_;
    }
    const std::string log = (fs::path(logDir_) / ("agent-" + std::to_string(k) + ".log")).string();
    auto p = std::make_unique<ProcessPolicy>(command_, log, hello_, options_);
    std::lock_guard lock(mutex_);
    if (!columns_) {
      columns_ = p->columns();
    } else if (*columns_ != p->columns()) {
      throw ProtocolError(options_.commandFlag + " '" + command_.text + "': the handshake: process " +
                          std::to_string(k) + " declared the columns [" + join(p->columns()) +
                          "], an earlier one [" + join(*columns_) + "] (the agent's stderr is in " + log + ")");
    }
    return p;
  }

  void give(std::unique_ptr<ProcessPolicy> p) {
    std::lock_guard lock(mutex_);
    idle_.push_back(std::move(p));
  }

  // Each process is told bye and must exit with status 0; the first failure is thrown, the
  // rest are killed when the pool goes.
  void finish() {
    for (auto& p : idle_) p->finish();
    idle_.clear();
  }

  std::vector<std::string> columns() const { return columns_ ? *columns_ : std::vector<std::string>{}; }

 private:
  static std::string join(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
    return out;
  }

  const AgentCommand& command_;
  Hello hello_;
  SessionOptions options_;
  std::string logDir_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<ProcessPolicy>> idle_;
  int started_ = 0;
  std::optional<std::vector<std::string>> columns_;
};

void prepareLogDir(const std::string& logDir) {
  std::error_code ec;
  fs::create_directories(logDir, ec);
  if (ec || !fs::is_directory(logDir)) throw InputError(logDir + ": cannot create the agents' log folder");
  for (const auto& e : fs::directory_iterator(logDir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.starts_with("agent-") && n.ends_with(".log")) fs::remove(e.path(), ec);
  }
}

}  // namespace

ExternalResults runExternalSeeds(const Scenario& scenario, const ExternalRunConfig& run, const SessionOptions& options,
                                 const std::string& logDir, SeedRange seeds, int threads, const ProgressFn& progress) {
  prepareLogDir(logDir);
  const EpisodeTask task = makeEpisodeTask(scenario, run.config.agent.gamma);
  ProcessPool pool(run.command, helloFor(task), options, logDir);
  ExternalResults out;
  out.seeds.resize(seeds.count());
  out.extras.resize(seeds.count());
  std::mutex progressLock;
  std::uint64_t done = 0;
  forEachIndex(static_cast<std::size_t>(seeds.count()), threads, [&](std::size_t i) {
    const std::uint64_t seed = seeds.first + i;
    auto agent = pool.take();
    ExternalSeed r = runExternalSeed(task, *agent, seed,
                                     makeStream(run.config.rootSeed, scenario.params.name, run.config.agent.name, seed));
    pool.give(std::move(agent));
    out.seeds[i] = std::move(r.result);
    out.extras[i] = std::move(r.extras);
    if (progress) {
      std::lock_guard lock(progressLock);
      progress(++done, seeds.count());
    }
  });
  pool.finish();
  out.columns = pool.columns();
  return out;
}

RunFiles externalRunFiles(const Scenario& scenario, ExternalRunConfig& run, const ExternalResults& results,
                          SeedRange seeds, int threads, const std::vector<std::string>& argv) {
  RunConfig& c = run.config;
  c.external->columns = results.columns;
  const std::string params = runParamsSha256(c);
  if (c.scenario.timeBudget()) {  // P5: the textbook's protocol writes steps.csv (O9)
    std::string data = sealCsv(stepsCsv(scenario, c.agent, results.seeds), params);
    std::string manifest = stepsManifestJson(c, seeds, threads, argv, data);
    return {"steps.csv", std::move(data), std::move(manifest)};
  }
  std::string data = sealCsv(epochsCsv(scenario, c.agent, results.seeds, results.columns, results.extras), params);
  std::string manifest = manifestJson(c, seeds, threads, argv, data);
  return {"epochs.csv", std::move(data), std::move(manifest)};
}

}  // namespace twofacets::agent
