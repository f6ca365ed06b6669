#pragma once
// The report's section on the coordination game (report/report.tex, "(2) the coordination
// game"): macros and the claims table from a study folder `twofacets game` wrote, every file
// checked against its seal and the manifest's record of it, and the figure's panel scripts.
#include <map>
#include <string>

#include "studies/game/study.hpp"

namespace twofacets::game {

// gen/game.tex (\tfdef{game}{...}), gen/game-claims-table.tex (the table's rows) and
// gen/fig/game-<letter>.gp (each panel's agents and legend labels, the rounds and switches), by
// path relative to gen/. `legends` maps presets to labels (report/legends.toml).
std::map<std::string, std::string> gameTexFiles(const GamePlan& plan, const std::string& resultsDir,
                                                const std::map<std::string, std::string>& legends,
                                                const std::string& legendsFile);

}  // namespace twofacets::game
