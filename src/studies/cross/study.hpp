#pragma once
// The cross-comparison (reproduce/cross.toml, issue 14 item 3): the paper's claims on S1 and S2
// with a textbook learner in the place of RBE, DAE or RB-DAE, as one family of their own.
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "io/csv_table.hpp"

namespace twofacets::study {

struct CrossPlan {
  std::string file, sha256;
  std::vector<std::string> scenarios;  // the scenarios whose claims are substituted
  std::vector<std::string> learners;   // presets of spec/agents
  std::vector<std::string> standFor;  // the paper's agents a learner replaces
};

// Unknown keys, presets not in specDir/agents, an empty or repeated list: InputError at file:line:col.
CrossPlan loadCrossPlan(const std::string& path, const std::string& specDir);

// One substituted claim per (claim on a plan scenario naming a standFor agent, named agent, learner), in
// the claims file's order; id "C7:dae=dynaq_plus", the statement prefixed with the swap.
// An empty result (no claim names a standFor agent) is an InputError naming the plan.
claims::ClaimsFile crossClaims(const claims::ClaimsFile& paper, const CrossPlan& plan);

// The report's table: a row per (claim, replaced agent), the paper agent's verdict from
// claims.csv and each learner's from cross.csv, with the effect and its interval.
std::string crossTableTex(const CrossPlan& plan, const twofacets::CsvTable& paperVerdicts, const twofacets::CsvTable& cross);

}  // namespace twofacets::study
