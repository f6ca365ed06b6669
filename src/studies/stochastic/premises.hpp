#pragma once
// The premise of the stochastic study's false-alarm cost (spec/algorithms.md Y5, issue 23):
// "agent minus twin" is the cost of the detector only when the twin is the same agent without
// its detector.
#include <string>

#include "studies/point.hpp"

namespace twofacets::study {

// "" when `twin` resolves to `agent` with every key but the detector's equal (on the scenario of
// a pair of ctx.plan that runs `agent`); else the first key that differs, with both values
// ("recency.enabled: true for rbdae, false for q_tmin0.05").
std::string twinDifference(const StudyContext& ctx, const std::string& agent, const std::string& twin);

}  // namespace twofacets::study
