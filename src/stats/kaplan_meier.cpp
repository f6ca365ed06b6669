#include "stats/kaplan_meier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace twofacets::stats {

std::vector<SurvivalObservation> censoredAtHorizon(std::span<const double> values, double horizon) {
  std::vector<SurvivalObservation> out;
  out.reserve(values.size());
  for (double v : values) {
    if (std::isnan(v)) throw std::invalid_argument("survival: a time is NaN");
    out.push_back(v < horizon ? SurvivalObservation{v, true} : SurvivalObservation{horizon, false});
  }
  return out;
}

KaplanMeierCurve kaplanMeier(std::span<const SurvivalObservation> sample) {
  std::vector<SurvivalObservation> s(sample.begin(), sample.end());
  for (const auto& o : s)
    if (std::isnan(o.time)) throw std::invalid_argument("Kaplan-Meier: a time is NaN");
  // Ascending time; at equal times events first, so that a censored subject is at risk there.
  std::sort(s.begin(), s.end(), [](const SurvivalObservation& a, const SurvivalObservation& b) {
    return a.time < b.time || (a.time == b.time && a.event && !b.event);
  });
  KaplanMeierCurve km;
  km.subjects = s.size();
  double surv = 1.0, greenwood = 0.0;
  bool ended = false;  // the curve reached 0
  std::size_t i = 0;
  while (i < s.size()) {
    const double t = s[i].time;
    const double atRisk = static_cast<double>(s.size() - i);
    std::size_t j = i, d = 0;
    while (j < s.size() && s[j].time == t) d += s[j++].event ? 1u : 0u;
    if (d > 0) {
      const double dd = static_cast<double>(d);
      surv *= 1.0 - dd / atRisk;
      if (atRisk > dd) greenwood += dd / (atRisk * (atRisk - dd));
      else ended = true;
      km.time.push_back(t);
      km.atRisk.push_back(atRisk);
      km.events.push_back(dd);
      km.survival.push_back(surv);
      km.variance.push_back(ended ? 0.0 : surv * surv * greenwood);
      km.eventCount += d;
    }
    i = j;
  }
  return km;
}

double KaplanMeierCurve::survivalAt(double t) const {
  const auto it = std::upper_bound(time.begin(), time.end(), t);  // event times <= t
  if (it == time.begin()) return 1.0;
  return survival[static_cast<std::size_t>(it - time.begin()) - 1];
}

double kaplanMeierMedian(const KaplanMeierCurve& km) {
  for (std::size_t j = 0; j < km.time.size(); ++j)
    if (km.survival[j] <= 0.5) return km.time[j];
  return std::numeric_limits<double>::quiet_NaN();
}

RestrictedMean restrictedMean(const KaplanMeierCurve& km, double tau) {
  if (!(tau >= 0.0)) throw std::invalid_argument("RMST: the horizon must be >= 0");
  RestrictedMean r;
  r.horizon = tau;
  std::size_t k = 0;  // event times <= tau
  while (k < km.time.size() && km.time[k] <= tau) ++k;
  // area[j] = integral from t_j to tau of S, accumulated from the right.
  std::vector<double> area(k, 0.0);
  double tail = 0.0;
  for (std::size_t j = k; j-- > 0;) {
    const double next = j + 1 < k ? km.time[j + 1] : tau;
    tail += km.survival[j] * (next - km.time[j]);
    area[j] = tail;
  }
  const double firstEvent = k > 0 ? km.time[0] : tau;
  r.value = std::max(0.0, firstEvent) + tail;  // S = 1 on [0, t_1)
  for (std::size_t j = 0; j < k; ++j) {
    const double y = km.atRisk[j], d = km.events[j];
    if (y > d) r.variance += area[j] * area[j] * d / (y * (y - d));
  }
  return r;
}

}  // namespace twofacets::stats
