#pragma once
// The population a claim's simulations draw from: the observed per-unit summaries, moved so that
// the claim's effect takes a chosen true value (spec/claims.md, "Power of the whole rule"). Used
// by the power of the whole rule (rule_power.hpp) and the A-vs-A check at the margin (aa.hpp).
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "claims/claim.hpp"
#include "core/rng.hpp"

namespace twofacets::claims {

// The move that sets the effect to theta, per estimand (effect scale as margin_test.hpp):
//   mean (welch, t): each group centred on its own mean, the first moved to theta (+ the
//     threshold): a shift, which keeps each group's shape and spread;
//   mean, paired (paired_t): the pairs kept, the first member moved by theta - mean difference;
//   share: the first group's shares scaled towards the bound the claim points to (x -> lambda x
//     for "less", x -> 1 - lambda (1 - x) for "greater", clamped to [0, 1]), lambda found so that
//     the mean share (minus the threshold, or the second group's) is theta: a seed with no capped
//     epoch keeps none, as a proportion moves, where a shift would give every seed the same
//     small share;
//   rmst: one group's restricted times shifted down (the first group's for "less", the second's
//     for "greater": a time shifted up would pile up at the horizon), with no floor, a time at or
//     beyond the horizon censored there, the shift found so that the RMST (difference) is theta;
//   median (legacy rank tests): as mean, centred on medians.
// Resampling draws unit indices with uniformBelow, the first group's then the second's (pairs:
// one index per pair), independently of theta, so every theta sees the same resamples (common
// random numbers) and each replicate's statistic moves monotonically with theta.
class ClaimModel {
 public:
  ClaimModel(const Claim& claim, std::span<const double> a, std::span<const double> b);

  // The move for a true effect theta; reachable() is false when no move gives it (a share
  // beyond [0, 1], a restricted mean beyond the horizon).
  struct Move {
    double shift = 0.0;  // a shift, or for a share the scale lambda
    bool reachable = true;
  };
  Move moveFor(double theta) const;
  // The effects a move can give: [lowest, highest] (the whole line for a shift).
  std::pair<double, double> effectRange() const;

  // One replicate of the observed sizes at `move` into a and b (resized here).
  void draw(Rng& rng, const Move& move, std::vector<double>& a, std::vector<double>& b) const;
  // The whole population at `move` (every unit once): what the replicates resample.
  void population(const Move& move, std::vector<double>& a, std::vector<double>& b) const;
  // The same draws without the values: moves `rng` past one replicate.
  void skip(Rng& rng) const;
  // The two halves of the first group as an A-vs-A experiment: `order` a permutation of its
  // units, the first half moved by `move` and the second half as it is.
  void split(std::span<const std::size_t> order, const Move& move, std::vector<double>& a, std::vector<double>& b) const;

  std::size_t sizeA() const { return a_.size(); }
  std::size_t sizeB() const { return b_.size(); }

 private:
  double movedA(double v, double parameter) const;
  double movedB(double v, double parameter) const;
  double effectOf(double parameter) const;  // the population effect at a calibrated move (share, rmst)
  // The calibrated move's parameter range and whether the effect rises with the parameter.
  void parameterRange(double& lo, double& hi, bool& rising) const;

  const Claim& claim_;
  std::vector<double> a_, b_;
  double centreA_ = 0.0, centreB_ = 0.0, locationB_ = 0.0;
  bool calibrated_ = false;  // share and rmst: the move is found by bisection on the clamped mean
  bool movesB_ = false;      // rmst, "greater": the second group is the one moved (down)
};

}  // namespace twofacets::claims
