#include "studies/game/study.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "claims/parallel.hpp"
#include "claims/report.hpp"
#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "studies/game/play.hpp"
#include "io/number.hpp"
#include "studies/game/premises.hpp"
#include "stats/descriptive.hpp"
#include "stats/holm.hpp"
#include "studies/plan_fields.hpp"
#include "io/manifest.hpp"

namespace twofacets::game {
namespace {

namespace fs = std::filesystem;

std::string besidePlan(const std::string& plan, const std::string& relative) {
  const fs::path p(relative);
  return p.is_absolute() ? relative : (fs::path(plan).parent_path() / p).lexically_normal().string();
}

GameClaimsFile loadGameClaims(const std::string& path, const GameSpec& game, const std::vector<std::string>& agents,
                              const std::string& openError) {
  const toml::value root = parseTomlFile(path, openError);
  const TomlTable top{root, path, "the game's claims file"};
  top.allowOnly({"family", "claim"});
  GameClaimsFile f;
  f.path = path;
  f.sha256 = sha256File(path, kSpecFileLimit);
  const toml::value& fam = top.get("family");
  if (!fam.is_table()) top.fail(fam, "'family' must be a table");
  const TomlTable ft{fam, path, "[family]"};
  ft.allowOnly({"alpha", "bootstrap", "confidence"});
  f.family.alpha = ft.number("alpha", 1e-12, 0.5);
  f.family.bootstrap = static_cast<std::uint64_t>(ft.integer("bootstrap", 100, 1'000'000));
  f.family.confidence = ft.number("confidence", 0.5, 0.999999);
  std::set<std::string> ids;
  const auto claims = top.tables("claim");
  if (claims.empty()) top.fail(root, "the game's claims file has no [[claim]]");
  for (const toml::value* cv : claims) {
    const TomlTable t{*cv, path, "[[claim]]"};
    t.allowOnly({"id", "statement", "reason", "metric", "segments", "rounds", "agents", "direction", "test", "min_effect"});
    GameClaim g;
    claims::Claim& c = g.claim;
    c.id = t.text("id");
    if (!isFileNameSafe(c.id)) t.fail(t.get("id"), "id '" + c.id + "' must be letters, digits, '.', '_' or '-'");
    if (!ids.insert(c.id).second) t.fail(t.get("id"), "claim id '" + c.id + "' is used twice");
    c.where = tomlWhere(*cv, path);
    c.statement = t.text("statement");
    c.testReason = t.text("reason");
    c.family = kGameFamily;
    c.scenario = game.name;
    c.kind = claims::Kind::compare;
    for (const auto& [name, at] : t.texts("agents", false)) {
      if (std::find(agents.begin(), agents.end(), name) == agents.end())
        t.fail(*at, "agent '" + name + "' is not one of the plan's agents");
      c.agents.push_back(name);
    }
    if (c.agents.size() != 2 || c.agents[0] == c.agents[1])
      t.fail(t.get("agents"), "a game claim compares two different agents");
    const std::string direction = t.text("direction");
    if (direction != "greater" && direction != "less") t.fail(t.get("direction"), "direction must be \"greater\" or \"less\"");
    c.direction = direction == "greater" ? claims::Direction::greater : claims::Direction::less;
    const std::string test = t.text("test");
    if (test != "welch" && test != "mann-whitney") t.fail(t.get("test"), "test must be \"welch\" or \"mann-whitney\"");
    c.test = test == "welch" ? claims::Test::welch : claims::Test::mannWhitney;
    c.minEffect = t.number("min_effect", 0.0, 1e9);
    const std::string metric = t.text("metric");
    if (metric == "recoordination") {
      g.metric = GameMetric::Recoordination;
      if (t.has("rounds")) t.fail(t.get("rounds"), "a recoordination claim takes segments, not rounds");
      const toml::value& segs = t.get("segments");
      if (!segs.is_array() || segs.as_array().empty()) t.fail(segs, "segments must be a non-empty array of segment numbers");
      for (const auto& s : segs.as_array()) {
        if (!s.is_integer() || s.as_integer() < 2 || s.as_integer() > static_cast<std::int64_t>(game.segments.size()))
          t.fail(s, "a segment must be a whole number from 2 (the first switch) to " + std::to_string(game.segments.size()));
        g.segments.push_back(static_cast<int>(s.as_integer()));
      }
    } else if (metric == "payoff") {
      g.metric = GameMetric::Payoff;
      if (t.has("segments")) t.fail(t.get("segments"), "a payoff claim takes rounds, not segments");
      const toml::value& w = t.get("rounds");
      if (!w.is_array() || w.as_array().size() != 2 || !w.as_array()[0].is_integer() || !w.as_array()[1].is_integer())
        t.fail(w, "rounds must be [first, last], whole numbers");
      g.first = w.as_array()[0].as_integer();
      g.last = w.as_array()[1].as_integer();
      if (g.first < 1 || g.last < g.first || g.last > game.rounds)
        t.fail(w, "rounds must satisfy 1 <= first <= last <= game.rounds (" + std::to_string(game.rounds) + ")");
    } else {
      t.fail(t.get("metric"), "metric must be \"recoordination\" or \"payoff\"");
    }
    checkClaimPremises(g, game, t);
    f.claims.push_back(std::move(g));
  }
  return f;
}

double claimValue(const GameClaim& c, const GameSpec& game, std::span<const Round> rounds,
                  const std::vector<SegmentSummary>& segments) {
  if (c.metric == GameMetric::Payoff) return meanPayoff(game, rounds, c.first, c.last);
  double sum = 0;
  for (const int s : c.segments) sum += static_cast<double>(segments[static_cast<std::size_t>(s - 1)].recoordination.rounds);
  return sum / static_cast<double>(c.segments.size());
}

// mean +- t_{0.975, n-1} s / sqrt(n) over the seeds' values of one round.
void band(std::span<const double> v, double t, double& mean, double& low, double& high) {
  mean = stats::mean(v);
  const double half = t * std::sqrt(stats::sampleVariance(v) / static_cast<double>(v.size()));
  low = mean - half;
  high = mean + half;
}

std::string resultsInputs(const GamePlan& plan, const std::vector<AgentResult>& results, const StudyOptions& o,
                          SeedRange seeds) {
  InputsHash h;
  h.add("format", "twofacets game v1").add("plan_sha256", plan.sha256).add("game_sha256", plan.game.sha256);
  h.add("claims_sha256", plan.claims.sha256).add("root_seed", std::to_string(o.rootSeed));
  h.add("seeds", std::to_string(seeds.first) + "-" + std::to_string(seeds.last));
  for (const auto& r : results)
    for (const auto& [k, v] : r.agent.layer.settings.resolved()) h.add("agent." + r.agent.name + "." + k, v);
  return h.hex();
}

}  // namespace

GamePlan loadGamePlan(const std::string& path, const std::string& specDir) {
  const toml::value root = parseTomlFile(path, "--plan " + path + ": cannot open file");
  const TomlTable t{root, path, "the game plan"};
  t.allowOnly({"game", "claims", "agents", "seeds", "test_seeds", "panels"});
  GamePlan plan;
  plan.path = path;
  plan.sha256 = sha256File(path, kSpecFileLimit);
  plan.seeds = t.seedRange("seeds");
  plan.testSeeds = t.seedRange("test_seeds");
  if (plan.seeds.count() < 2) t.fail(t.get("seeds"), "seeds must hold at least 2 seeds (the bands are over seeds)");
  if (plan.testSeeds.count() < 2) t.fail(t.get("test_seeds"), "test_seeds must hold at least 2 seeds");
  const std::string gamePath = besidePlan(path, t.text("game"));
  try {
    plan.game = loadGame(gamePath);
  } catch (const InputError& e) {
    // A game file that cannot be opened is named at the plan's key; its own errors name itself.
    if (!fs::exists(gamePath)) t.fail(t.get("game"), "game file " + gamePath + " cannot be opened");
    throw;
  }
  std::set<std::string> seen;
  for (const auto& [name, at] : t.texts("agents", false)) {
    if (!seen.insert(name).second) t.fail(*at, "agent '" + name + "' is named twice");
    const auto known = knownNames(specDir + "/agents");
    if (std::find(known.begin(), known.end(), name) == known.end())
      t.fail(*at, "unknown agent '" + name + "' (not a preset of " + specDir + "/agents)");
    // Resolved now, so that a game key a preset lacks fails here, at the game file's line.
    try {
      resolveGameAgent(specDir, name, plan.game);
    } catch (const InputError& e) {
      if (std::string(e.what()).rfind(plan.game.path + ":", 0) == 0) throw;
      t.fail(*at, "agent '" + name + "': " + e.what());
    }
    plan.agents.push_back(name);
  }
  const toml::value& panels = t.get("panels");
  if (!panels.is_array() || panels.as_array().empty() || panels.as_array().size() > 26)
    t.fail(panels, "panels must be an array of 1 to 26 panels, each an array of agents");
  for (const auto& pv : panels.as_array()) {
    // report/style.gp has four line styles.
    if (!pv.is_array() || pv.as_array().empty() || pv.as_array().size() > 4)
      t.fail(pv, "a panel must be an array of 1 to 4 agents of the plan");
    std::vector<std::string> panel;
    for (const auto& a : pv.as_array()) {
      if (!a.is_string() || std::find(plan.agents.begin(), plan.agents.end(), a.as_string().str) == plan.agents.end())
        t.fail(a, "a panel's agent must be one of the plan's agents");
      panel.push_back(a.as_string().str);
    }
    plan.panels.push_back(std::move(panel));
  }
  const std::string claimsPath = besidePlan(path, t.text("claims"));
  plan.claims = loadGameClaims(claimsPath, plan.game, plan.agents,
                               tomlWhere(t.get("claims"), path) + ": claims file " + claimsPath + " cannot be opened");
  return plan;
}

GameAgent resolveGameAgent(const std::string& specDir, const std::string& name, const GameSpec& game) {
  GameAgent a{name, {}, loadAgentSettings(specDir, name, "agents")};
  a.layer.settings.overlay(game.agentOverlay);  // A22: the game's protocol, as a scenario's [agent] keys (P5)
  a.layer.files.push_back(game.path);
  a.params = agentFromSettings(a.layer.name, a.layer.settings);
  checkGameAgent(a.params);
  return a;
}

AgentResult playAgent(const GamePlan& plan, const GameAgent& agent, SeedRange seeds, const StudyOptions& options) {
  const GameSpec& game = plan.game;
  const std::size_t n = static_cast<std::size_t>(seeds.count());
  AgentResult out;
  out.agent = agent;
  out.segments.resize(n);
  out.claimValues.assign(plan.claims.claims.size(), std::vector<double>(n));
  std::vector<std::vector<Round>> rounds(n);
  claims::forEachIndex(n, options.threads, [&](std::size_t i) {
    const std::uint64_t seed = seeds.first + i;
    rounds[i] = playSeed(game, agent.params, makeStream(options.rootSeed, game.name, agent.name, seed),
                         opponentStream(options.rootSeed, game, seed));
    out.segments[i] = summariseSeed(game, rounds[i]);
    for (std::size_t c = 0; c < plan.claims.claims.size(); ++c)
      out.claimValues[c][i] = claimValue(plan.claims.claims[c], game, rounds[i], out.segments[i]);
  });
  for (std::size_t i = 0; i < n; ++i) out.seeds.push_back(seeds.first + i);
  const auto R = static_cast<std::size_t>(game.rounds);
  for (auto* v : {&out.payoffMean, &out.payoffLow, &out.payoffHigh, &out.coordMean, &out.coordLow, &out.coordHigh,
                  &out.detectionRate})
    v->resize(R);
  const double t = boost::math::quantile(boost::math::students_t(static_cast<double>(n - 1)), 0.975);
  std::vector<double> payoff(n), coord(n);
  for (std::size_t r = 0; r < R; ++r) {
    double detected = 0;
    for (std::size_t i = 0; i < n; ++i) {
      payoff[i] = payoffOf(game, rounds[i][r]);
      coord[i] = coordinated(rounds[i][r]) ? 1.0 : 0.0;
      detected += rounds[i][r].detected;
    }
    band(payoff, t, out.payoffMean[r], out.payoffLow[r], out.payoffHigh[r]);
    band(coord, t, out.coordMean[r], out.coordLow[r], out.coordHigh[r]);
    out.detectionRate[r] = detected / static_cast<double>(n);
  }
  return out;
}

claims::Evaluation evaluateGameClaims(const GamePlan& plan, const std::vector<AgentResult>& results,
                                      const StudyOptions& options, const std::string& seedsSha256) {
  claims::Evaluation ev;
  ev.file.path = plan.claims.path;
  ev.file.sha256 = plan.claims.sha256;
  ev.file.family = plan.claims.family;
  ev.resultsDir = "";
  ev.options.rootSeed = options.rootSeed;
  ev.options.powerReplicates = options.powerReplicates;
  ev.options.threads = options.threads;
  ev.inputHashes["seeds.csv"] = seedsSha256;
  const auto& list = plan.claims.claims;
  for (const auto& c : list) ev.file.claims.push_back(c.claim);
  ev.results.resize(list.size());
  claims::forEachIndex(list.size(), options.threads, [&](std::size_t k) {
    const GameClaim& c = list[k];
    std::vector<claims::GroupSummary> groups;
    for (const auto& name : c.claim.agents) {
      const auto it = std::find_if(results.begin(), results.end(), [&](const AgentResult& r) { return r.agent.name == name; });
      claims::GroupSummary g;
      g.agent = name;
      g.file = "seeds.csv";
      g.seeds = it->seeds;
      g.values = it->claimValues[k];
      g.mean = stats::mean(g.values);
      g.median = stats::median(g.values);
      g.iqm = stats::interquartileMean(g.values);
      groups.push_back(std::move(g));
    }
    ev.results[k] = claims::evaluateClaim(c.claim, std::move(groups), plan.claims.family, ev.options);
  });
  // Holm within the game's family (every claim of the file is of it), the verdicts, the power.
  claims::adjustWithinFamilies(ev.results, plan.claims.family, ev.options);
  return ev;
}

std::map<std::string, std::string> gameStudyFiles(const GamePlan& plan, const std::vector<AgentResult>& results,
                                                  const StudyOptions& options, SeedRange seeds,
                                                  const std::vector<std::string>& command, const std::string& specDir) {
  const std::string inputs = resultsInputs(plan, results, options, seeds);
  std::string rounds = std::string(kRoundsHeader) + "\n";
  std::string perSeed = std::string(kSeedsHeader) + "\n";
  for (const auto& r : results) {
    for (std::size_t i = 0; i < r.payoffMean.size(); ++i)
      rounds += r.agent.name + "," + std::to_string(i + 1) + "," + formatDouble(r.payoffMean[i]) + "," +
                formatDouble(r.payoffLow[i]) + "," + formatDouble(r.payoffHigh[i]) + "," + formatDouble(r.coordMean[i]) +
                "," + formatDouble(r.coordLow[i]) + "," + formatDouble(r.coordHigh[i]) + "," +
                formatDouble(r.detectionRate[i]) + "\n";
    for (std::size_t i = 0; i < r.seeds.size(); ++i)
      for (const auto& s : r.segments[i]) {
        const Segment& seg = plan.game.segments[static_cast<std::size_t>(s.segment - 1)];
        perSeed += r.agent.name + "," + std::to_string(r.seeds[i]) + "," + std::to_string(s.segment) + "," +
                   std::to_string(seg.fromRound) + "," + std::to_string(seg.lastRound) + "," +
                   std::to_string(seg.bestResponse) + "," + formatDouble(s.payoffMean) + "," +
                   formatDouble(s.coordinationRate) + "," + std::to_string(s.recoordination.rounds) + "," +
                   (s.recoordination.censored ? "1" : "0") + "," + std::to_string(s.detections) + "\n";
      }
  }
  std::map<std::string, std::string> files;
  files["rounds.csv"] = sealCsv(std::move(rounds), inputs);
  files["seeds.csv"] = sealCsv(std::move(perSeed), inputs);
  const claims::Evaluation ev = evaluateGameClaims(plan, results, options, sha256Hex(files["seeds.csv"]));
  files["claims.csv"] = claims::claimsCsv(ev);

  nlohmann::ordered_json m = manifestHead("twofacets game");
  m["command"] = command;
  m["plan"] = plan.path;
  m["name"] = "game";  // O11a: whose folder this is
  m["game"] = plan.game.name;
  m["root_seed"] = options.rootSeed;
  m["seeds"] = {{"first", seeds.first}, {"last", seeds.last}, {"count", seeds.count()}};
  m["stream"] = "learner: makeStream(root_seed, game, agent, seed) (R1); opponent: makeStream(root_seed, game, \"" +
                std::string(kOpponentStream) + "\", seed), the same for every agent (W2)";
  m["threads"] = options.threads;
  m["power_replicates"] = options.powerReplicates;
  nlohmann::ordered_json agents = nlohmann::ordered_json::object();
  std::set<std::string> files_read{plan.path, plan.game.path, plan.claims.path, specDir + "/run.toml"};
  for (const auto& r : results) {
    nlohmann::ordered_json params = nlohmann::ordered_json::object(), origins = nlohmann::ordered_json::object();
    for (const auto& [k, v] : r.agent.layer.settings.resolved()) {
      params[k] = v;
      origins[k] = r.agent.layer.settings.origin(k);
    }
    agents[r.agent.name] = {{"parameters", params}, {"origins", origins}};
    for (const auto& f : r.agent.layer.files) files_read.insert(f);
  }
  m["agents"] = agents;
  nlohmann::ordered_json hashes = nlohmann::ordered_json::object();
  for (const auto& f : files_read) hashes[f] = sha256File(f, kSpecFileLimit);
  m["spec_files_sha256"] = hashes;
  m["inputs"] = inputs;
  nlohmann::ordered_json outputs = nlohmann::ordered_json::object();
  for (const auto& [name, text] : files) {
    const Unsealed u = unsealCsv(text, name);
    outputs[name] = {{"lines", u.seal.lines}, {"inputs", u.seal.inputs}, {"sha256", u.seal.sha256}};
  }
  m["outputs"] = outputs;
  files["manifest.json"] = sealJson(std::move(m));
  return files;
}

}  // namespace twofacets::game
