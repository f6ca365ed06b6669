#include "claims/rule_power.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <boost/math/distributions/normal.hpp>

#include "claims/claim_model.hpp"
#include "claims/margin_test.hpp"
#include "claims/significance.hpp"
#include "core/parallel.hpp"
#include "core/rng.hpp"
#include "stats/descriptive.hpp"
#include "stats/holm.hpp"

namespace twofacets::claims {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One claim's simulation: its model, the stream state at the start of every replicate, and its
// margin p-value in every replicate at its own simulated effect.
struct Member {
  std::optional<ClaimModel> model;
  std::vector<Rng> starts;
  std::vector<double> p;
  std::size_t tests = 0;
};

double perUnitSd(const Claim& c, std::span<const double> a, std::span<const double> b) {
  if (c.pairing == Pairing::paired) {
    std::vector<double> d(a.size());
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = a[i] - b[i];
    return d.size() < 2 ? 0.0 : std::sqrt(stats::sampleVariance(d));
  }
  if (!comparesTwo(c)) return a.size() < 2 ? 0.0 : std::sqrt(stats::sampleVariance(a));
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  if (na + nb < 3) return 0.0;
  const double va = a.size() < 2 ? 0.0 : stats::sampleVariance(a), vb = b.size() < 2 ? 0.0 : stats::sampleVariance(b);
  return std::sqrt(((na - 1) * va + (nb - 1) * vb) / (na + nb - 2));
}

// Whether claim i is reproduced in one replicate when its margin p-value is q: Holm over the
// family's p-values of that replicate with i's replaced.
bool holmRejects(std::vector<double>& pool, std::size_t i, double q, double alpha) {
  pool[i] = q;
  return stats::holmAdjust(pool)[i] <= alpha;
}

}  // namespace

double statedAlternative(const Claim& claim, std::span<const double> a, std::span<const double> b) {
  const double sd = perUnitSd(claim, a, b);
  const double excess = sd > 0.0 ? kStandardisedAlternative * sd
                                 : 1e-6 * std::max({1.0, std::fabs(claimReference(claim)), claim.minEffect});
  return stats::directionSign(claim.direction) * (claim.minEffect + excess);
}

std::vector<RulePower> wholeRulePower(std::span<const RuleInput> family, const RulePowerOptions& options) {
  const std::size_t m = family.size(), replicates = options.replicates;
  std::vector<RulePower> out(m);
  std::vector<Member> members(m);
  forEachIndex(m, options.threads, [&](std::size_t i) {
    const RuleInput& in = family[i];
    RulePower& r = out[i];
    Member& mem = members[i];
    r.effect = in.effect;
    r.replicates = replicates;
    mem.p.assign(replicates, 1.0);
    if (!in.estimable) {
      r.why = "not estimable";
      return;
    }
    if (replicates == 0) {
      r.why = "no replicates";
      return;
    }
    mem.model.emplace(*in.claim, in.a, in.b);
    const auto move = mem.model->moveFor(in.effect);
    if (!move.reachable) {
      r.why = "no move of the observed summaries gives this effect (a share beyond [0, 1] or a time beyond the horizon)";
      mem.model.reset();
      return;
    }
    std::vector<double> sa, sb;
    mem.model->population(move, sa, sb);
    if (!claimEvidence(*in.claim, sa, sb).estimable) {
      // A point mass moved off its bound is a point mass inside the range: no test can see it.
      r.why = "the observed summaries are a point mass, and moved to this effect they cannot be tested";
      mem.model.reset();
      return;
    }
    Rng rng = makeStream(options.rootSeed, "claims", in.claim->id, 1);
    mem.starts.reserve(replicates);
    for (std::size_t k = 0; k < replicates; ++k) {
      mem.starts.push_back(rng);
      mem.model->draw(rng, move, sa, sb);
      mem.p[k] = marginP(*in.claim, sa, sb, marginValue(*in.claim), in.claim->direction);
    }
    mem.tests = replicates;
    r.computed = true;
  });

  // The family's replicates, Holm within each.
  std::vector<double> pool(m);
  for (std::size_t k = 0; k < replicates; ++k) {
    for (std::size_t i = 0; i < m; ++i) pool[i] = members[i].p[k];
    const auto adjusted = stats::holmAdjust(pool);
    for (std::size_t i = 0; i < m; ++i)
      if (out[i].computed && adjusted[i] <= options.alpha) ++out[i].reproduced;
  }
  for (std::size_t i = 0; i < m; ++i)
    if (out[i].computed) out[i].power = static_cast<double>(out[i].reproduced) / static_cast<double>(replicates);

  if (!options.mde) {
    for (std::size_t i = 0; i < m; ++i) {
      out[i].testsRun = members[i].tests;
      if (out[i].computed) out[i].mdeWhy = "not computed (--no-mde)";
    }
    return out;
  }

  forEachIndex(m, options.threads, [&](std::size_t i) {
    RulePower& r = out[i];
    Member& mem = members[i];
    const RuleInput& in = family[i];
    if (!r.computed) return;
    const Claim& c = *in.claim;
    const Evidence e = claimEvidence(c, in.a, in.b);
    if (!(e.se > 0.0) || e.exactBound) {
      r.mdeWhy = "no standard error to scale the search (a point mass)";
      r.testsRun = mem.tests;
      return;
    }
    const double sign = stats::directionSign(c.direction);
    const std::size_t wanted = (4 * replicates + 4) / 5;  // ceil(0.8 R)
    std::vector<double> acceptAt(replicates, -kInfinity), rejectAt(replicates, kInfinity);
    std::vector<double> sa, sb, p(m);
    // How many replicates reproduce claim i at an excess over the margin (monotone in it).
    auto count = [&](double excess) -> std::size_t {
      const auto move = mem.model->moveFor(sign * (c.minEffect + excess));
      if (!move.reachable) return 0;
      std::size_t n = 0;
      for (std::size_t k = 0; k < replicates; ++k) {
        if (excess >= rejectAt[k]) {
          ++n;
        } else if (excess > acceptAt[k]) {
          Rng g = mem.starts[k];
          mem.model->draw(g, move, sa, sb);
          ++mem.tests;
          for (std::size_t j = 0; j < m; ++j) p[j] = members[j].p[k];
          if (holmRejects(p, i, marginP(c, sa, sb, marginValue(c), c.direction), options.alpha)) {
            rejectAt[k] = excess;
            ++n;
          } else {
            acceptAt[k] = excess;
          }
        }
      }
      return n;
    };
    // The excesses over the margin the model can give (a share stays in [0, 1], a time below
    // the horizon): [eLow, eHigh]; the search stays inside it.
    const auto [rLow, rHigh] = mem.model->effectRange();
    const double eLow = std::max(0.0, sign > 0 ? rLow - c.minEffect : -rHigh - c.minEffect);
    const double eHigh = sign > 0 ? rHigh - c.minEffect : -rLow - c.minEffect;
    if (!(eHigh >= eLow) || (std::isfinite(eHigh) && count(eHigh) < wanted)) {
      r.mde = sign * kInfinity;  // none within what the model can give
      r.testsRun = mem.tests;
      return;
    }
    const boost::math::normal z;
    const double zs = boost::math::quantile(z, 1.0 - options.alpha) + boost::math::quantile(z, kMdePower);
    const double guess = std::clamp(std::max(zs, 0.1) * e.se, eLow, eHigh);
    const double tolerance = 1e-3 * std::max(std::max(zs, 0.1) * e.se, 0.0);
    double lo = 0.0, hi = kInfinity;
    if (count(eLow) >= wanted) {
      lo = hi = eLow;  // reproduced as soon as the model can give an effect beyond the margin
    } else if (count(guess) >= wanted) {
      hi = guess;
      for (double next = std::max(eLow, guess / 2); lo == 0.0 && next > eLow;) {
        if (count(next) < wanted) {
          lo = next;
        } else {
          hi = next;
          if (next <= tolerance) break;
          next = std::max({tolerance, eLow, next / 4});
        }
      }
      if (lo == 0.0) lo = eLow;
    } else {
      lo = guess;
      for (int step = 0; hi == kInfinity && step < 60; ++step) {
        const double x = std::min(eHigh, lo * (step < 4 ? 1.5 : 4.0));
        if (!std::isfinite(x)) break;
        if (count(x) >= wanted) hi = x;
        else lo = x;
      }
    }
    if (hi == kInfinity) {
      r.mde = sign * kInfinity;
      r.testsRun = mem.tests;
      return;
    }
    while (hi - lo > tolerance) {
      const double mid = hi > 2 * lo ? std::sqrt(std::max(lo, tolerance) * hi) : lo + (hi - lo) / 2;
      if (!(mid > lo && mid < hi)) break;
      if (count(mid) >= wanted) hi = mid;
      else lo = mid;
    }
    r.mde = sign * (c.minEffect + hi);
    r.mdeTolerance = hi - lo;
    r.testsRun = mem.tests;
  });
  return out;
}

}  // namespace twofacets::claims
