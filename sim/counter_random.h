#pragma once
// A counter-based random generator for the per-pixel noise of the simulated camera
// (rgbd_noise.h): draw i of key k is a pure function of (k, i), so a frame's noise is the same
// whatever the number of threads that draw it and whatever order they draw it in, and each
// pixel's draws can be made beside the pass that uses them, without a sequential stream.
//
// The function is SplitMix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014; the generator of Java's SplittableRandom): draw i of key k is
// Mix64(k + (i + 1) * golden gamma), i.e. the (i + 1)-th output of SplitMix64 seeded with k. It
// passes TestU01's BigCrush; two keys give two shifts of the same period-2^64 sequence, which
// random 64-bit keys place 2^64 / (draws per frame, about 2^20) frames apart on average.
//
// The normal deviates come from Box-Muller on 23-bit uniforms (no rejection, no branch), with a
// logarithm and a sine/cosine of float accuracy written as plain polynomials so that a loop over
// pixels vectorises: sim/test/counter_random_test.cc checks their mean, spread, tails and
// independence.

#include <bit>
#include <cstddef>
#include <cstdint>

namespace rigidcal::sim {

/// SplitMix64's output function (variant 13 of Stafford's 64-bit finalisers).
constexpr std::uint64_t Mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// SplitMix64's increment (2^64 / golden ratio, odd).
inline constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;

/// Draw `counter` (0, 1, 2, ...) of the stream `key`: 64 uniform bits.
constexpr std::uint64_t CounterBits(std::uint64_t key, std::uint64_t counter) {
  return Mix64(key + (counter + 1) * kGoldenGamma);
}

/// A uniform in (0, 1) from the top 23 bits of `bits`: (k + 1/2) 2^-23, exact in a float (24
/// significant bits), never 0 or 1, so that its logarithm is finite: the largest normal deviate is
/// sqrt(-2 ln 2^-24) = 5.77 (P(|g| > 5.77) = 8e-9).
inline float UniformOpen23(std::uint32_t bits) {
  return (static_cast<float>(bits >> 9) + 0.5f) * 0x1p-23f;
}

/// ln(u) for u in (0, 1), to a few units in float's last place: u = 2^e m with m in
/// [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s) = 2 (s + s^3/3 + ... + s^9/9), s = (m - 1)/(m + 1),
/// |s| <= 0.172 (the next term is below 2e-9 of the sum). Branch-free.
[[gnu::always_inline]] inline float LogUnit(float u) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(u);
  // The mantissa of u with the exponent of 1, halved where it exceeds sqrt(2)'s (0x3504f3), and
  // the exponent raised by one there: m in [sqrt(1/2), sqrt(2)).
  const std::uint32_t above = (bits & 0x7fffffu) > 0x3504f3u ? 1u : 0u;
  const std::int32_t exponent =
      static_cast<std::int32_t>((bits >> 23) & 0xffu) - 127 + static_cast<std::int32_t>(above);
  const float m = std::bit_cast<float>((bits & 0x7fffffu) | ((127u - above) << 23));
  const float s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
  const float series = 1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9))));
  return static_cast<float>(exponent) * 0.693147180559945309f + 2.0f * s * series;
}

/// Two independent standard normal deviates from 64 uniform bits (Box-Muller): the radius
/// sqrt(-2 ln u1) from the low 32 bits' top 23, the angle from the high 32 bits: their top 2 bits
/// pick the quadrant, the next 22 the angle x in [-pi/4, pi/4) inside it, whose sine and cosine
/// are Taylor polynomials (errors below 2e-9 at pi/4). Branch-free.
[[gnu::always_inline]] inline void NormalPair(std::uint64_t bits, float& g0, float& g1) {
  const float r = __builtin_sqrtf(-2.0f * LogUnit(UniformOpen23(static_cast<std::uint32_t>(bits))));
  const std::uint32_t high = static_cast<std::uint32_t>(bits >> 32);
  const std::uint32_t quadrant = high >> 30;
  const float x =
      (static_cast<float>((high >> 8) & 0x3fffffu) + 0.5f) * 0x1p-22f * 1.57079632679489662f -
      0.785398163397448310f;
  const float x2 = x * x;
  const float sine =
      x * (1.0f -
           x2 * (1.0f / 6) *
               (1.0f - x2 * (1.0f / 20) * (1.0f - x2 * (1.0f / 42) * (1.0f - x2 * (1.0f / 72)))));
  const float cosine =
      1.0f - x2 * 0.5f *
                 (1.0f - x2 * (1.0f / 12) *
                             (1.0f - x2 * (1.0f / 30) *
                                         (1.0f - x2 * (1.0f / 56) * (1.0f - x2 * (1.0f / 90)))));
  // The angle quadrant * pi/2 + x: rotate (cos x, sin x) by the quadrant. Odd quadrants swap the
  // two; quadrants 1 and 2 negate the first, 2 and 3 the second (sign bits, no branch).
  const bool swap = (quadrant & 1u) != 0;
  const float c = swap ? sine : cosine, s = swap ? cosine : sine;
  const std::uint32_t flip0 = ((quadrant ^ (quadrant >> 1)) & 1u) << 31, flip1 = (quadrant >> 1)
                                                                                 << 31;
  g0 = r * std::bit_cast<float>(std::bit_cast<std::uint32_t>(c) ^ flip0);
  g1 = r * std::bit_cast<float>(std::bit_cast<std::uint32_t>(s) ^ flip1);
}

/// Normal deviate number n of `key`: component n mod 2 of NormalPair(CounterBits(key, n / 2)).
inline float NormalDeviate(std::uint64_t key, std::uint64_t n) {
  float g[2];
  NormalPair(CounterBits(key, n / 2), g[0], g[1]);
  return g[n % 2];
}

/// out[i] = NormalDeviate(key, first + i) for i < count: the bits first (a scalar loop, 64-bit
/// multiplies), then Box-Muller over them (a loop that vectorises), in blocks that stay in cache.
[[gnu::always_inline]] inline void FillNormals(std::uint64_t key, std::uint64_t first,
                                               std::size_t count, float* out) {
  constexpr std::size_t kBlockPairs = 512;
  std::uint64_t bits[kBlockPairs];
  float pairs[2 * kBlockPairs];
  const std::uint64_t first_pair = first / 2, end_pair = (first + count + 1) / 2;
  const std::size_t skip = static_cast<std::size_t>(first % 2);  // deviates before `first`
  std::size_t written = 0;
  for (std::uint64_t block = first_pair; block < end_pair; block += kBlockPairs) {
    const std::size_t n =
        static_cast<std::size_t>(end_pair - block < kBlockPairs ? end_pair - block : kBlockPairs);
    for (std::size_t j = 0; j < n; ++j) bits[j] = CounterBits(key, block + j);
    for (std::size_t j = 0; j < n; ++j) NormalPair(bits[j], pairs[2 * j], pairs[2 * j + 1]);
    const std::size_t from = block == first_pair ? skip : 0;
    const std::size_t take = 2 * n - from < count - written ? 2 * n - from : count - written;
    for (std::size_t j = 0; j < take; ++j) out[written + j] = pairs[from + j];
    written += take;
  }
}

}  // namespace rigidcal::sim
