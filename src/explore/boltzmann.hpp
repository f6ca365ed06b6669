#pragma once
// B1 (spec/algorithms.md): Boltzmann selection, P(a) = exp(Q'(a)/T) / sum_b exp(Q'(b)/T),
// computed as exp((Q'(a) - max Q')/T) so that no term overflows.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "core/rng.hpp"
#include "env/environment.hpp"

namespace twofacets {

// The unnormalised weights exp((q_a - max q)/T); the largest is exactly 1.
std::array<double, kActions> boltzmannWeights(std::span<const double, kActions> q, double t);
std::array<double, kActions> boltzmannProbabilities(std::span<const double, kActions> q, double t);

// Draws one action (one engine draw per call): u = U[0,1) * sum of weights; for each action in
// order, return it if u < its weight, else subtract its weight from u. An action of weight 0
// is never chosen.
int sampleBoltzmann(std::span<const double, kActions> q, double t, Rng& rng);

// B1 for the hot loop: the same weights, the same draw and the same action as
// boltzmannWeights and sampleBoltzmann for every input, bit for bit, with less work around the
// same floating-point operations:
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

// The draw of sampleBoltzmann given the row's weights: one engine output.
inline int chooseBoltzmann(const BoltzmannRow& r, Rng& rng) {
  double u = uniform01(rng) * r.sum;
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
  return chooseBoltzmann(boltzmannRowFast(q, t), rng);
}

// One weight, exp((q - top) / t), given the row's maximum top: the same value, with exp(0) = 1
// taken as known.
inline double boltzmannWeightFast(double q, double top, double t) {
  const double x = (q - top) / t;
  return x == 0.0 ? 1.0 : std::exp(x);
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
  const BoltzmannRow& row(int s, const double* q, double t) {
    Entry& e = entries_[static_cast<std::size_t>(s)];
    if (e.valid && sameBits(e.t, t) && std::memcmp(e.q.data(), q, sizeof e.q) == 0) [[likely]]
      return e.row;
    return update(e, q, t);
  }

 private:
  struct Entry;
  static const BoltzmannRow& update(Entry& e, const double* q, double t) {
    double top = q[0];  // the comparisons of boltzmannRowFast
    if (top < q[1]) top = q[1];
    if (top < q[2]) top = q[2];
    if (top < q[3]) top = q[3];
    if (e.valid && sameBits(e.t, t) && sameBits(e.top, top)) {
      // Only the changed values need their weight again.
      for (std::size_t a = 0; a < kActions; ++a) {
        if (!sameBits(e.q[a], q[a])) {
          e.q[a] = q[a];
          e.row.w[a] = boltzmannWeightFast(q[a], top, t);
        }
      }
      e.row.sum = ((e.row.w[0] + e.row.w[1]) + e.row.w[2]) + e.row.w[3];
      return e.row;
    }
    std::memcpy(e.q.data(), q, sizeof e.q);
    e.top = top;
    e.t = t;
    e.valid = true;
    e.row = boltzmannRowFast(q, t);
    return e.row;
  }
  static bool sameBits(double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  }
  struct Entry {
    std::array<double, kActions> q{};
    double top = 0;
    double t = 0;
    bool valid = false;
    BoltzmannRow row{};
  };
  std::vector<Entry> entries_;
};

}  // namespace twofacets
