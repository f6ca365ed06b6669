#pragma once
// What the plan targets (fuzz/toml_targets.cpp, fuzz/plan_targets.cpp) check a plan against:
// the project's small test plans, read once, and the seed ranges' bounds.
#include <string>

#include "fuzz/where.hpp"
#include "run/plan.hpp"
#include "run/sweep.hpp"
#include "studies/point.hpp"

namespace twofacets::fuzz {

inline bool validRange(SeedRange r) { return r.first <= r.last && r.last - r.first < kMaxSeeds; }

// A study's context on tests/data/plans/PLAN with the project's spec.
inline study::StudyContext testPlanContext(const std::string& plan) {
  study::StudyContext c;
  c.specDir = specDir();
  c.plan = loadPlan(testDataDir() + "/plans/" + plan, c.specDir);
  return c;
}

// The test plan's two pairs, not the figures' ten: every reading resolves every pair, and with
// ten the real sensitivity.toml takes longer than the fuzzer's -timeout under ASan.
inline const study::StudyContext& studyContext() {
  static const study::StudyContext ctx = testPlanContext("tiny.toml");
  return ctx;
}

// The stochastic test plan: q_tmin0.05, dae, rbe and rbdae on S1 and S2 in four pairs, the
// detecting agents and their twins (the stochastic plan) and the mechanism plan's floor agents.
inline const study::StudyContext& slipContext() {
  static const study::StudyContext ctx = testPlanContext("slip.toml");
  return ctx;
}

}  // namespace twofacets::fuzz
