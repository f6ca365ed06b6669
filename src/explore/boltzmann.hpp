#pragma once
// B1 (spec/algorithms.md): Boltzmann selection, P(a) = exp(Q'(a)/T) / sum_b exp(Q'(b)/T),
// computed as exp((Q'(a) - max Q')/T) so that no term overflows.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <type_traits>
#include <vector>

#include "core/rng.hpp"
#include "env/environment.hpp"
#include "explore/boltzmann_screen.hpp"

namespace twofacets {

// B1 for a row of any length (at least one action): the maze's four (the functions below), the
// coordination game's two (spec/algorithms.md W4), or a span of dynamic extent. The weights of
// a fixed extent N are a std::array<double, N>, of a dynamic one a std::vector.
template <std::size_t N>
using BoltzmannWeightsOf = std::conditional_t<N == std::dynamic_extent, std::vector<double>, std::array<double, N>>;

// The unnormalised weights exp((q_a - max q)/T); the largest is exactly 1.
template <std::size_t N>
BoltzmannWeightsOf<N> boltzmannWeights(std::span<const double, N> q, double t) {
  const double top = *std::max_element(q.begin(), q.end());
  BoltzmannWeightsOf<N> w{};
  if constexpr (N == std::dynamic_extent) w.resize(q.size());
  for (std::size_t a = 0; a < q.size(); ++a) w[a] = std::exp((q[a] - top) / t);
  return w;
}

template <std::size_t N>
BoltzmannWeightsOf<N> boltzmannProbabilities(std::span<const double, N> q, double t) {
  auto w = boltzmannWeights(q, t);
  double sum = 0;
  for (double x : w) sum += x;
  for (double& x : w) x /= sum;
  return w;
}

// Draws one action (one engine draw per call): u = U[0,1) * sum of weights; for each action in
// order, return it if u < its weight, else subtract its weight from u. An action of weight 0
// is never chosen.
template <std::size_t N>
int sampleBoltzmann(std::span<const double, N> q, double t, Rng& rng) {
  const auto w = boltzmannWeights(q, t);
  double sum = 0;
  for (double x : w) sum += x;
  double u = uniform01(rng) * sum;
  int last = 0;
  for (std::size_t a = 0; a < w.size(); ++a) {
    const double wa = w[a];
    if (wa <= 0) continue;
    if (u < wa) return static_cast<int>(a);
    u -= wa;
    last = static_cast<int>(a);
  }
  return last;  // rounding left u at or above the last weight
}

// The maze's four actions: the templates at N = kActions (also taking a std::array row).
std::array<double, kActions> boltzmannWeights(std::span<const double, kActions> q, double t);
std::array<double, kActions> boltzmannProbabilities(std::span<const double, kActions> q, double t);
int sampleBoltzmann(std::span<const double, kActions> q, double t, Rng& rng);

// ---------------------------------------------------------------------------------------------
// B1 for the hot loop. Everything below gives the same weights, the same draw and the same
// action as boltzmannWeights and sampleBoltzmann for every input, bit for bit; it only does
// less work around the same floating-point operations (tests/explore/boltzmann_screen_test
// checks it on random and edge-case rows, tests/run/reference_runner_test against the literal
// runner):
// - every exp is std::exp on the literal code's argument, so the weights are the literal ones
//   with whatever libm the build uses;
// - M is found by the same comparisons as std::max_element; the weight of the first maximum is
//   exp((M - M) / T), which is exp(0) = 1 exactly whenever (M - M) / T == 0, so that exp is
//   skipped then (and called, as in the literal code, when it is not: an infinite M or T = 0);
// - the sum is ((w0 + w1) + w2) + w3, which equals the literal ((((0 + w0) + w1) + w2) + w3)
//   because every weight is an exp result, never -0;
// - the literal loop's skip of a zero weight is dropped: u is never negative and an exp result
//   is never negative, so "u < w" is false for a weight of 0 and subtracting that weight leaves
//   u unchanged; the skip therefore only matters for the fallback `last`, which is taken when
//   no action was returned (rounding, or NaN weights).
struct BoltzmannRow {
  std::array<double, kActions> w;  // boltzmannWeights
  double sum;                      // ((w0 + w1) + w2) + w3
};

inline BoltzmannRow boltzmannRowFast(const double* q, double t) {
  const double q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  // Branches, not a branch-free max: at a low temperature they are predictable, and a
  // predicted branch lets the next step start before this step's exps are done.
  double top = q0;  // std::max_element: the first of equal maxima
  std::size_t best = 0;
  if (top < q1) top = q1, best = 1;
  if (top < q2) top = q2, best = 2;
  if (top < q3) top = q3, best = 3;
  // The three others always need exp (taken through an index table, not branches); the
  // maximum's argument is (top - top) / t.
  const std::array<double, kActions> x{(q0 - top) / t, (q1 - top) / t, (q2 - top) / t, (q3 - top) / t};
  static constexpr std::array<std::array<std::uint8_t, 3>, kActions> kOthers{
      {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};
  const auto& o = kOthers[best];
  BoltzmannRow r;
  r.w[o[0]] = std::exp(x[o[0]]);
  r.w[o[1]] = std::exp(x[o[1]]);
  r.w[o[2]] = std::exp(x[o[2]]);
  const double xb = x[best];
  r.w[best] = xb == 0.0 ? 1.0 : std::exp(xb);
  r.sum = ((r.w[0] + r.w[1]) + r.w[2]) + r.w[3];
  return r;
}

// One weight, exp((q - top) / t), given the row's maximum top: the same value, with exp(0) = 1
// taken as known.
inline double boltzmannWeightFast(double q, double top, double t) {
  const double x = (q - top) / t;
  return x == 0.0 ? 1.0 : std::exp(x);
}

// The literal loop of sampleBoltzmann from u = U * sum.
inline int chooseBoltzmannFromU(const BoltzmannRow& r, double u) {
  if (u < r.w[0]) return 0;
  u -= r.w[0];
  if (u < r.w[1]) return 1;
  u -= r.w[1];
  if (u < r.w[2]) return 2;
  u -= r.w[2];
  if (u < r.w[3]) return 3;
  int last = 0;  // the literal loop's fallback: the last action whose weight is not <= 0
  for (int a = 0; a < kActions; ++a)
    if (!(r.w[static_cast<std::size_t>(a)] <= 0)) last = a;
  return last;
}

inline int sampleBoltzmannFast(const double* q, double t, Rng& rng) {
  const BoltzmannRow r = boltzmannRowFast(q, t);
  return chooseBoltzmannFromU(r, uniform01(rng) * r.sum);
}

// The literal loop as three cut points on u. For finite weights, no action up to k is returned
// exactly when
//   passesUpTo(k, u):  u >= w0 and fl(u - w0) >= w1 and ... (k + 1 tests of the literal loop),
// which is monotone in u (every fl(u_j - w_j) is non-decreasing in u_j). So the choice exceeds
// k exactly when u >= above[k], the smallest double passing (if the fallback `last` exceeds k;
// otherwise never: every later weight is 0 and cannot be returned), and the choice is
//   (u >= above[0]) + (u >= above[1]) + (u >= above[2]):
// no subtraction chain and no branch between the draw and the action. For a state whose row
// recurs (BoltzmannMemo) the cut points are found once and used many times.
struct BoltzmannCut {
  std::array<double, 3> above;
  int choose(double u) const {
    return static_cast<int>(u >= above[0]) + static_cast<int>(u >= above[1]) + static_cast<int>(u >= above[2]);
  }
};

inline bool passesUpTo(const BoltzmannRow& r, int k, double u) {
  bool pass = u >= r.w[0];
  for (int j = 1; j <= k; ++j) {
    u -= r.w[static_cast<std::size_t>(j - 1)];
    pass = pass && u >= r.w[static_cast<std::size_t>(j)];
  }
  return pass;
}

// The smallest double u >= 0 with passesUpTo(r, k, u), searched over the ordered bit patterns of
// non-negative doubles: the guess (the partial sum of the weights) is in practice within two
// ulps of it, so a short scan up from one ulp below usually settles it; otherwise doubling steps
// from the guess, then bisection. Exact for any guess (passesUpTo(+inf) always holds).
inline double firstPassing(const BoltzmannRow& r, int k, double guess) {
  constexpr std::uint64_t kInf = 0x7ff0000000000000ULL;
  const auto pass = [&](std::uint64_t b) { return passesUpTo(r, k, std::bit_cast<double>(b)); };
  std::uint64_t b = guess >= 0 ? std::min(std::bit_cast<std::uint64_t>(guess), kInf) : 0;
  if (b >= 1 && b + 4 <= kInf && !pass(b - 1))
    for (std::uint64_t c = b; c < b + 4; ++c)
      if (pass(c)) return std::bit_cast<double>(c);
  std::uint64_t lo = 0, hi = kInf;  // invariant: pass(hi), and !pass(lo) unless lo == hi == 0
  if (pass(b)) {
    hi = b;
    for (std::uint64_t step = 1; hi > 0; step *= 2) {
      const std::uint64_t c = hi > step ? hi - step : 0;
      if (!pass(c)) {
        lo = c;
        break;
      }
      hi = c;
    }
    if (hi == 0) return 0.0;
  } else {
    lo = b;
    for (std::uint64_t step = 1; lo + step < kInf; step *= 2) {
      if (pass(lo + step)) {
        hi = lo + step;
        break;
      }
      lo += step;
    }
  }
  while (hi - lo > 1) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    (pass(mid) ? hi : lo) = mid;
  }
  return std::bit_cast<double>(hi);
}

// False (no cut) unless every weight is in [0, 1] and the sum in [0, 4], which excludes NaN.
inline bool boltzmannCut(const BoltzmannRow& r, BoltzmannCut& cut) {
  int last = 0;
  for (int a = 0; a < kActions; ++a) {
    const double w = r.w[static_cast<std::size_t>(a)];
    if (!(w >= 0 && w <= 1)) return false;
    if (w > 0) last = a;
  }
  if (!(r.sum >= 0 && r.sum <= 4)) return false;
  constexpr double kNever = std::numeric_limits<double>::infinity();  // u < sum <= 4
  const double c1 = r.w[0] + r.w[1], c2 = c1 + r.w[2];
  cut.above[0] = last > 0 ? r.w[0] : kNever;  // passesUpTo(0, u) is u >= w0
  cut.above[1] = last > 1 ? firstPassing(r, 1, c1) : kNever;
  cut.above[2] = last > 2 ? firstPassing(r, 2, c2) : kNever;
  return true;
}

// Each weight is a pure function of its action's value, the row's maximum and T. Without the
// recency bonus a state's row often comes back unchanged (an update that writes the value
// already there), or with one value changed, at the same temperature (the floor). So each
// state keeps the inputs of the weights it last computed, compared bit for bit, and computes
// again only the weights whose inputs changed: equal inputs give the weights exp would give
// again. The sum is always formed from the four weights in the same order.
class BoltzmannMemo {
 public:
  explicit BoltzmannMemo(int states) : entries_(static_cast<std::size_t>(states)) {}

  // The weights of state s's row q at temperature t.
  const BoltzmannRow& row(int s, const double* q, double t) {
    Entry& e = entries_[static_cast<std::size_t>(s)];
    if (!current(e, q, t)) [[unlikely]]
      update(e, q, t);
    return e.row;
  }
  // B1's action for this step's uniform U: chooseBoltzmannFromU(row(s, q, t), U * sum).
  // At a steady temperature a changed row is usually used again, and its cut points are found
  // at once; at a changing one (T decaying after a reset) a row is rarely seen twice, so they
  // are found only when it is used a second time.
  [[gnu::always_inline]] int choose(int s, const double* q, double t, double uniform) {
    Entry& e = entries_[static_cast<std::size_t>(s)];
    // e.t is the temperature of the state's last choice, also when its row was not kept.
    // A changing T (DAE after a detection): the row is needed once; the screened choice
    // (boltzmann_screen.hpp) gives the literal action without its exps, and the entry is
    // computed in full when the state is next chosen at the same T. Inline: these are half of
    // DAE's steps, and a call spills the loop's registers (measured: docs/performance.md, "What is left").
    if (!sameBits(e.t, t)) [[unlikely]] {
      const int a = screenedBoltzmann<ScreenPick::Computed>(q, t, uniform);
      if (a >= 0) [[likely]] {
        e.valid = false;
        e.t = t;
        return a;
      }
      return chooseAtNewTemperature(e, q, t, uniform);
    }
    if (!e.valid || std::memcmp(e.q.data(), q, sizeof e.q) != 0) [[unlikely]]
      update(e, q, t);
    if (e.cutState == CutState::NotYet) [[unlikely]]
      e.cutState = boltzmannCut(e.row, e.cut) ? CutState::Ready : CutState::None;
    const double u = uniform * e.row.sum;
    return e.cutState == CutState::Ready ? e.cut.choose(u) : chooseBoltzmannFromU(e.row, u);
  }

 private:
  enum class CutState : std::uint8_t { NotYet, Ready, None };
  struct Entry {
    std::array<double, kActions> q{};  // the inputs of row and cut
    double top = 0;
    double t = 0;
    bool valid = false;
    CutState cutState = CutState::NotYet;
    BoltzmannRow row{};
    BoltzmannCut cut{};
  };
  // The screen deferred at a new temperature: the literal row and choice, out of line (rare).
  [[gnu::noinline]] int chooseAtNewTemperature(Entry& e, const double* q, double t, double uniform) {
    update(e, q, t);
    return chooseBoltzmannFromU(e.row, uniform * e.row.sum);
  }
  static bool sameBits(double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  }
  static bool current(const Entry& e, const double* q, double t) {
    return e.valid && sameBits(e.t, t) && std::memcmp(e.q.data(), q, sizeof e.q) == 0;
  }
  [[gnu::always_inline]] void update(Entry& e, const double* q, double t) const {
    double top = q[0];  // the comparisons of boltzmannRowFast
    if (top < q[1]) top = q[1];
    if (top < q[2]) top = q[2];
    if (top < q[3]) top = q[3];
    if (e.valid && sameBits(e.t, t) && sameBits(e.top, top)) {
      for (std::size_t a = 0; a < kActions; ++a) {  // only the changed values need their weight
        if (!sameBits(e.q[a], q[a])) {
          e.q[a] = q[a];
          e.row.w[a] = boltzmannWeightFast(q[a], top, t);
        }
      }
      e.row.sum = ((e.row.w[0] + e.row.w[1]) + e.row.w[2]) + e.row.w[3];
    } else {
      std::memcpy(e.q.data(), q, sizeof e.q);
      e.top = top;
      e.t = t;
      e.valid = true;
      e.row = boltzmannRowFast(q, t);
    }
    e.cutState = CutState::NotYet;
  }
  std::vector<Entry> entries_;
};

}  // namespace twofacets
