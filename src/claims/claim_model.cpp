#include "claims/claim_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "claims/significance.hpp"
#include "stats/descriptive.hpp"

namespace twofacets::claims {

ClaimModel::ClaimModel(const Claim& claim, std::span<const double> a, std::span<const double> b)
    : claim_(claim), a_(a.begin(), a.end()), b_(comparesTwo(claim) ? std::vector<double>(b.begin(), b.end()) : std::vector<double>()) {
  if (a_.empty() || (comparesTwo(claim) && b_.empty())) throw std::invalid_argument("claim model: an empty group");
  switch (claim.test) {
    case Test::welch:
    case Test::t:
    case Test::mannWhitney:
    case Test::wilcoxon: {
      const bool median = claim.test == Test::mannWhitney || claim.test == Test::wilcoxon;
      centreA_ = median ? stats::median(a_) : stats::mean(a_);
      for (auto& v : a_) v -= centreA_;
      if (!b_.empty()) {
        centreB_ = median ? stats::median(b_) : stats::mean(b_);
        for (auto& v : b_) v -= centreB_;
      }
      break;
    }
    case Test::pairedT: {
      if (a_.size() != b_.size()) throw std::invalid_argument("claim model: paired groups of different sizes");
      double d = 0.0;
      for (std::size_t i = 0; i < a_.size(); ++i) d += a_[i] - b_[i];
      centreA_ = d / static_cast<double>(a_.size());  // the mean difference
      break;
    }
    case Test::share:
    case Test::rmst: {
      calibrated_ = true;
      if (claim.test == Test::rmst) {
        for (auto& v : a_) v = std::min(v, claim.horizon);
        for (auto& v : b_) v = std::min(v, claim.horizon);
      }
      movesB_ = claim.test == Test::rmst && comparesTwo(claim) && claim.direction == Direction::greater;
      locationB_ = b_.empty() ? claimReference(claim) : stats::mean(b_);
      break;
    }
  }
}

double ClaimModel::movedA(double v, double parameter) const {
  if (claim_.test == Test::share)
    return claim_.direction == Direction::less ? std::min(1.0, parameter * v) : std::max(0.0, 1.0 - parameter * (1.0 - v));
  if (claim_.test == Test::rmst) return movesB_ ? v : std::min(v + parameter, claim_.horizon);
  return v + parameter;
}

double ClaimModel::movedB(double v, double parameter) const {
  return movesB_ ? std::min(v + parameter, claim_.horizon) : v;
}

double ClaimModel::effectOf(double parameter) const {
  double s = 0.0;
  for (double v : a_) s += movedA(v, parameter);
  const double meanA = s / static_cast<double>(a_.size());
  if (!movesB_) return meanA - locationB_;
  double t = 0.0;
  for (double v : b_) t += movedB(v, parameter);
  return meanA - t / static_cast<double>(b_.size());
}

void ClaimModel::parameterRange(double& lo, double& hi, bool& rising) const {
  lo = 0.0, hi = 0.0, rising = true;
  if (claim_.test == Test::share) {
    // lambda from 0 (every share at the claimed bound) to where every share has reached the other.
    const bool less = claim_.direction == Direction::less;
    double closest = 1.0;  // the smallest distance from the claimed bound among shares not at it
    for (double v : a_) {
      const double d = less ? v : 1.0 - v;
      if (d > 0.0) closest = std::min(closest, d);
    }
    hi = 1.0 / closest;
    rising = less;
  } else {
    // Shifted down without a floor (a pure shift of the restricted times; a floor would pile
    // them up into a point mass), up to every time at the horizon. The low end is far enough
    // down for any effect the search asks for: there the effect moves one for one with it.
    const std::vector<double>& g = movesB_ ? b_ : a_;
    const double spread = claim_.horizon - *std::min_element(g.begin(), g.end());
    lo = -1e3 * std::max({spread, std::fabs(claim_.horizon), 1.0});
    hi = spread;  // every time at the horizon
    rising = !movesB_;
  }
}

std::pair<double, double> ClaimModel::effectRange() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (!calibrated_) return {-inf, inf};
  double lo = 0.0, hi = 0.0;
  bool rising = true;
  parameterRange(lo, hi, rising);
  if (claim_.test == Test::rmst)  // unbounded on the side of the shift down
    return rising ? std::pair{-inf, effectOf(hi)} : std::pair{effectOf(hi), inf};
  const double a = effectOf(lo), b = effectOf(hi);
  return {std::min(a, b), std::max(a, b)};
}

ClaimModel::Move ClaimModel::moveFor(double theta) const {
  Move m;
  if (!calibrated_) {
    const double reference = comparesTwo(claim_) ? 0.0 : claimReference(claim_);
    m.shift = claim_.test == Test::pairedT ? theta - centreA_ : reference + theta;
    return m;
  }
  double lo = 0.0, hi = 0.0;
  bool rising = true;
  parameterRange(lo, hi, rising);
  const double sign = rising ? 1.0 : -1.0;
  const double scale = std::max(1.0, std::fabs(claim_.horizon));
  const double top = sign * effectOf(hi), bottom = sign * effectOf(lo), want = sign * theta;
  if (want < bottom - 1e-12 * scale || want > top + 1e-12 * scale) {
    m.reachable = false;
    return m;
  }
  // The smallest parameter whose (signed) effect reaches theta; the bottom itself when that
  // already does.
  if (bottom >= want) {
    m.shift = lo;
    return m;
  }
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    const double mid = lo + (hi - lo) / 2;
    if (!(mid > lo && mid < hi)) break;
    if (sign * effectOf(mid) >= want) hi = mid;
    else lo = mid;
  }
  m.shift = hi;
  return m;
}

void ClaimModel::draw(Rng& rng, const Move& move, std::vector<double>& a, std::vector<double>& b) const {
  const bool paired = claim_.test == Test::pairedT;
  a.resize(a_.size());
  b.resize(b_.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto k = static_cast<std::size_t>(uniformBelow(rng, a_.size()));
    a[i] = movedA(a_[k], move.shift);
    if (paired) b[i] = b_[k];
  }
  if (!paired)
    for (auto& v : b) v = movedB(b_[static_cast<std::size_t>(uniformBelow(rng, b_.size()))], move.shift);
}

void ClaimModel::population(const Move& move, std::vector<double>& a, std::vector<double>& b) const {
  a.resize(a_.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = movedA(a_[i], move.shift);
  b.resize(b_.size());
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = movedB(b_[i], move.shift);
}

void ClaimModel::skip(Rng& rng) const {
  for (std::size_t i = 0; i < a_.size(); ++i) (void)uniformBelow(rng, a_.size());
  if (claim_.test != Test::pairedT)
    for (std::size_t i = 0; i < b_.size(); ++i) (void)uniformBelow(rng, b_.size());
}

void ClaimModel::split(std::span<const std::size_t> order, const Move& move, std::vector<double>& a,
                       std::vector<double>& b) const {
  if (b_.size() != a_.size() || order.size() != a_.size()) throw std::invalid_argument("claim model: a split needs b = a");
  const std::size_t half = order.size() / 2;
  a.resize(half);
  b.resize(half);
  for (std::size_t k = 0; k < half; ++k) {
    a[k] = movedA(a_[order[k]], move.shift);
    b[k] = movedB(b_[order[half + k]], move.shift);
  }
}

}  // namespace twofacets::claims
