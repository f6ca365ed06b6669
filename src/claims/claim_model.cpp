#include "claims/claim_model.hpp"

#include <algorithm>
#include <cmath>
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
        lowest_ = *std::min_element(a_.begin(), a_.end());
        if (!b_.empty()) lowest_ = std::min(lowest_, *std::min_element(b_.begin(), b_.end()));
      }
      locationB_ = b_.empty() ? claimReference(claim) : stats::mean(b_);
      break;
    }
  }
}

double ClaimModel::moved(double v, double shift) const {
  if (claim_.test == Test::share) return std::clamp(v + shift, 0.0, 1.0);
  if (claim_.test == Test::rmst) return std::clamp(v + shift, lowest_, claim_.horizon);
  return v + shift;
}

double ClaimModel::effectOf(double shift) const {
  double s = 0.0;
  for (double v : a_) s += moved(v, shift);
  return s / static_cast<double>(a_.size()) - locationB_;
}

ClaimModel::Move ClaimModel::moveFor(double theta) const {
  Move m;
  if (!calibrated_) {
    const double reference = comparesTwo(claim_) ? 0.0 : claimReference(claim_);
    m.shift = claim_.test == Test::pairedT ? theta - centreA_ : reference + theta;
    return m;
  }
  const auto [lo0, hi0] = std::minmax_element(a_.begin(), a_.end());
  const double top = claim_.test == Test::share ? 1.0 : claim_.horizon;
  const double bottom = claim_.test == Test::share ? 0.0 : lowest_;
  double lo = bottom - *hi0, hi = top - *lo0;  // every value at the bottom, at the top
  const double scale = std::max({1.0, std::fabs(top), std::fabs(bottom)});
  if (theta < effectOf(lo) - 1e-12 * scale || theta > effectOf(hi) + 1e-12 * scale) {
    m.reachable = false;
    return m;
  }
  // The smallest shift whose effect reaches theta (the effect is nondecreasing in the shift); at
  // the bottom itself when that already does (every value at the lower bound).
  if (effectOf(lo) >= theta) {
    m.shift = lo;
    return m;
  }
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    const double mid = lo + (hi - lo) / 2;
    if (!(mid > lo && mid < hi)) break;
    if (effectOf(mid) >= theta) hi = mid;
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
    a[i] = moved(a_[k], move.shift);
    if (paired) b[i] = b_[k];
  }
  if (!paired)
    for (auto& v : b) v = b_[static_cast<std::size_t>(uniformBelow(rng, b_.size()))];
}

void ClaimModel::population(const Move& move, std::vector<double>& a, std::vector<double>& b) const {
  a.resize(a_.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = moved(a_[i], move.shift);
  b = b_;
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
    a[k] = moved(a_[order[k]], move.shift);
    b[k] = b_[order[half + k]];
  }
}

}  // namespace twofacets::claims
