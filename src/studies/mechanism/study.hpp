#pragma once
// Issue 13 item 3 (spec/algorithms.md Y3-Y4): the mechanism, measured. At every point of a grid
// over the temperature floor and gamma (reproduce/mechanism.toml) every pair of the figures plan
// is run probed (Y3), the whole claims family is counted, and per pair the steps over the
// maze's shortest path and the probe's numbers at the floor are tabled; the most paper-like
// point is run again on fresh, pre-declared seeds.
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "studies/mechanism/plan.hpp"
#include "studies/point.hpp"

namespace twofacets::study {

// One (point, scenario, agent, window): means over seeds x the window's epochs.
struct PairMechanism {
  std::string scenario, agent, agentFloor, window;  // window: "pre" or "post"
  int first = 0, last = 0;
  int probeSeeds = 0;              // the seeds the probe's numbers below come from (Y3)
  int shortest = 0;                // the shortest path of the window's first epoch's maze
  double stepsMean = 0;            // steps per epoch
  double stepsOverShortest = 0;    // mean of steps / that epoch's maze's shortest path
  double floorShare = 0;           // choices drawn at the floor / choices
  double greedyShare = 0;          // of those, the share that chose a maximum of Q
  double pGreedy = 0;              // mean B1 probability of the maxima of Q at the floor
  double spread = 0;               // mean max - min of Q over the non-bumping moves (Y3)
  double spreadOverFloor = 0;      // spread / the agent's floor
  double gap = 0;                  // mean max - second of Q over the non-bumping moves (Y3)
  double gapOverFloor = 0;         // gap / the agent's floor
};

struct GridPoint {
  std::string id;  // gridPointId, or "confirm"
  GridValue floor, gamma;
  SeedRange seeds;
  bool confirmatory = false;
  bool defaults = false;  // the floor agents' preset floor and the presets' gamma
  std::vector<ClaimRow> rows;
  VerdictCounts counts;
  std::vector<PairMechanism> pairs;
};

struct MechanismResult {
  std::vector<GridPoint> grid;  // gamma-major, floors increasing, as in the plan
  std::size_t paperLike = 0;    // index into grid (Y4)
  GridPoint confirm;            // grid[paperLike]'s settings on the fresh seeds
};

// Y4: the most paper-like point: the most claims reproduced; ties: the fewest not reproduced,
// then the larger gamma, then the larger floor (the point nearer the paper's 0.999 and 0.05).
std::size_t mostPaperLike(const std::vector<GridPoint>& grid);

// Runs (or finds) OUT/<point> for every point and OUT/confirm, then writes OUT/grid.csv,
// pairs.csv, verdicts.csv, table.csv and manifest.json. `fresh` must not overlap ctx.seeds.
MechanismResult runMechanism(const StudyContext& ctx, const MechanismPlan& plan, const claims::ClaimsFile& claims,
                             const std::string& out, const StudyReporter& reporter, SeedRange fresh);

inline constexpr const char* kGridHeader =
    "point,floor,gamma,seeds,verdicts,reproduced,not_reproduced,inconclusive,paper_like,defaults";
inline constexpr const char* kPairsHeader =
    "point,floor,gamma,scenario,agent,agent_floor,window,first,last,probe_seeds,shortest,steps_mean,steps_over_shortest,"
    "floor_share,greedy_share,p_greedy,spread,spread_over_floor,gap,gap_over_floor";
inline constexpr const char* kMechanismVerdictsHeader = "claim,point,verdicts,verdict,effect,ci_low,ci_high,p_adjusted";

}  // namespace twofacets::study
