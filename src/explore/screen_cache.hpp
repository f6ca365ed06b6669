#pragma once
// B1 screened ahead (spec/algorithms.md B1, "Screening ahead"), for the global recency scope.
// A state's row of Q' changes only when the state is visited (L3 writes Q(s, a), X2 the chosen
// pair's recency) and at an epoch end (X3). Between visits the clock adds the same amount to
// all four bonuses of a row, which cancels in Q'(a) - max Q'; so each row is kept clock-free,
//   z(a) = Q(s, a) + w (d(s, a) - stamp(s, a)),   Q'(s, a) = z(a) + w clock,
// and the screened cumulative weights computed from z at the end of a visit are still those of
// the next visit, if it comes in the same epoch at the same temperature. The next visit's
// choice is then one comparison, and the long computation runs while nothing waits for it.
#include <cmath>
#include <cstring>
#include <vector>

#include "explore/boltzmann_screen.hpp"

namespace twofacets {

// Whether rows may be kept: the literal code will compute Q' at a larger clock than the one z
// was taken at, rounding at another magnitude. With |Q| <= qAbsMax everywhere, every decayed
// recency part below dMax and clocks and stamps below the cap, each term is below
// H = qAbsMax + |w| (dMax + 2 cap); the two computations of (Q'(a) - max Q') / T then differ by
// less than 2^-49 H / T (spec B1), which H / T <= 2^26 keeps below 2^-23 = 1.2e-7, inside the
// screen's weight budget.
inline bool screenAheadSafe(double qAbsMax, double bonusBound, double scale) {
  // scale = log2(e) / T; 2^26 log2(e) bounds H log2(e) / T. False for NaN.
  return scale > 0.0 && (qAbsMax + bonusBound) * scale <= 67108864.0 * kLog2e;
}

// Sets lane a of z to v by a select, not a store and reload (a narrow store followed by a wide
// load of the same bytes cannot be forwarded and stalls the loop).
inline void setLane(screen::D4& z, int a, double v) {
  using D2 = double __attribute__((vector_size(16)));
  using L2 = long long __attribute__((vector_size(16)));
  D2 lo = {z[0], z[1]}, hi = {z[2], z[3]};
  const D2 ad = D2{} + static_cast<double>(a), vv = D2{} + v;
  const L2 mlo = D2{0.0, 1.0} == ad, mhi = D2{2.0, 3.0} == ad;
  L2 blo, bhi, bv;
  std::memcpy(&blo, &lo, sizeof blo);
  std::memcpy(&bhi, &hi, sizeof bhi);
  std::memcpy(&bv, &vv, sizeof bv);
  blo = (blo & ~mlo) | (bv & mlo);
  bhi = (bhi & ~mhi) | (bv & mhi);
  std::memcpy(&lo, &blo, sizeof lo);
  std::memcpy(&hi, &bhi, sizeof hi);
  z = screen::D4{lo[0], lo[1], hi[0], hi[1]};
}

// One kept row per state, each valid for the epoch and the temperature it was computed at.
class ScreenCache {
 public:
  struct Row {
    screen::D4 z{};    // the row, clock-free
    screen::F4 cum{};  // its screened cumulative weights at temperature t
    double t = 0;
    int epoch = 0;  // epochs count from 1
  };
  explicit ScreenCache(int states) : rows_(static_cast<std::size_t>(states)) {}
  // The row of s kept at the end of its last visit, if that was in this epoch at temperature t.
  const Row* find(int s, int epoch, double t) const {
    const Row& r = rows_[static_cast<std::size_t>(s)];
    return r.epoch == epoch && r.t == t ? &r : nullptr;
  }
  void keep(int s, int epoch, double t, const screen::D4& z, const screen::F4& cum) {
    Row& r = rows_[static_cast<std::size_t>(s)];
    r.z = z;
    r.cum = cum;
    r.t = t;
    r.epoch = epoch;
  }
  // The row of s changed and was not screened again: nothing kept for it may be used.
  void forget(int s) { rows_[static_cast<std::size_t>(s)].epoch = 0; }

 private:
  std::vector<Row> rows_;
};

}  // namespace twofacets
