#pragma once
// What the report draws for the paper's figures, derived from the plan (reproduce/figures.toml)
// so the figure list, agents, legend order, panels and captions are written once:
//   plan.mk          the (scenario, agent) pairs and the panels, for Makefile.paper's rules;
//   figures.tex      one LaTeX figure per plan figure, its panels side by side;
//   figures-defs.tex what the mazes figure's caption says of each maze;
//   fig/<panel>.gp   the variables report/curves.gp draws one panel from;
//   fig/maze-<M>.dat and fig/mazes.gp  the mazes the plan's scenarios use, for report/mazes.gp.
#include <map>
#include <string>

#include "io/staged_files.hpp"
#include "run/plan.hpp"

namespace twofacets::tex {

// Panel names: "fig3" for a one-panel figure, "fig5-a", "fig5-b" for the panels of one with two.
std::string panelName(const PlanFigure& figure, std::size_t panel);

using twofacets::Files;  // the files to write, by path relative to the output folder

// `legends` maps agent presets to the paper's legend labels (LaTeX, report/legends.toml); a
// preset of the plan without a label is an InputError naming legendsFile.
Files figureFiles(const Plan& plan, const std::map<std::string, std::string>& legends,
                  const std::string& legendsFile, const std::string& specDir);

// report/legends.toml: a [legend] table of preset = "label".
std::map<std::string, std::string> readLegends(const std::string& path);

}  // namespace twofacets::tex
