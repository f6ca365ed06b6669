#pragma once
// Issue 15 item 3: the figures plan's agents on generated N x N mazes (G4-G6), the protocol
// scaled with the side (Y6), the adaptation measures per side and agent with bands, and the
// pre-registered claims of reproduce/scale.toml evaluated with the generated maze as the unit
// (each maze's runs summarised by their restricted mean, the agents paired by maze).
#include <cstdint>
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "studies/point.hpp"
#include "studies/robustness/plan.hpp"
#include "studies/scale/plan.hpp"

namespace twofacets::study {

// One run (triple, seed) of one pair: what runs.csv holds.
struct ScaleRun {
  int side = 0;
  std::uint64_t triple = 0;
  std::string scenario, agent;
  std::uint64_t seed = 0;
  int shortestBefore = 0, shortestAfter = 0;
  ScaleMeasure measure = ScaleMeasure::readaptEpochs;
  double epochsAfterChange = 0;  // Y6; censored at the epochs after the change + 1
  bool found = false;            // adapted (S1) or took the short cut (S2) within the epochs
  double finalStepsRatio = 0;    // mean steps of the final window / the new shortest path
  double finalErrorPerStep = 0;  // mean estimation error of the final window / the new shortest path
};

inline constexpr const char* kScaleRunsHeader =
    "side,triple,scenario,agent,seed,shortest_before,shortest_after,measure,epochs_after_change,found,"
    "final_steps_ratio,final_error_per_step";
inline constexpr const char* kScaleSummaryHeader = "side,scenario,agent,measure,runs,mean,low,high";

// Y6 on one seed's records: the measure of its scenario, the final window's means. For
// shortcut_epochs, `firstVisit` is the first epoch at or after the change in which the agent
// entered the cell M3 opened (0: never), which the records do not hold.
ScaleRun measureRun(const ScalePlan& plan, const ScaledProtocol& protocol, ScaleMeasure measure, int shortestBefore,
                    int shortestAfter, const SeedResult& result, int firstVisit = 0);

// One band of summary.csv: a mean with its 95% t interval over runs (epochs, ratios), or a share
// with its 95% Clopper-Pearson interval (found).
struct ScaleBand {
  int side = 0;
  std::string scenario, agent, measure;
  std::size_t runs = 0;
  double mean = 0, low = 0, high = 0;
};
std::vector<ScaleBand> scaleBands(const std::vector<ScaleRun>& runs);

// Issue 21 item 9: the scale claims' unit. One generated triple of a side, for one pair: the
// mean over its seeds of the epochs after the change (each censored at the epochs after the
// change + 1, so it is the restricted mean up to that horizon) and the share of its runs with
// the event (adapted, or took the short cut).
struct MazeUnit {
  std::uint64_t triple = 0;
  std::size_t runs = 0;
  double restrictedMean = 0;
  double eventShare = 0;
};
// The units of (side, scenario, agent), in triple order.
std::vector<MazeUnit> mazeUnits(const std::vector<ScaleRun>& runs, int side, const std::string& scenario,
                                const std::string& agent);

struct ScaleResult {
  std::vector<ScaleRun> runs;
  std::vector<ScaleBand> bands;
};

// For every side, triple k < mazes (test_mazes when `test`): OUT/mazes/<N>/<k>/*.maze and the
// point OUT/<N>/<k> (runs.csv, resumable like every study point), the side's seeds (test_seeds);
// then OUT/runs.csv, summary.csv, claims.csv (+ claims.json) and manifest.json.
ScaleResult runScale(const StudyContext& ctx, const ScalePlan& plan, const GeneratorSpec& generator,
                     const claims::Family& family, bool test, const std::string& out, const StudyReporter& reporter);

}  // namespace twofacets::study
