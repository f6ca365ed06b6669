#pragma once
// B2 (spec/algorithms.md): the Boltzmann temperature schedule of section 3: T0, multiplied by
// `decay` after every action choice, never below `floor` (inf(T)).
#include <algorithm>
#include <string_view>

namespace twofacets {

// A1 (spec/ambiguities.md): whether T returns to T0 at the start of every epoch.
enum class TemperatureReset { Run, Episode };

struct TemperatureSchedule {
  double t0 = 0;
  double decay = 0;
  double floor = 0;
  TemperatureReset reset = TemperatureReset::Run;
};

inline double nextTemperature(double t, const TemperatureSchedule& s) {
  return std::max(s.floor, t * s.decay);
}
// The detector is tested only "if the current exploration temperature T = inf(T)" (Fig. 7).
inline bool atFloor(double t, const TemperatureSchedule& s) { return t <= s.floor; }

}  // namespace twofacets
