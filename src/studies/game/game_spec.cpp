#include "studies/game/game_spec.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "config/params.hpp"
#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "io/toml_table.hpp"
#include "studies/game/premises.hpp"

namespace twofacets::game {
namespace {


// Above this the per-seed records of a study (one byte per round and action) stop being small.
constexpr long long kMaxRounds = 1'000'000;

// A table of the file, or a one-line error at `at`.
TomlTable tableAt(const TomlTable& parent, const std::string& key, const std::string& what) {
  const toml::value& v = parent.get(key);
  if (!v.is_table()) parent.fail(v, "'" + key + "' must be a table");
  return TomlTable{v, parent.file, what};
}

// A payoff's bound, as a scenario's rewards (reward.goal, reward.move): the study sums payoffs
// over up to kMaxRounds rounds and the tests square the sums' spreads, which stay finite
// below it (1e6 x 1e6 rounds = 1e12, its square 1e24, squared again in Welch's degrees of
// freedom 1e48); 1e100 made them -nan.
constexpr double kMaxPayoff = 1e6;

// A row of exactly kGameActions finite numbers (each at its own file:line:col).
std::array<double, kGameActions> row(const TomlTable& t, const toml::value& v, const std::string& what) {
  if (!v.is_array() || v.as_array().size() != static_cast<std::size_t>(kGameActions))
    t.fail(v, what + " must be an array of " + std::to_string(kGameActions) + " numbers (one per action)");
  std::array<double, kGameActions> out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    const toml::value& x = v.as_array()[i];
    if (x.is_floating()) out[i] = x.as_floating();
    else if (x.is_integer()) out[i] = static_cast<double>(x.as_integer());
    else t.fail(x, what + ": element " + std::to_string(i + 1) + " must be a number");
    if (!std::isfinite(out[i])) t.fail(x, what + ": element " + std::to_string(i + 1) + " must be finite");
  }
  return out;
}

}  // namespace

RecoordinationBasis parseRecoordinationBasis(const std::string& s) {
  if (s == "action") return RecoordinationBasis::Action;
  if (s == "greedy") return RecoordinationBasis::Greedy;
  throw std::invalid_argument("expected action or greedy");
}

const char* toString(RecoordinationBasis b) { return b == RecoordinationBasis::Action ? "action" : "greedy"; }

const Segment& GameSpec::segmentOf(long long round) const {
  for (std::size_t i = segments.size(); i-- > 0;)
    if (segments[i].fromRound <= round) return segments[i];
  return segments.front();
}

GameSpec loadGame(const std::string& path) {
  const toml::value root = parseTomlFile(path, "--game " + path + ": cannot open file");
  const TomlTable top{root, path, "the game file"};
  top.allowOnly({"game", "opponent", "recoordination", "agent"});
  GameSpec g;
  g.path = path;
  g.sha256 = sha256File(path, kSpecFileLimit);
  g.name = std::filesystem::path(path).stem().string();
  if (const std::string why = nameProblem(g.name); !why.empty())
    throw InputError("--game " + path + ": the game's " + why + " (spec/algorithms.md R1)");

  const TomlTable game = tableAt(top, "game", "[game]");
  game.allowOnly({"rounds", "payoff", "epoch_rounds"});
  g.rounds = game.integer("rounds", 2, kMaxRounds);
  g.epochRounds = game.integer("epoch_rounds", 0, g.rounds);
  const toml::value& payoff = game.get("payoff");
  if (!payoff.is_array() || payoff.as_array().size() != static_cast<std::size_t>(kGameActions))
    game.fail(payoff, "payoff must be a 2 x 2 matrix: an array of 2 rows (the learner's actions) of 2 numbers");
  for (std::size_t a = 0; a < g.payoff.size(); ++a) {
    const std::string what = "payoff row " + std::to_string(a + 1);
    g.payoff[a] = row(game, payoff.as_array()[a], what);
    for (std::size_t b = 0; b < g.payoff[a].size(); ++b)
      if (std::fabs(g.payoff[a][b]) > kMaxPayoff)
        game.fail(payoff.as_array()[a].as_array()[b], what + ": element " + std::to_string(b + 1) +
                                                          " must lie in [-1e6, 1e6] (sums over the rounds and their "
                                                          "squares must stay finite)");
  }

  const TomlTable opp = tableAt(top, "opponent", "[opponent]");
  opp.allowOnly({"strategies", "switch_rounds"});
  const toml::value& strategies = opp.get("strategies");
  const toml::value& switches = opp.get("switch_rounds");
  if (!strategies.is_array() || strategies.as_array().empty())
    opp.fail(strategies, "strategies must be a non-empty array of mixed strategies [p0, p1]");
  if (!switches.is_array()) opp.fail(switches, "switch_rounds must be an array of rounds");
  const auto& st = strategies.as_array();
  const auto& sw = switches.as_array();
  if (sw.size() + 1 != st.size())
    opp.fail(switches, "switch_rounds must hold one round fewer than strategies (" + std::to_string(st.size()) +
                           " strategies, " + std::to_string(sw.size()) + " switch rounds)");
  long long from = 1;
  for (std::size_t i = 0; i < st.size(); ++i) {
    Segment s;
    const std::string what = "strategy " + std::to_string(i + 1);
    s.strategy = row(opp, st[i], what);
    for (std::size_t b = 0; b < s.strategy.size(); ++b)
      if (!(s.strategy[b] >= 0.0 && s.strategy[b] <= 1.0))
        opp.fail(st[i].as_array()[b], what + ": a probability must lie in [0, 1]");
    // Exact to rounding: probabilities written in decimal need not sum to 1 in binary.
    if (std::fabs(s.strategy[0] + s.strategy[1] - 1.0) > 1e-12) opp.fail(st[i], what + ": the probabilities must sum to 1");
    if (i > 0) {
      const toml::value& r = sw[i - 1];
      if (!r.is_integer()) opp.fail(r, "a switch round must be a whole number");
      const long long round = r.as_integer();
      if (round <= from || round > g.rounds)
        opp.fail(r, "switch round " + std::to_string(round) + " must be after the previous one (" + std::to_string(from) +
                        ") and at most game.rounds (" + std::to_string(g.rounds) + ")");
      g.segments.back().lastRound = round - 1;
      from = round;
      s.where = tomlWhere(r, path);
    }
    s.fromRound = from;
    s.lastRound = g.rounds;
    // W7 measures re-coordination against the best response: it must be one action.
    std::array<double, kGameActions> expected{};
    for (std::size_t a = 0; a < expected.size(); ++a)
      expected[a] = g.payoff[a][0] * s.strategy[0] + g.payoff[a][1] * s.strategy[1];
    if (expected[0] == expected[1])
      opp.fail(st[i], what + ": both actions have the same expected payoff against it, so re-coordination (W7) is undefined");
    s.bestResponse = expected[0] > expected[1] ? 0 : 1;
    g.segments.push_back(s);
  }

  checkGamePremises(g, game, opp);

  const TomlTable rec = tableAt(top, "recoordination", "[recoordination]");
  rec.allowOnly({"run", "basis"});
  g.recoordinationRun = static_cast<int>(rec.integer("run", 1, 1'000'000));
  try {
    g.basis = parseRecoordinationBasis(rec.text("basis"));
  } catch (const std::invalid_argument& e) {
    rec.fail(rec.get("basis"), std::string("basis: ") + e.what());
  }
  if (top.has("agent")) {
    const toml::value& agent = top.get("agent");
    if (!agent.is_table()) top.fail(agent, "'agent' must be a table of agent keys");
    g.agentOverlay = Settings::fromTable(agent, path);
  }
  return g;
}

}  // namespace twofacets::game
