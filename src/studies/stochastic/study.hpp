#pragma once
// Issue 15 item 1 (spec/algorithms.md Y5): the claims family, the paper's Figure 8 and the
// detectors' false alarms in slippery mazes (E3), one point per slip probability of
// reproduce/stochastic.toml.
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "studies/point.hpp"
#include "studies/stochastic/plan.hpp"

namespace twofacets::study {

// Y5: one detecting agent in one scenario at one slip, over the quiet epochs.
struct AlarmRow {
  std::string point, slip, scenario, agent, twin;
  int seeds = 0;
  double alarmShare = 0, alarmLow = 0, alarmHigh = 0;  // epochs with a detection, mean over seeds, 95% t
  double detectionsPerEpoch = 0;
  double stepsAgent = 0, stepsTwin = 0;            // mean steps per quiet epoch
  double cost = 0, costLow = 0, costHigh = 0;      // stepsAgent - stepsTwin, 95% Welch interval
};

// The quiet-epoch summaries of one seed of one pair.
struct QuietSeed {
  double steps = 0;       // mean steps per epoch
  double alarmShare = 0;  // share of epochs with at least one detection
  double detections = 0;  // mean detections per epoch
};
QuietSeed quietSeed(const std::vector<EpochRecord>& epochs, const EpochRange& quiet);

// The row of `agent` against its twin from their seeds' summaries.
AlarmRow alarmRow(const std::vector<QuietSeed>& agent, const std::vector<QuietSeed>& twin);

struct SlipPoint {
  GridValue slip;
  std::string id;
  std::vector<ClaimRow> rows;
  VerdictCounts counts;
};

struct StochasticResult {
  std::vector<SlipPoint> points;
  std::vector<AlarmRow> alarms;
};

// OUT/<point> for every slip (each reused if present, claims.csv, alarms.csv and curves.csv in
// it), then OUT/table.csv, verdicts.csv, alarms.csv, curves.csv and manifest.json.
StochasticResult runStochastic(const StudyContext& ctx, const StochasticPlan& plan, const claims::ClaimsFile& claims,
                               const std::string& out, const StudyReporter& reporter);

inline constexpr const char* kSlipTableHeader = "point,slip,seeds,reproduced,not_reproduced,inconclusive";
inline constexpr const char* kAlarmHeader =
    "point,slip,scenario,agent,twin,seeds,alarm_share,alarm_low,alarm_high,detections_per_epoch,steps_agent,"
    "steps_twin,cost,cost_low,cost_high";
inline constexpr const char* kSlipCurvesHeader =
    "point,slip,scenario,agent,epoch,steps_mean,steps_low,steps_high,error_mean,error_low,error_high";

}  // namespace twofacets::study
