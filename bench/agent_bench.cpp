// The agent protocol's cost (issue 24, docs/performance.md "The agent protocol"), in wall time
// since a step through the pipe waits for another process:
//   agent/in_process/uniform       UniformPolicy called directly by the environment's loop (P6)
//   agent/pipe/echo                the same policy in bench/echo_agent.cpp, through the protocol
//   agent/overhead/echo            both alternately, seed by seed, in one benchmark: the counter
//                                  overhead_ns is the pipe's cost a step, measured side by side
//   agent/pipe/random_agent.py     examples/agents/random_agent.py
//   agent/pipe/boltzmann_q.py      examples/agents/boltzmann_q.py on the same 20 epochs of S1
//   agent/floor/round_trip         one byte to a forked process and back over the same kind of
//                                  socket pair, nothing else: what any protocol costs at least
//   agent/floor/syscall            one system call (getppid): the machine's price of a kernel entry
// items_per_second = environment steps. Every agent plays S1 cut to 20 epochs (the maze changing
// at epoch 11); a uniform agent takes about 600 steps an epoch there, the Boltzmann learner
// 3,500 (it caps most of them). The floors say what the machine charges for any protocol.
#include "agent_bench.hpp"

#include <benchmark/benchmark.h>

#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include "agent/episodes.hpp"
#include "agent/external_run.hpp"
#include "agent/uniform_policy.hpp"

namespace twofacets {
namespace {

using agent::EpisodeTask;
using agent::ExternalRunConfig;

// The agent's stderr log, removed with its folder when the benchmark is done.
class BenchLog {
 public:
  explicit BenchLog(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / ("twofacets-bench-agent-" + std::to_string(getpid()))) {
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / (name + ".log")).string();
  }
  ~BenchLog() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  BenchLog(const BenchLog&) = delete;
  BenchLog& operator=(const BenchLog&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::filesystem::path dir_;
  std::string path_;
};

struct AgentSetup {
  ExternalRunConfig run;
  Scenario scenario;
  EpisodeTask task;
};

std::unique_ptr<AgentSetup> setup(const std::string& command, const std::string& name, const std::vector<std::string>& sets) {
  agent::ExternalAgentOptions o;
  o.command = command;
  o.name = name;
  auto run = agent::resolveExternalRun(TWOFACETS_SPEC_DIR, "S1", o, sets);
  Scenario scenario = buildScenario(run.config.scenario);
  auto s = std::unique_ptr<AgentSetup>(new AgentSetup{std::move(run), std::move(scenario), {}});
  s->task = agent::makeEpisodeTask(s->scenario, s->run.config.agent.gamma);
  return s;
}

std::int64_t stepsOf(const SeedResult& r) {
  std::int64_t n = 0;
  for (const auto& e : r.epochs) n += e.steps;
  return n;
}

Rng streamOf(const AgentSetup& s, std::uint64_t seed) {
  return makeStream(s.run.config.rootSeed, "S1", s.run.config.agent.name, seed);
}

const std::vector<std::string> kShortS1{"epoch.count=20", "maze.change_epoch=11"};

void inProcess(benchmark::State& state) {
  const auto s = setup(TWOFACETS_ECHO_AGENT, "echo", kShortS1);
  agent::UniformPolicy policy;
  policy.hello(agent::helloFor(s->task));
  std::int64_t steps = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) steps += stepsOf(agent::runExternalSeed(s->task, policy, seed, streamOf(*s, seed)).result), ++seed;
  state.SetItemsProcessed(steps);
}

// One agent process serves every iteration's seed, as in a run.
void piped(benchmark::State& state, const std::string& command, const std::string& name,
           const std::vector<std::string>& sets) {
  const auto s = setup(command, name, sets);
  const BenchLog log(name);
  agent::ProcessPolicy policy(s->run.command, log.path(), agent::helloFor(s->task), {});
  std::int64_t steps = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) steps += stepsOf(agent::runExternalSeed(s->task, policy, seed, streamOf(*s, seed)).result), ++seed;
  policy.finish();
  state.SetItemsProcessed(steps);
}

// The same seeds in process and through the pipe, alternately, each timed on its own: the
// difference a step is the protocol's whole cost (two messages, two parses, the round trip).
void overhead(benchmark::State& state) {
  const auto s = setup(TWOFACETS_ECHO_AGENT, "echo", kShortS1);
  agent::UniformPolicy local;
  local.hello(agent::helloFor(s->task));
  const BenchLog log("overhead");
  agent::ProcessPolicy remote(s->run.command, log.path(), agent::helloFor(s->task), {});
  using Clock = std::chrono::steady_clock;
  Clock::duration inside{}, through{};
  std::int64_t steps = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const auto a = agent::runExternalSeed(s->task, local, seed, streamOf(*s, seed));
    const auto t1 = Clock::now();
    const auto b = agent::runExternalSeed(s->task, remote, seed, streamOf(*s, seed));
    const auto t2 = Clock::now();
    if (a.result.epochs.size() != b.result.epochs.size() || stepsOf(a.result) != stepsOf(b.result))
      state.SkipWithError("the pipe changed the run");
    inside += t1 - t0;
    through += t2 - t1;
    steps += stepsOf(a.result);
    ++seed;
  }
  remote.finish();
  const double n = static_cast<double>(steps);
  state.counters["in_process_ns"] = std::chrono::duration<double, std::nano>(inside).count() / n;
  state.counters["pipe_ns"] = std::chrono::duration<double, std::nano>(through).count() / n;
  state.counters["overhead_ns"] = std::chrono::duration<double, std::nano>(through - inside).count() / n;
  state.counters["ratio"] = std::chrono::duration<double>(through).count() / std::chrono::duration<double>(inside).count();
  state.SetItemsProcessed(2 * steps);
}

// A forked child echoes each byte back; per iteration one byte each way.
void roundTrip(benchmark::State& state) {
  int there[2], back[2];
  if (socketpair(AF_UNIX, SOCK_STREAM, 0, there) != 0 || socketpair(AF_UNIX, SOCK_STREAM, 0, back) != 0) {
    state.SkipWithError("socketpair failed");
    return;
  }
  const pid_t child = fork();
  if (child == 0) {
    char c;
    while (read(there[1], &c, 1) == 1 && write(back[1], &c, 1) == 1) {
    }
    _exit(0);
  }
  ::close(there[1]);
  ::close(back[1]);
  char c = 'x';
  for (auto _ : state) {
    if (write(there[0], &c, 1) != 1 || read(back[0], &c, 1) != 1) state.SkipWithError("the echo failed");
  }
  ::close(there[0]);
  ::close(back[0]);
  waitpid(child, nullptr, 0);
}

void syscallFloor(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(syscall(SYS_getppid));
}

}  // namespace

void registerAgentBenchmarks() {
  benchmark::RegisterBenchmark("agent/floor/syscall", syscallFloor);
  benchmark::RegisterBenchmark("agent/floor/round_trip", roundTrip)->UseRealTime();
  const std::string examples = TWOFACETS_EXAMPLES_DIR;
  benchmark::RegisterBenchmark("agent/in_process/uniform", inProcess)->UseRealTime()->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("agent/pipe/echo", [](benchmark::State& st) { piped(st, TWOFACETS_ECHO_AGENT, "echo", kShortS1); })
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("agent/overhead/echo", overhead)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
  benchmark::RegisterBenchmark("agent/pipe/random_agent.py",
                               [examples](benchmark::State& st) {
                                 piped(st, "python3 " + examples + "/random_agent.py", "random_agent", kShortS1);
                               })
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("agent/pipe/boltzmann_q.py",
                               [examples](benchmark::State& st) {
                                 piped(st, "python3 " + examples + "/boltzmann_q.py", "boltzmann_q", kShortS1);
                               })
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}

}  // namespace twofacets
