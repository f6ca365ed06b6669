#pragma once
// Randomness: one root seed, one independent pcg64 stream per (experiment, agent, seed), and
// conversions written here because std::*_distribution is not portable across libraries.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

#include <pcg_random.hpp>

namespace twofacets {

using Rng = pcg64;

// SplitMix64 finaliser: a bijective mixer, used to turn names and numbers into stream keys.
constexpr std::uint64_t mix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// FNV-1a: stable across platforms, unlike std::hash.
constexpr std::uint64_t hashName(std::string_view s) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

// R1 (spec/algorithms.md): the stream of one (experiment, agent, seed). The state and the
// stream selector are both derived, so two keys never share a stream even if states collide.
inline Rng makeStream(std::uint64_t rootSeed, std::string_view experiment, std::string_view agent,
                      std::uint64_t seed) {
  const std::uint64_t a = mix64(rootSeed ^ mix64(hashName(experiment)));
  const std::uint64_t b = mix64(a ^ mix64(hashName(agent) + 0x632be59bd9b4e019ULL));
  const std::uint64_t c = mix64(b ^ mix64(seed + 0x1b873593ULL));
  const pcg_extras::pcg128_t state = (pcg_extras::pcg128_t(c) << 64) | mix64(c ^ a);
  const pcg_extras::pcg128_t stream = (pcg_extras::pcg128_t(mix64(b)) << 64) | mix64(c + b);
  return Rng(state, stream);
}

// R2: a uniform double in [0, 1) from the top 53 bits of one draw.
inline double uniform01(Rng& rng) noexcept {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// R3: a uniform double in [low, high); low == high gives low.
inline double uniformIn(Rng& rng, double low, double high) noexcept {
  return low + (high - low) * uniform01(rng);
}

// R4: a uniform integer in [0, n), n >= 1, without modulo bias (Lemire's method).
inline std::uint64_t uniformBelow(Rng& rng, std::uint64_t n) noexcept {
  using u128 = pcg_extras::pcg128_t;
  std::uint64_t x = rng();
  u128 m = u128(x) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      x = rng();
      m = u128(x) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

// R5: a standard normal draw (Box-Muller, one value per two uniforms; the second is discarded
// so that every draw consumes exactly two engine outputs).
inline double standardNormal(Rng& rng) noexcept {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]: log is finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace twofacets
