#include "claims/aa.hpp"

#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "claims/claim_model.hpp"
#include "claims/margin_test.hpp"
#include "stats/proportion.hpp"

namespace twofacets::claims {

Claim aaForm(const Claim& claim) {
  Claim c = resolveStatistic(claim);
  if (c.kind == Kind::compare) return c;
  c.kind = Kind::compare;
  c.pairing = Pairing::independent;
  c.threshold = 0.0;
  c.agents = {c.agents.at(0), c.agents.at(0)};
  if (c.test == Test::t || c.test == Test::share) c.test = Test::welch;
  if (c.test == Test::wilcoxon) c.test = Test::mannWhitney;
  return c;
}

AaOutcome aaCheck(const Claim& claim, std::span<const double> a, double alpha, std::size_t repeats, Rng& rng) {
  if (a.size() < 4 || repeats == 0) throw std::invalid_argument("A-vs-A needs 4 units and 1 repeat");
  const Claim form = aaForm(claim);
  AaOutcome o;
  o.nPerHalf = a.size() / 2;
  o.repeats = repeats;
  o.boundary = marginValue(form);
  const ClaimModel model(form, a, a);
  const auto move = model.moveFor(o.boundary);
  const bool wholeEstimable = claimEvidence(form, a, a).estimable && move.reachable;
  std::vector<std::size_t> order(a.size());
  std::vector<double> h1, h2;
  for (std::size_t r = 0; r < repeats; ++r) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    for (std::size_t i = order.size() - 1; i > 0; --i)
      std::swap(order[i], order[static_cast<std::size_t>(uniformBelow(rng, i + 1))]);
    if (!wholeEstimable) {
      ++o.notEstimable;
      continue;
    }
    model.split(order, move, h1, h2);
    if (!claimEvidence(form, h1, h2).estimable) {
      ++o.notEstimable;
      continue;
    }
    if (marginP(form, h1, h2, o.boundary, form.direction) <= alpha) ++o.rejections;
  }
  o.rate = static_cast<double>(o.rejections) / static_cast<double>(repeats);
  o.exact = stats::clopperPearson(o.rejections, repeats, 0.95);
  o.pExact = stats::binomialTestTwoSided(o.rejections, repeats, alpha);
  if (!wholeEstimable || o.notEstimable == repeats) o.flag = "cannot_reject";
  else if (o.exact.low > alpha) o.flag = "liberal";
  else if (o.exact.high < alpha) o.flag = "conservative";
  return o;
}

}  // namespace twofacets::claims
