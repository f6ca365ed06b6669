#pragma once
// B1's choice, screened (spec/algorithms.md B1, "The screened choice"). The literal choice needs
// the four weights exp((Q'(a) - M) / T) to the last bit only when U S lies almost exactly on a
// cumulative weight; everywhere else a 1e-5-accurate weight gives the same action. So the hot
// loop first computes the four weights in single precision, four lanes at once, with a bounded
// error, and returns the action they give when U S is farther than the error bound from every
// cumulative weight; otherwise (474 of the test's million random rows, or any non-finite
// input) it returns -1 and the caller runs the literal code. The action is therefore always the literal one; the
// weights computed here are used for nothing else.
#include <cstdint>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "env/environment.hpp"

namespace twofacets {

// The screen's error budget (spec B1): every screened weight is within kScreenWeightError
// (relative) of the literal double weight, and a choice is accepted only when U S is more than
// kScreenMargin S from every cumulative weight. The margin must exceed twice the weight error
// plus the single-precision rounding of the sums (below 2.1e-5 in all, spec B1); 1e-4 leaves
// a factor of almost five.
inline constexpr float kScreenWeightError = 1e-5f;
inline constexpr float kScreenMargin = 1e-4f;
// Exponents (base 2) below this are clamped: such a weight is below 2.4e-35 in both
// computations, an absolute difference far inside the margin, and the clamp keeps 2^k normal.
inline constexpr float kScreenFloor = -115.0f;
inline constexpr double kLog2e = 1.4426950408889634;  // log2(e)

namespace screen {

using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));
using D4 = double __attribute__((vector_size(32)));

// 2^y for y in [kScreenFloor, 0], four lanes: y = k + f with |f| <= 1/2 (k by the
// round-to-nearest of adding 1.5 * 2^23), 2^f = e^(f ln2) by its degree-5 Taylor polynomial
// (remainder at most (ln2 / 2)^6 / 720 * 2^(1/2) < 3.4e-6), times 2^k built in the exponent
// bits. With the rounding of y to float (at most 115 * 2^-24 * ln2 = 4.8e-6 relative) and of the
// evaluation (< 5e-7), the relative error against e^x, x = y / log2(e), is below 8.7e-6 <
// kScreenWeightError (tests/explore/boltzmann_screen_test measures it).
[[gnu::always_inline]] inline F4 exp2Approx(F4 y) {
  // Whole-vector constants, so that each is one memory operand rather than a broadcast.
  constexpr F4 magic{12582912.0f, 12582912.0f, 12582912.0f, 12582912.0f};  // 1.5 * 2^23
  constexpr float l1 = 0.693147180559945309f, l2 = l1 * l1 / 2, l3 = l2 * l1 / 3, l4 = l3 * l1 / 4,
                  l5 = l4 * l1 / 5;  // ln2^i / i!
  constexpr F4 c1{l1, l1, l1, l1}, c2{l2, l2, l2, l2}, c3{l3, l3, l3, l3}, c4{l4, l4, l4, l4},
      c5{l5, l5, l5, l5}, one{1.0f, 1.0f, 1.0f, 1.0f};
  const F4 shifted = y + magic;
  const F4 f = y - (shifted - magic);
  // Estrin's scheme: the terms of Horner's in three levels instead of five, a shorter chain.
  const F4 f2 = f * f;
  const F4 p = ((c5 * f + c4) * f2 + (c3 * f + c2)) * f2 + (c1 * f + one);
  I4 bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  // shifted's bits are 0x4B400000 + k; 2^k's are (k + 127) << 23.
  const I4 scaleBits = (bits - (0x4B400000 - 127)) << 23;
  F4 scale;
  std::memcpy(&scale, &scaleBits, sizeof scale);
  return p * scale;
}

// max(y, floor) lane by lane, keeping NaN (maxps returns its second operand if either is NaN).
inline F4 clampBelow(F4 y, F4 floor) {
#if defined(__SSE2__)
  __m128 a, b;
  std::memcpy(&a, &floor, sizeof a);
  std::memcpy(&b, &y, sizeof b);
  const __m128 m = _mm_max_ps(a, b);
  F4 out;
  std::memcpy(&out, &m, sizeof out);
  return out;
#else
  return y < floor ? floor : y;
#endif
}

// The sign bits of four lanes (bit k for lane k).
inline int signsOf(F4 v) {
#if defined(__SSE2__)
  __m128 m;
  std::memcpy(&m, &v, sizeof m);
  return _mm_movemask_ps(m);
#else
  I4 b;
  std::memcpy(&b, &v, sizeof b);
  return ((b[0] >> 31) & 1) | ((b[1] >> 31) & 2) | ((b[2] >> 31) & 4) | ((b[3] >> 31) & 8);
#endif
}

}  // namespace screen

// 1 / T in the form the screen takes: fl(fl(1 / T) log2(e)).
inline double screenScale(double t) { return (1.0 / t) * kLog2e; }

// screenScale(t), computed again only when t changes (the loop asks for it twice a step, and T
// is constant at the floor).
class ScreenScaleOf {
 public:
  double operator()(double t) {
    if (t != t_) t_ = t, scale_ = screenScale(t);  // a NaN t is never equal: always computed
    return scale_;
  }

 private:
  double t_ = std::numeric_limits<double>::quiet_NaN();
  double scale_ = 0;
};

// The screened cumulative weights of the row q: cum[k] approximates w_0 + ... + w_k of B1 at the
// temperature whose screenScale is `scale` (cum[3] the sum). `scale` must be positive and
// finite. A NaN value or an infinite maximum leaves NaN in cum, which screenChoose turns into -1.
[[gnu::always_inline]] inline void screenRow(const screen::D4& q, double scale, screen::F4& cum) {
  using namespace screen;
  double top = q[0];
  if (top < q[1]) top = q[1];
  if (top < q[2]) top = q[2];
  if (top < q[3]) top = q[3];
  const D4 yd = (q - top) * scale;  // <= 0, or NaN (a NaN value; inf - inf)
  constexpr F4 floor{kScreenFloor, kScreenFloor, kScreenFloor, kScreenFloor};
  const F4 w = exp2Approx(clampBelow(__builtin_convertvector(yd, F4), floor));
  const F4 zero{};
  const F4 c = w + __builtin_shufflevector(zero, w, 0, 4, 5, 6);  // w0, w0+w1, w1+w2, w2+w3
  cum = c + __builtin_shufflevector(zero, c, 0, 1, 4, 5);
}

// How screenChoose turns the accepted comparison into an action (chosen by measurement,
// docs/performance.md, "The design").
enum class ScreenPick {
  // Branches: a predicted branch lets the next step start before this step's weights are done.
  // For rows screened on the chain whose choice usually goes one way (a state's first visit of
  // an epoch at the floor).
  Predicted,
  // The index of the first lane above U S (bsf): no branch to mispredict. For rows whose weights
  // are ready at once (a row kept from the last visit: the chain is a load, a compare and bsf)
  // and for near-random choices (a high temperature after a reset), where a predicted branch
  // is often wrong and each miss costs a flush.
  Computed,
};

// B1's action for the draw `uniform` from screened cumulative weights, or -1 when U S is within
// the margin of one of them (or anything is NaN): then only the literal code can decide.
template <ScreenPick kPick = ScreenPick::Predicted>
[[gnu::always_inline]] inline int screenChoose(const screen::F4& cum, double uniform) {
  using namespace screen;
  const float sum = cum[3];
  const F4 gap = (F4{} + static_cast<float>(uniform) * sum) - cum;  // U S - cum
  I4 gapBits;
  std::memcpy(&gapBits, &gap, sizeof gapBits);
  const I4 absBits = gapBits & 0x7fffffff;
  F4 absGap;
  std::memcpy(&absGap, &absBits, sizeof absGap);
  // Every gap must clear the margin (false for NaN): then the action is the number of
  // cumulative weights at or below U S, the lanes whose gap is not negative.
  const I4 clear = absGap > kScreenMargin * sum;  // all ones where true: the sign bit set
  F4 clearLanes;
  std::memcpy(&clearLanes, &clear, sizeof clearLanes);
  if (signsOf(clearLanes) != 0xF) [[unlikely]]
    return -1;
  // The lanes below U S are a prefix (the cumulative weights only grow), and lane 3 (the sum,
  // with U < 1 and the margin cleared) is above it: `above` has bit 3 set.
  const int above = signsOf(gap);
  if constexpr (kPick == ScreenPick::Computed) return __builtin_ctz(static_cast<unsigned>(above));
  if (above & 1) return 0;
  if (above & 2) return 1;
  if (above & 4) return 2;
  return 3;
}

// The literal action of B1 for the row qp at temperature t, or -1 when the screen cannot vouch
// for it (then the caller computes the literal weights and choice).
template <ScreenPick kPick = ScreenPick::Predicted>
[[gnu::always_inline]] inline int screenedBoltzmann(const double* qp, double t, double uniform) {
  const double scale = screenScale(t);
  if (!(scale > 0.0 && scale <= std::numeric_limits<double>::max())) [[unlikely]]
    return -1;
  screen::D4 q;
  std::memcpy(&q, qp, sizeof q);
  screen::F4 cum;
  screenRow(q, scale, cum);
  return screenChoose<kPick>(cum, uniform);
}

}  // namespace twofacets
