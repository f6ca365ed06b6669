#include "studies/game/tex.hpp"

#include <algorithm>
#include <limits>

#include <nlohmann/json.hpp>

#include "claims/report.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "stats/descriptive.hpp"
#include "io/csv_table.hpp"
#include "io/gnuplot.hpp"
#include "io/latex.hpp"

namespace twofacets::game {
namespace {

using tex::define;
using tex::number;

// A study file's body, its seal checked and equal to the manifest's record of it.
std::string checkedBody(const std::string& dir, const std::string& name, const nlohmann::ordered_json& manifest) {
  const std::string path = dir + "/" + name;
  const std::string text = readFileText(path);
  const Unsealed u = unsealCsv(text, path);
  const auto& outputs = manifest.at("outputs");
  if (!outputs.contains(name)) throw InputError(path + ": the study's manifest.json does not record it");
  const auto& rec = outputs.at(name);
  if (rec.at("lines").get<std::uint64_t>() != u.seal.lines || rec.at("inputs").get<std::string>() != u.seal.inputs ||
      rec.at("sha256").get<std::string>() != u.seal.sha256)
    throw InputError(path + ": its seal is not the one manifest.json records (a file of another run)");
  return std::string(u.body);
}

std::string letter(std::size_t k) { return std::string(1, static_cast<char>('a' + k)); }

}  // namespace

std::map<std::string, std::string> gameTexFiles(const GamePlan& plan, const std::string& resultsDir,
                                                const std::map<std::string, std::string>& legends,
                                                const std::string& legendsFile) {
  const std::string manifestPath = resultsDir + "/manifest.json";
  nlohmann::ordered_json manifest;
  try {
    manifest = unsealJson(readFileText(manifestPath), manifestPath);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(manifestPath + ": " + e.what());
  }
  try {
    if (manifest.at("game").get<std::string>() != plan.game.name)
      throw InputError(manifestPath + ": a study of game '" + manifest.at("game").get<std::string>() + "', not '" +
                       plan.game.name + "'");
    const std::string seedsBody = checkedBody(resultsDir, "seeds.csv", manifest);
    const std::string claimsBody = checkedBody(resultsDir, "claims.csv", manifest);
    checkedBody(resultsDir, "rounds.csv", manifest);
    std::string out = tex::header("twofacets game tex", manifest.at("inputs").get<std::string>());
    const auto& seeds = manifest.at("seeds");
    out += define("game", "seeds", std::to_string(seeds.at("first").get<std::uint64_t>()) + "--" +
                                       std::to_string(seeds.at("last").get<std::uint64_t>()));
    out += define("game", "seedcount", std::to_string(seeds.at("count").get<std::uint64_t>()));
    out += define("game", "rounds", std::to_string(plan.game.rounds));
    out += define("game", "switches", std::to_string(plan.game.segments.size() - 1));
    out += define("game", "run", std::to_string(plan.game.recoordinationRun));
    out += define("game", "basis", toString(plan.game.basis));
    std::string switchList;
    for (std::size_t j = 1; j < plan.game.segments.size(); ++j)
      switchList += (switchList.empty() ? "" : ", ") + std::to_string(plan.game.segments[j].fromRound);
    out += define("game", "switch-rounds", switchList);
    // The game's data the text describes: the opponent's first strategy's larger probability,
    // the length of the segment after the first switch (a censored switch counts it), and the
    // agent keys the game sets (A22).
    const auto& opening = plan.game.segments.front().strategy;
    out += define("game", "major", number(std::max(opening[0], opening[1])));
    const Segment& second = plan.game.segments[plan.game.segments.size() > 1 ? 1 : 0];
    out += define("game", "segment", std::to_string(second.lastRound - second.fromRound + 1));
    for (const char* key : {"learning.gamma", "learning.rate_decay", "learning.rate_floor"}) {
      const std::string name = std::string(key).substr(9);  // after "learning."
      out += define("game", name, plan.game.agentOverlay.has(key) ? number(plan.game.agentOverlay.number(key))
                                                                   : std::string("the preset's"));
    }

    // Per agent, from seeds.csv: mean re-coordination over the switches, the share censored,
    // the payoff of the first segment, detections per seed.
    const CsvTable seedRows = csvTableOf(seedsBody, resultsDir + "/seeds.csv");
    seedRows.expectHeader(kSeedsHeader, "the game's seeds table");
    for (const auto& agent : plan.agents) {
      std::vector<double> rec, first;
      double censored = 0, detections = 0;
      std::size_t switches = 0, seedsSeen = 0;
      for (std::size_t r = 0; r < seedRows.rows.size(); ++r) {
        if (seedRows.text(r, "agent") != agent) continue;
        detections += seedRows.number(r, "detections");
        if (seedRows.whole(r, "segment") == 1) {
          first.push_back(seedRows.number(r, "payoff_mean"));
          ++seedsSeen;
        } else {
          rec.push_back(seedRows.number(r, "recoordination"));
          censored += seedRows.number(r, "censored");
          ++switches;
        }
      }
      if (first.empty() || rec.empty()) throw InputError(resultsDir + "/seeds.csv: no rows of agent '" + agent + "'");
      out += define("game", agent + "-recoord", number(stats::mean(rec)));
      out += define("game", agent + "-recoord-median", number(stats::median(rec)));
      out += define("game", agent + "-censored", number(100.0 * censored / static_cast<double>(switches), 2));
      out += define("game", agent + "-payoff1", number(stats::mean(first)));
      out += define("game", agent + "-detections", number(detections / static_cast<double>(seedsSeen)));
    }

    // The claims: verdict, effect and interval, adjusted p, power, MDE; and the table's rows.
    const CsvTable claimRows = csvTableOf(claimsBody, resultsDir + "/claims.csv");
    claimRows.expectHeader(claims::kClaimsHeader, "a claims table");
    // Blank cells (not computed: power and MDE of a claim not estimable) print as "--".
    auto num = [&](std::size_t r, const char* name) {
      return claimRows.text(r, name).empty() ? std::numeric_limits<double>::quiet_NaN() : claimRows.number(r, name);
    };
    std::string table;
    for (std::size_t r = 0; r < claimRows.rows.size(); ++r) {
      const std::string& id = claimRows.text(r, "claim");
      std::string verdict = claimRows.text(r, "verdict");
      for (char& c : verdict)
        if (c == '_') c = ' ';
      const double effect = num(r, "effect"), low = num(r, "ci_low"), high = num(r, "ci_high"),
                   p = claimRows.number(r, "p_adjusted"), power = num(r, "power"), mde = num(r, "mde");
      out += define("game", id + "-verdict", verdict);
      out += define("game", id + "-effect", number(effect));
      std::string ci = "[";  // appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that
      ci += number(low) + ", " + number(high) + "]";
      out += define("game", id + "-ci", ci);
      out += define("game", id + "-p", tex::pValue(p));
      out += define("game", id + "-power", number(power, 2));
      out += define("game", id + "-mde", number(mde));
      table += tex::escape(id) + " & " + tex::escape(claimRows.text(r, "statement")) + " & " + number(effect) + " [" +
               number(low) + ", " + number(high) + "] & " + tex::pValue(p) + " & " + number(power, 2) + " & " +
               number(mde) + " & " + tex::escape(verdict) + " \\\\\n";
    }
    std::map<std::string, std::string> files;
    files["game.tex"] = out;
    files["game-claims-table.tex"] = tex::header("twofacets game tex", manifest.at("inputs").get<std::string>()) + table;
    for (std::size_t k = 0; k < plan.panels.size(); ++k) {
      std::string gp = "# Written by twofacets game tex from " + plan.path + ": panel " + letter(k) + "\n";
      gp += "rounds = " + std::to_string(plan.game.rounds) + "\nn = " + std::to_string(plan.panels[k].size()) + "\n";
      std::string spaced;  // gnuplot's words()
      for (std::size_t j = 1; j < plan.game.segments.size(); ++j) {
        spaced += ' ';
        spaced += std::to_string(plan.game.segments[j].fromRound);
      }
      gp += "switches = " + gnuplotString(spaced) + "\n";
      for (std::size_t i = 0; i < plan.panels[k].size(); ++i) {
        const std::string& agent = plan.panels[k][i];
        const auto it = legends.find(agent);
        if (it == legends.end()) throw InputError(legendsFile + ": no legend for agent '" + agent + "' of the game's figure");
        gp += "agent" + std::to_string(i + 1) + " = " + gnuplotString(agent) + "\nlabel" + std::to_string(i + 1) + " = " +
              gnuplotString(it->second) + "\n";
      }
      files["fig/game-" + letter(k) + ".gp"] = gp;
    }
    return files;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(manifestPath + ": " + e.what());
  }
}

}  // namespace twofacets::game
