#include "explore/boltzmann.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

namespace twofacets {

namespace {

double stdExp(double x) { return std::exp(x); }

// Bit for bit equal to std::exp on arguments of every kind the loop can pass (0, the range
// Boltzmann weights use, underflow, subnormal results, overflow, infinities, NaN).
bool agreesWithStdExp(ExpFn f) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double checks[] = {0.0, -0.0, 1e-300, -1e-17, -0.3, -1.0 / 3, -2.5, -40.0, -199.99, -700.0,
                           -745.1, -746.0, -1000.0, 1.0, 709.0, 710.0, -inf, inf,
                           std::numeric_limits<double>::quiet_NaN()};
  for (double x : checks) {
    const double a = f(x), b = std::exp(x);
    if (std::bit_cast<std::uint64_t>(a) != std::bit_cast<std::uint64_t>(b) && !(std::isnan(a) && std::isnan(b)))
      return false;
  }
  return true;
}

ExpFn resolveExpKernel() {
#if defined(__GLIBC__)
  if (void* sym = dlvsym(RTLD_DEFAULT, "__exp_finite", "GLIBC_2.15")) {
    ExpFn f;
    static_assert(sizeof f == sizeof sym);
    std::memcpy(&f, &sym, sizeof f);
    if (agreesWithStdExp(f)) return f;
  }
#endif
  return stdExp;
}

}  // namespace

// Resolved once (an immutable constant, the same for every thread).
ExpFn expKernel() {
  static const ExpFn f = resolveExpKernel();
  return f;
}

std::array<double, kActions> boltzmannWeights(std::span<const double, kActions> q, double t) {
  const double top = *std::max_element(q.begin(), q.end());
  std::array<double, kActions> w{};
  for (std::size_t a = 0; a < kActions; ++a) w[a] = std::exp((q[a] - top) / t);
  return w;
}

std::array<double, kActions> boltzmannProbabilities(std::span<const double, kActions> q, double t) {
  auto w = boltzmannWeights(q, t);
  double sum = 0;
  for (double x : w) sum += x;
  for (double& x : w) x /= sum;
  return w;
}

int sampleBoltzmann(std::span<const double, kActions> q, double t, Rng& rng) {
  const auto w = boltzmannWeights(q, t);
  double sum = 0;
  for (double x : w) sum += x;
  double u = uniform01(rng) * sum;
  int last = 0;
  for (int a = 0; a < kActions; ++a) {
    const double wa = w[static_cast<std::size_t>(a)];
    if (wa <= 0) continue;
    if (u < wa) return a;
    u -= wa;
    last = a;
  }
  return last;  // rounding left u at or above the last weight
}

}  // namespace twofacets
