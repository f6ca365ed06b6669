#pragma once
// The scale study (issue 15 item 3) for the report: scale.tex (\tfdef{scale}{...}: the verdicts,
// the scaled protocol and the runs of every side), scale-table.tex (the claims' rows) and
// fig/scale-panels.gp (the figure's agents, labels and data, from the sealed summary.csv).
#include <map>
#include <string>

#include "io/staged_files.hpp"
#include "run/plan.hpp"
#include "studies/scale/plan.hpp"

namespace twofacets::study {

// From the study folder's claims.csv and summary.csv; `legends` maps presets to labels.
Files scaleTex(const ScalePlan& plan, const Plan& figures, const std::map<std::string, std::string>& legends,
               const std::string& legendsFile, const std::string& study);

}  // namespace twofacets::study
