#include "studies/game/premises.hpp"

#include <set>

#include "io/number.hpp"

namespace twofacets::game {
namespace {

std::string strategyText(const Strategy& s) {
  std::string out = "[";  // appended, not "[" + ...: g++ 12 warns falsely (-Wrestrict) on that
  out += formatDouble(s[0]);
  out += ", ";
  out += formatDouble(s[1]);
  out += "]";
  return out;
}

std::string roundsText(const Segment& s) {
  return "rounds " + std::to_string(s.fromRound) + "-" + std::to_string(s.lastRound);
}

}  // namespace

void checkGamePremises(const GameSpec& g, const TomlTable& game, const TomlTable& opponent) {
  const auto& u = g.payoff;
  for (std::size_t a = 0; a < u.size(); ++a) {
    const std::size_t b = 1 - a;
    if (u[a][0] > u[b][0] && u[a][1] > u[b][1])
      game.fail(game.get("payoff"), "action " + std::to_string(a) + " strictly dominates action " + std::to_string(b) +
                                        " (row " + std::to_string(a + 1) + " is larger against both of the "
                                        "opponent's actions): the best response never depends on the opponent, so "
                                        "there is nothing to coordinate on (W7)");
  }
  const auto& strategies = opponent.get("strategies").as_array();
  for (std::size_t i = 1; i < g.segments.size(); ++i)
    if (g.segments[i].strategy == g.segments[i - 1].strategy)
      opponent.fail(strategies[i], "strategy " + std::to_string(i + 1) + " is strategy " + std::to_string(i) + " again (" +
                                       strategyText(g.segments[i].strategy) + "): the switch at round " +
                                       std::to_string(g.segments[i].fromRound) + " changes nothing");
}

void checkClaimPremises(const GameClaim& c, const GameSpec& g, const TomlTable& claim) {
  if (c.metric == GameMetric::Payoff) {
    const Segment& s = g.segmentOf(c.first);
    if (c.last > s.lastRound) {
      const Segment& next = g.segmentOf(s.lastRound + 1);
      claim.fail(claim.get("rounds"), "rounds " + std::to_string(c.first) + "-" + std::to_string(c.last) +
                                          " hold the opponent's switch at round " + std::to_string(next.fromRound) +
                                          " (" + next.where + "): a payoff claim is judged over rounds in which the "
                                          "opponent's strategy does not change (one segment: " + roundsText(s) + ")");
    }
    return;
  }
  const auto& values = claim.get("segments").as_array();
  std::set<int> seen;
  for (std::size_t i = 0; i < c.segments.size(); ++i) {
    const int j = c.segments[i];
    const Segment& s = g.segments.at(static_cast<std::size_t>(j - 1));
    const Segment& before = g.segments.at(static_cast<std::size_t>(j - 2));
    if (!seen.insert(j).second) claim.fail(values[i], "segment " + std::to_string(j) + " is listed twice");
    if (s.bestResponse == before.bestResponse)
      claim.fail(values[i], "segment " + std::to_string(j) + " (" + roundsText(s) + ", from the switch at " + s.where +
                                ") keeps the best response of segment " + std::to_string(j - 1) + " (action " +
                                std::to_string(s.bestResponse) + "): there is nothing to re-coordinate to (W7)");
    if (s.lastRound - s.fromRound + 1 < g.recoordinationRun)
      claim.fail(values[i], "segment " + std::to_string(j) + " (" + roundsText(s) + ") is shorter than " +
                                "recoordination.run (" + std::to_string(g.recoordinationRun) +
                                " rounds in a row): every re-coordination there would be censored (W7)");
  }
}

}  // namespace twofacets::game
