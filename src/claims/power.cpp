#include "claims/power.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "stats/descriptive.hpp"

namespace twofacets::claims {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The resampling population and one replicate's experiment at a given excess over min_effect.
class Simulation {
 public:
  Simulation(const Claim& claim, std::span<const double> a, std::span<const double> b, double alpha)
      : claim_(claim), alpha_(alpha), sign_(stats::directionSign(claim.direction)),
        reference_(claimReference(claim)), twoSample_(isTwoSample(claim.test)), sa_(a.size()),
        sb_(twoSample_ ? b.size() : 0) {
    const double la = effectLocation(claim.test, a);
    for (double v : a) pool_.push_back(v - la);
    if (twoSample_) {
      const double lb = effectLocation(claim.test, b);
      for (double v : b) pool_.push_back(v - lb);
    } else {
      for (double v : a) pool_.push_back(la - v);
    }
  }

  // Draws one experiment from `rng` (group A, then group B) and runs the test against the
  // boundary: the boundary is subtracted from the true effect min_effect + excess before the
  // values are formed, so the sample is pool + sign x excess (+ reference).
  bool rejects(Rng& rng, double excess) {
    ++tests_;
    const double offsetA = sign_ * excess + (twoSample_ ? 0.0 : reference_);
    for (auto& v : sa_) v = pool_[static_cast<std::size_t>(uniformBelow(rng, pool_.size()))] + offsetA;
    for (auto& v : sb_) v = pool_[static_cast<std::size_t>(uniformBelow(rng, pool_.size()))];
    return runClaimTest(claim_.test, claim_.direction, sa_, sb_, reference_).p <= alpha_;
  }
  // Draws what rejects() draws, without the test: moves `rng` past one replicate.
  void skip(Rng& rng) const {
    for (std::size_t i = 0; i < sa_.size() + sb_.size(); ++i) (void)uniformBelow(rng, pool_.size());
  }
  std::size_t tests() const { return tests_; }

 private:
  const Claim& claim_;
  double alpha_, sign_, reference_;
  bool twoSample_;
  std::vector<double> pool_, sa_, sb_;
  std::size_t tests_ = 0;
};

// Each replicate's stream at its start and what is known of its critical excess: it accepts
// at every excess <= acceptAt and rejects at every excess >= rejectAt (monotonicity).
class Replicates {
 public:
  Replicates(Simulation& sim, std::size_t n, Rng& rng) : sim_(sim), acceptAt_(n, -kInfinity), rejectAt_(n, kInfinity) {
    starts_.reserve(n);
    for (std::size_t r = 0; r < n; ++r) {
      starts_.push_back(rng);
      sim_.skip(rng);  // the caller's stream ends where one sequential simulation would end it
    }
  }
  // The number of replicates whose test rejects at `excess`.
  std::size_t count(double excess) {
    std::size_t c = 0;
    for (std::size_t r = 0; r < starts_.size(); ++r) {
      if (excess >= rejectAt_[r]) {
        ++c;
      } else if (excess > acceptAt_[r]) {
        Rng g = starts_[r];
        if (sim_.rejects(g, excess)) {
          rejectAt_[r] = excess;
          ++c;
        } else {
          acceptAt_[r] = excess;
        }
      }
    }
    return c;
  }

 private:
  Simulation& sim_;
  std::vector<Rng> starts_;
  std::vector<double> acceptAt_, rejectAt_;
};

// The normal-theory guess of the MDE's excess, (z_{1 - alpha} + z_{0.8}) x the standard error
// of the location difference, where the bisection starts.
double normalGuess(const Claim& claim, std::size_t na, std::size_t nb, double sd, double alpha) {
  const boost::math::normal z;
  const double zs = boost::math::quantile(z, 1.0 - alpha) + boost::math::quantile(z, kMdePower);
  const double se = isTwoSample(claim.test) ? sd * std::sqrt(1.0 / static_cast<double>(na) + 1.0 / static_cast<double>(nb))
                                            : sd / std::sqrt(static_cast<double>(na));
  return std::max(zs, 0.1) * se;
}

}  // namespace

TestOutcome boundaryTest(const Claim& claim, std::span<const double> a, std::span<const double> b) {
  const double shift = stats::directionSign(claim.direction) * claim.minEffect;
  if (!isTwoSample(claim.test)) return runClaimTest(claim.test, claim.direction, a, b, claimReference(claim) + shift);
  std::vector<double> moved(a.begin(), a.end());
  for (auto& v : moved) v -= shift;
  return runClaimTest(claim.test, claim.direction, moved, b, 0.0);
}

double perSeedSd(const Claim& claim, std::span<const double> a, std::span<const double> b) {
  if (!isTwoSample(claim.test)) return a.size() < 2 ? 0.0 : std::sqrt(stats::sampleVariance(a));
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  if (na + nb < 3) return 0.0;
  const double va = a.size() < 2 ? 0.0 : stats::sampleVariance(a), vb = b.size() < 2 ? 0.0 : stats::sampleVariance(b);
  return std::sqrt(((na - 1) * va + (nb - 1) * vb) / (na + nb - 2));
}

double alternativeExcess(const Claim& claim, double sd) {
  if (sd > 0.0) return kStandardisedAlternative * sd;
  return 1e-6 * std::max({1.0, std::fabs(claimReference(claim)), claim.minEffect});
}

PowerEstimate simulatePower(const Claim& claim, std::span<const double> a, std::span<const double> b,
                            double alpha, double excess, std::size_t replicates, Rng& rng) {
  Simulation sim(claim, a, b, alpha);
  PowerEstimate est;
  est.replicates = replicates;
  for (std::size_t r = 0; r < replicates; ++r)
    if (sim.rejects(rng, excess)) ++est.rejections;
  est.power = replicates == 0 ? 0.0 : static_cast<double>(est.rejections) / static_cast<double>(replicates);
  return est;
}

PowerAnalysis analysePower(const Claim& claim, std::span<const double> a, std::span<const double> b, double alpha,
                           std::size_t replicates, Rng& rng, bool mde) {
  PowerAnalysis out;
  const double sign = stats::directionSign(claim.direction);
  out.sd = perSeedSd(claim, a, b);
  out.excess = alternativeExcess(claim, out.sd);
  out.alternative = sign * (claim.minEffect + out.excess);
  if (!mde || replicates == 0) {
    out.atAlternative = simulatePower(claim, a, b, alpha, out.excess, replicates, rng);
    out.testsRun = replicates;
    return out;
  }
  Simulation sim(claim, a, b, alpha);

  Replicates reps(sim, replicates, rng);
  const std::size_t wanted = (4 * replicates + 4) / 5;  // ceil(0.8 R): the share must reach 0.8
  // The power at the alternative is counted last: by then most replicates' brackets already
  // decide it (a replicate that rejects at a smaller excess rejects there too).
  auto finish = [&](double mdeExcess, double tolerance) {
    const std::size_t atAlt = reps.count(out.excess);
    out.atAlternative = {static_cast<double>(atAlt) / static_cast<double>(replicates), atAlt, replicates};
    out.mde = sign * (claim.minEffect + mdeExcess);
    out.mdeTolerance = tolerance;
    out.testsRun = sim.tests();
    return out;
  };
  if (out.sd == 0.0) {
    // One value: every positive excess gives the same rejections, so the MDE is the boundary
    // itself (approached from beyond it) or there is none.
    return finish(reps.count(out.excess) >= wanted ? 0.0 : kInfinity, 0.0);
  }
  // The excess is found to within 1e-3 of the normal-theory guess (a fraction of a standard
  // error). Summaries with a point mass at their location reject at any positive excess: when
  // half the guess still reaches 0.8, the tolerance itself is tried next.
  const double guess = normalGuess(claim, a.size(), b.size(), out.sd, alpha);
  const double tolerance = 1e-3 * guess;
  double lo = 0.0, hi = kInfinity;
  const std::size_t atGuess = reps.count(guess);
  if (atGuess >= wanted) {
    hi = guess;
    // The next point from the share at the guess, as if the critical excesses were normal with
    // the spread the guess assumes (sd = guess / (z_{1-alpha} + z_{0.8})), a little below where
    // that puts the 0.8 quantile; all of them rejecting suggests a point mass: the tolerance.
    const double share = static_cast<double>(atGuess) / static_cast<double>(replicates);
    double next = tolerance;
    if (share < 1.0) {
      const boost::math::normal z;
      const double spread = guess / (boost::math::quantile(z, 1.0 - alpha) + boost::math::quantile(z, kMdePower));
      next = std::max(tolerance, guess - spread * (boost::math::quantile(z, share) - boost::math::quantile(z, kMdePower) + 0.1));
    }
    while (lo == 0.0) {
      if (reps.count(next) < wanted) {
        lo = next;
      } else {
        hi = next;
        if (next <= tolerance) return finish(tolerance, tolerance);
        next = std::max(tolerance, next / 4);
      }
    }
  } else {
    // Upwards, to 1000 standard deviations: a test that cannot see that has no usable MDE
    // (and far beyond it the shifted values lose their spread to rounding).
    lo = guess;
    for (int i = 0; hi == kInfinity && lo < 1000 * out.sd; ++i) {
      const double x = lo * (i < 4 ? 1.5 : 4.0);
      if (reps.count(x) >= wanted) hi = x;
      else lo = x;
    }
    if (hi == kInfinity) return finish(kInfinity, 0.0);
  }
  // Bisection on a log scale while the bracket spans more than a factor 2 (from the tolerance
  // up), then on the excess itself.
  while (hi - lo > tolerance) {
    const double mid = hi > 2 * lo ? std::sqrt(lo * hi) : lo + (hi - lo) / 2;
    if (!(mid > lo && mid < hi)) break;  // no double between them
    if (reps.count(mid) >= wanted) hi = mid;
    else lo = mid;
  }
  return finish(hi, hi - lo);
}

}  // namespace twofacets::claims
