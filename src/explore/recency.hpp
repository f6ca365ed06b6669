#pragma once
// X1-X3 (spec/algorithms.md): the recency values R(s, a) of RBE (section 2.1, Fig. 7 step 7).
// Per step the chosen pair is set to 0 and every other pair in scope grows by 1; at the end of
// every epoch all values are multiplied by `decay`.
//
// R is kept as a decayed part d plus a whole count n of steps since the last decay or choice:
// R = d + n. The literal table (RecencyTable) updates every pair each step; Recency keeps the
// per-step counts implicitly (a clock and a stamp per pair) and touches only the row it reads,
// and at each epoch end folds every pair with the same floating-point operations as the table,
// so the two agree exactly (spec/algorithms.md X3).
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "env/environment.hpp"

namespace twofacets {

// A5 (spec/ambiguities.md): which pairs grow by 1 per step.
enum class RecencyScope {
  Global,  // every other (s, a) in the table (Fig. 7: "for all other (s,a)")
  State,   // only the other actions of the current state
};
RecencyScope parseRecencyScope(std::string_view s);  // throws std::invalid_argument
std::string_view toString(RecencyScope s);

// Templated on the action count: the mazes use Recency (kActions = 4), the coordination game
// (spec/algorithms.md W5) BasicRecency<2>. The member functions are instantiated for both in
// recency.cpp.
template <int kA>
class BasicRecency {
 public:
  static constexpr std::size_t kCount = static_cast<std::size_t>(kA);
  BasicRecency(int states, RecencyScope scope, double decay);
  // R(s, a) for every action of s.
  std::array<double, kCount> row(int s) const;
  double value(int s, int a) const;
// X2: after choosing a in s.
  void choose(int s, int a);
  // X3: at the end of an epoch (also a capped one).
  void endEpoch();

  // The same for the hot loop, with the scope known at compile time (it must be the scope the
  // table was built with). X1: qp[a] = q[a] + weight * R(s, a) for every action, with R(s, a)
  // exactly value(s, a).
  template <RecencyScope kScope>
  void addBonus(int s, const double* q, double weight, double* qp) const {
    const auto base = static_cast<std::size_t>(s * kA);
    for (std::size_t a = 0; a < kCount; ++a)
      qp[a] = q[a] + weight * (d_[base + a] + count<kScope>(base + a));
  }
  // The global scope's row of s without the clock: z[a] = q[a] + weight (d - stamp), so that
  // Q'(s, a) = z[a] + weight clock() in exact arithmetic (explore/screen_cache.hpp).
  void clockFree(int s, const double* q, double weight, double* z) const {
    const auto base = static_cast<std::size_t>(s * kA);
    for (std::size_t a = 0; a < kCount; ++a) z[a] = q[a] + weight * (d_[base + a] - stamp_[base + a]);
  }
  double clock() const { return clock_; }
  // Global scope: at least the largest |d| of any pair (d changes only at epoch ends, which
  // update this bound, and at choices, which set it to 0); infinity for the state scope.
  double maxDecayed() const { return maxDecayed_; }
  // X2, after addBonus(s, ...) in the same step.
  template <RecencyScope kScope>
  void chooseCurrent(int s, int a) {
    const auto base = static_cast<std::size_t>(s * kA);
    if constexpr (kScope == RecencyScope::Global) {
      clock_ += 1.0;
      stamp_[base + static_cast<std::size_t>(a)] = clock_;
    } else {
      for (std::size_t b = 0; b < kCount; ++b) stamp_[base + b] += 1.0;
      stamp_[base + static_cast<std::size_t>(a)] = 0.0;
    }
    d_[base + static_cast<std::size_t>(a)] = 0.0;
  }

 private:
  // n of one pair, as a double. Every count, clock and stamp is a whole number below 2^53, so
  // it is exact, and clock - stamp is exactly the integer difference the literal table's
  // count holds, converted to double.
  template <RecencyScope kScope>
  double count(std::size_t p) const {
    return kScope == RecencyScope::Global ? clock_ - stamp_[p] : stamp_[p];
  }
  RecencyScope scope_;
  double decay_;
  std::vector<double> d_;      // per pair: the decayed part
  std::vector<double> stamp_;  // Global: clock at the pair's last choice this epoch (else 0); State: n
  double clock_ = 0;           // Global: steps so far in the current epoch
  double maxDecayed_ = 0;
};

using Recency = BasicRecency<kActions>;

// The literal reading: a full table of (d, n), every pair touched every step.
class RecencyTable {
 public:
  RecencyTable(int states, RecencyScope scope, double decay);
  double value(int s, int a) const;
  void choose(int s, int a);
  void endEpoch();
  // The whole count n of one pair (the part that must grow by exactly 1 per step).
  std::int64_t count(int s, int a) const { return n_[pair(s, a)]; }
  double decayed(int s, int a) const { return d_[pair(s, a)]; }

 private:
  static std::size_t pair(int s, int a) { return static_cast<std::size_t>(s * kActions + a); }
  RecencyScope scope_;
  double decay_;
  std::vector<double> d_;
  std::vector<std::int64_t> n_;
};

}  // namespace twofacets
