#pragma once
// The report's section on the textbook's changing mazes (report/report.tex), generated from the
// plan and the curves so that no number is typed in:
//   textbook.mk                the plan's pairs, seeds and pictures, for Makefile.paper's rules;
//   fig/textbook-<name>-<l>.gp the variables report/textbook.gp draws one panel from;
//   textbook.tex               \tfdef{tb}{...}: run counts, seeds, budgets and one generated
//                              paragraph per figure;
//   textbook-figure-<k>.tex    the body of the k-th figure (panels, caption, label), input by a
//                              figure environment of report.tex.
#include <map>
#include <string>
#include <vector>

#include "io/staged_files.hpp"
#include "studies/textbook/curves.hpp"
#include "studies/textbook/plan.hpp"

namespace twofacets::textbook {

using twofacets::Files;

// The picture of panel `panel` of `figure`: "textbook-<name>-a", "-b", ...
std::string pictureName(const TextbookFigure& figure, std::size_t panel);

// textbook.mk and fig/*.gp. `legends` maps presets to LaTeX labels (report/legends.toml); an agent
// a panel draws without a label is an InputError naming legendsFile.
Files textbookPlanFiles(const TextbookPlan& plan, const std::map<std::string, std::string>& legends,
                        const std::string& legendsFile);

// textbook.tex and textbook-figure-<k>.tex from the curves of every scenario of the plan
// (curves[scenario], agents in the plan's order, as readTextbookCurves returns them).
Files textbookTex(const TextbookPlan& plan, const std::map<std::string, std::vector<TextbookCurve>>& curves,
                  const std::map<std::string, std::string>& legends, const std::string& legendsFile);

}  // namespace twofacets::textbook
