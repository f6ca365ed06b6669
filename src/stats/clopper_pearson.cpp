#include "stats/clopper_pearson.hpp"

#include <stdexcept>

#include <boost/math/distributions/beta.hpp>

namespace twofacets::stats {

ProportionInterval clopperPearson(std::uint64_t k, std::uint64_t n, double confidence) {
  if (n == 0 || k > n) throw std::invalid_argument("Clopper-Pearson: need 0 <= k <= n, n >= 1");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("Clopper-Pearson: confidence must be in (0, 1)");
  const double a = 1.0 - confidence;
  const double kd = static_cast<double>(k), nd = static_cast<double>(n);
  ProportionInterval r;
  if (k > 0) r.low = boost::math::quantile(boost::math::beta_distribution<double>(kd, nd - kd + 1.0), a / 2.0);
  if (k < n) r.high = boost::math::quantile(boost::math::beta_distribution<double>(kd + 1.0, nd - kd), 1.0 - a / 2.0);
  return r;
}

}  // namespace twofacets::stats
