// twofacets_bench: environment steps per second (items_per_second = steps) of
//   preset/<scenario>/<agent>   runSeed of one agent preset, seeds cycling 0..99: everything a
//                               run does per seed (L1, the epoch loop, the P3 records);
//   at_floor/<scenario>/<agent> the same with T at its floor from the start (--set temperature.t0):
//                               no step in a temperature decay, what the other steps cost;
//   env_floor                   a bare environment-step loop with random actions, the floor;
//   naive/q, naive/rbe          the shared baseline, compiled in (see below);
//   sweep/<scenario>/<agent>/threads:N   runSeeds over many seeds on N threads (wall time);
//   figure4/S1/dae+rbe          the whole Figure 4 sweep: S1, dae and rbe, 1000 seeds each;
//   scale/<N>/<agent>           runSeed of a preset (and of the composed loop's dynaq_plus and
//                               action_bonus) on S1 of generated N x N triple 0 (G4-G6) with
//                               the protocol scaled to N (Y6, reproduce/scale.toml), N = 7, 15,
//                               31, 63, beside scale/<N>/naive_q and naive_rbe: the shared
//                               baseline on the same maze and cap (bench/naive_loop.hpp), whose
//                               RBE step is a pass over every pair (issue 15 item 4);
//   textbook/blocking/<agent>   runSeed of a textbook learner on the blocking maze (3,000 time
//                               steps a seed; dynaq_n50 is dynaq with 50 planning steps), for
//                               bench/textbook-speed.sh's ratios (issue 14 item 5);
//   agent/...                   the agent protocol against the same policy in process
//                               (bench/agent_bench.cpp, issue 24).
// Rates of the single-thread benchmarks are per CPU second, so that a machine shared with
// other work still gives comparable numbers; compare ratios within one run (docs/performance.md).
//   build/twofacets_bench --benchmark_filter='preset|naive|env'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <filesystem>
#include <unistd.h>

#include "agent_bench.hpp"
#include "config/spec.hpp"
#include "maze/generate.hpp"
#include "naive_loop.hpp"
#include "run/plan.hpp"
#include "studies/robustness/study.hpp"
#include "studies/scale/plan.hpp"
#include "run/runner.hpp"
#include "run/sweep.hpp"

namespace twofacets {
namespace {

struct Loaded {
  RunConfig config;
  Scenario scenario;
};

// Resolved once per (scenario, agent, readings): the spec files are read outside the timed loops.
const Loaded& loaded(const std::string& sc, const std::string& agent, const std::vector<std::string>& sets = {}) {
  static std::map<std::string, Loaded> cache;
  std::string key = sc + "/" + agent;
  for (const auto& kv : sets) key += " " + kv;
  auto it = cache.find(key);
  if (it == cache.end()) {
    RunConfig c = resolveRun(TWOFACETS_SPEC_DIR, sc, agent, sets);
    Scenario s = buildScenario(c.scenario);
    it = cache.emplace(key, Loaded{std::move(c), std::move(s)}).first;
  }
  return it->second;
}

// The shortest decimal that reads back as v (a --set value that is exactly v).
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::int64_t stepsOf(const std::vector<EpochRecord>& records) {
  std::int64_t n = 0;
  for (const auto& r : records) n += r.steps;
  return n;
}

void presetBenchmark(benchmark::State& state, const std::string& sc, const std::string& agent,
                     const std::vector<std::string>& sets = {}) {
  const Loaded& l = loaded(sc, agent, sets);
  std::int64_t steps = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const auto records = runSeed(l.scenario, l.config.agent,
                                 makeStream(l.config.rootSeed, l.scenario.params.name, l.config.agent.name, seed));
    steps += stepsOf(records);
    benchmark::DoNotOptimize(records.data());
    seed = (seed + 1) % 100;
  }
  state.SetItemsProcessed(steps);
}

// The floor: E2 lookups with a random action each step (one engine draw, R4), restarting at the
// start after the goal. No learning, no selection.
void envFloor(benchmark::State& state) {
  const Loaded& l = loaded("S1", "q_tmin0.05");
  const Environment& env = l.scenario.phases.front().env;
  Rng rng = makeStream(1, "bench", "env_floor", 0);
  constexpr std::int64_t kSteps = 1'000'000;
  for (auto _ : state) {
    int s = env.start();
    for (std::int64_t i = 0; i < kSteps; ++i) {
      const Transition tr = env.step(s, static_cast<int>(uniformBelow(rng, kActions)));
      s = tr.kind == StepKind::Goal ? env.start() : tr.next;
    }
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(kSteps * state.iterations());
}

// ---------------------------------------------------------------------------------------------
// The shared baseline: the algorithm of /work/shared/bench/naive_loop.cpp (run by
// /work/shared/bench/run-naive-loop), copied here so that it runs in the same process as the
// presets; only casts were added for this project's warnings and the clock was replaced by the
// benchmark's. Boltzmann Q-learning on a 7x7 maze with the paper's rules, recency kept by
// touching every (s,a) each step.
namespace naive {
const char* const kMaze[7] = {"......G", ".......", ".......", "#.#####", ".......", ".......", "...S..."};
bool open(int r, int c) { return r >= 0 && r < 7 && c >= 0 && c < 7 && kMaze[r][c] != '#'; }
long run(bool rbe, long budget) {
  const int dr[4] = {-1, 1, 0, 0}, dc[4] = {0, 0, -1, 1};
  std::mt19937_64 rng(7);
  auto U = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<double> Q(196), R(196, 0.0);
  for (auto& q : Q) q = U();
  double T = 9;
  long steps = 0;
  while (steps < budget) {
    int r = 6, c = 3;
    for (int st = 0; st < 5000 && steps < budget; ++st) {
      const auto s = static_cast<std::size_t>(r * 7 + c);
      double qp[4], mx = -1e300, w[4], sum = 0;
      for (std::size_t a = 0; a < 4; a++) {
        qp[a] = Q[s * 4 + a] + (rbe ? 1e-3 * R[s * 4 + a] : 0);
        mx = std::max(mx, qp[a]);
      }
      for (std::size_t a = 0; a < 4; a++) {
        w[a] = std::exp((qp[a] - mx) / T);
        sum += w[a];
      }
      double u = U() * sum;
      std::size_t a = 0;
      while (a < 3 && u > w[a]) {
        u -= w[a];
        a++;
      }
      if (rbe) {
        for (auto& x : R) x += 1;
        R[s * 4 + a] = 0;
      }
      T = std::max(0.05, T * 0.9);
      ++steps;
      int nr = r + dr[a], nc = c + dc[a];
      double target;
      bool goal = false;
      if (!open(nr, nc)) {
        target = -2 + 0.999 * *std::max_element(&Q[s * 4], &Q[s * 4] + 4);
        nr = r;
        nc = c;
      } else if (kMaze[nr][nc] == 'G') {
        target = 10;
        goal = true;
      } else {
        const auto s2 = static_cast<std::size_t>(nr * 7 + nc);
        target = 0.999 * *std::max_element(&Q[s2 * 4], &Q[s2 * 4] + 4);
      }
      Q[s * 4 + a] = target;
      r = nr;
      c = nc;
      if (goal) break;
    }
    if (rbe)
      for (auto& x : R) x *= 0.8;
  }
  return steps;
}
}  // namespace naive

void naiveLoop(benchmark::State& state, bool rbe) {
  const long budget = 20'000'000;  // run-naive-loop's default
  long steps = 0;
  for (auto _ : state) steps += naive::run(rbe, budget);
  state.SetItemsProcessed(steps);
}
// ---------------------------------------------------------------------------------------------

// P4: runSeeds as the run command calls it; wall time, so the threads count.
void sweep(benchmark::State& state, const std::string& sc, const std::string& agent, std::uint64_t seeds) {
  const Loaded& l = loaded(sc, agent);
  const int threads = static_cast<int>(state.range(0));
  std::int64_t steps = 0;
  for (auto _ : state) {
    const auto results = runSeeds(l.scenario, l.config.agent, l.config.rootSeed, {0, seeds - 1}, threads);
    for (const auto& r : results) steps += stepsOf(r.epochs);
  }
  state.SetItemsProcessed(steps);
}

void figure4(benchmark::State& state) {
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::int64_t steps = 0;
  for (auto _ : state) {
    for (const char* agent : {"dae", "rbe"}) {
      const Loaded& l = loaded("S1", agent);
      const auto results = runSeeds(l.scenario, l.config.agent, l.config.rootSeed, {0, 999}, threads);
      for (const auto& r : results) steps += stepsOf(r.epochs);
    }
  }
  state.SetItemsProcessed(steps);
  state.counters["threads"] = threads;
}

// ---------------------------------------------------------------------------------------------
// Issue 15 item 4: the cost of a step as the maze grows. Each side's triple 0 is generated and
// written once to a temporary folder; the presets run S1 on it with the study's scaled protocol.
struct ScaleMaze {
  std::string dir;
  Maze m1;
  study::ScaledProtocol protocol;
};
const ScaleMaze& scaleMaze(int side) {
  static std::map<int, ScaleMaze> cache;
  auto it = cache.find(side);
  if (it != cache.end()) return it->second;
  static const std::string root =
      (std::filesystem::temp_directory_path() / ("twofacets-bench-scale-" + std::to_string(getpid()))).string();
  const Plan figures = loadPlan(TWOFACETS_FIGURES_PLAN, TWOFACETS_SPEC_DIR);
  std::vector<std::pair<std::string, std::string>> after{{"S1", "M2"}, {"S2", "M3"}};
  const auto plan = study::loadScalePlan(TWOFACETS_SCALE_PLAN, figures, after);
  const auto generator = study::loadGeneratorSpec(TWOFACETS_SPEC_DIR);
  const MazeTriple t = generateSizedTriple(side, generator.params, plan.generatorSeed, 0);
  ScaleMaze sm{root + "/" + std::to_string(side), t.m1, study::scaledProtocol(plan.scaling, side)};
  study::writeTriple(sm.dir, t, 0, plan.generatorSeed);
  return cache.emplace(side, std::move(sm)).first->second;
}
std::vector<std::string> scaleSets(int side) {
  const ScaleMaze& sm = scaleMaze(side);
  return {"maze.before=" + sm.dir + "/M1.maze", "maze.after=" + sm.dir + "/M2.maze",
          "epoch.cap=" + std::to_string(sm.protocol.cap), "epoch.count=" + std::to_string(sm.protocol.epochs),
          "maze.change_epoch=" + std::to_string(sm.protocol.changeEpoch)};
}
void naiveOnMaze(benchmark::State& state, int side, bool rbe) {
  const ScaleMaze& sm = scaleMaze(side);
  // A tenth of run-naive-loop's default at 7x7, less in proportion to the cells above it: the
  // RBE loop's pass over every pair makes a 63x63 step about 80 times dearer.
  const long budget = 2'000'000L * 49 / sm.m1.size();
  long steps = 0;
  for (auto _ : state) steps += twofacets::naive::runOnMaze(sm.m1, rbe, budget, static_cast<long>(sm.protocol.cap));
  state.SetItemsProcessed(steps);
}
void cleanScaleMazes() {
  std::error_code ec;
  std::filesystem::remove_all(std::filesystem::temp_directory_path() / ("twofacets-bench-scale-" + std::to_string(getpid())),
                              ec);
}

void registerAll() {
  for (const int side : {7, 15, 31, 63}) {
    const std::string n = std::to_string(side);
    for (const char* agent : {"q_tmin0.05", "q_tmin1.5", "rbe", "dae", "rbdae", "dynaq_plus", "action_bonus"})
      benchmark::RegisterBenchmark(("scale/" + n + "/" + agent).c_str(),
                                   [side, agent](benchmark::State& st) { presetBenchmark(st, "S1", agent, scaleSets(side)); })
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.5);
    for (const bool rbe : {false, true})
      benchmark::RegisterBenchmark(("scale/" + n + (rbe ? "/naive_rbe" : "/naive_q")).c_str(),
                                   [side, rbe](benchmark::State& st) { naiveOnMaze(st, side, rbe); })
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.5);
  }
  for (const char* sc : {"S1", "S2"})
    for (const char* agent : {"q_tmin0.05", "q_tmin1.5", "q_tmin2", "rbe", "dae", "rbdae"})
      benchmark::RegisterBenchmark((std::string("preset/") + sc + "/" + agent).c_str(),
                                   [sc, agent](benchmark::State& st) { presetBenchmark(st, sc, agent); })
          ->Unit(benchmark::kMillisecond)
          ->MinTime(1.0);
  // The same presets with T starting at (and every detection resetting it to) the floor: no
  // step is in a temperature decay, so the gap to the preset is what the decay phases cost
  // (docs/performance.md, "What is left"). The runs differ from the presets' (more detections).
  for (const char* sc : {"S1", "S2"})
    for (const char* agent : {"q_tmin0.05", "rbe", "dae", "rbdae"}) {
      const std::vector<std::string> sets{"temperature.t0=" + shortest(loaded(sc, agent).config.agent.temperature.floor)};
      benchmark::RegisterBenchmark((std::string("at_floor/") + sc + "/" + agent).c_str(),
                                   [sc, agent, sets](benchmark::State& st) { presetBenchmark(st, sc, agent, sets); })
          ->Unit(benchmark::kMillisecond)
          ->MinTime(1.0);
    }
  // The textbook's learners (issue 14 item 5): environment steps a CPU second, planning
  // updates not counted as steps (the public Python figures count time steps the same way).
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> textbook{
      {"egreedy_q", "egreedy_q", {}},
      {"dynaq", "dynaq", {}},
      {"dynaq_n50", "dynaq", {"planning.steps=50"}},
      {"dynaq_plus", "dynaq_plus", {}},
      {"action_bonus", "action_bonus", {}}};
  for (const auto& [name, agent, sets] : textbook)
    benchmark::RegisterBenchmark(("textbook/blocking/" + name).c_str(),
                                 [agent = agent, sets = sets](benchmark::State& st) {
                                   presetBenchmark(st, "blocking", agent, sets);
                                 })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
  benchmark::RegisterBenchmark("env_floor", envFloor)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("naive/q", [](benchmark::State& st) { naiveLoop(st, false); })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("naive/rbe", [](benchmark::State& st) { naiveLoop(st, true); })
      ->Unit(benchmark::kMillisecond);
  for (const auto& [sc, agent, seeds] : {std::tuple{"S1", "q_tmin0.05", 40}, std::tuple{"S1", "rbe", 400}})
    benchmark::RegisterBenchmark((std::string("sweep/") + sc + "/" + agent).c_str(),
                                 [sc = sc, agent = agent, seeds = seeds](benchmark::State& st) {
                                   sweep(st, sc, agent, static_cast<std::uint64_t>(seeds));
                                 })
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("figure4/S1/dae+rbe", figure4)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
  registerAgentBenchmarks();  // issue 24: the agent protocol
}

}  // namespace
}  // namespace twofacets

int main(int argc, char** argv) {
  twofacets::registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  twofacets::cleanScaleMazes();
  return 0;
}
