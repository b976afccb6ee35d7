#include "sim/counter_random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <vector>

namespace rigidcal::sim {
namespace {

// SplitMix64 as its reference implementation (Vigna, prng.di.unimi.it/splitmix64.c) writes it: a
// state advanced by the golden gamma, each output the mix of the new state.
class SequentialSplitMix64 {
 public:
  explicit SequentialSplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t operator()() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

TEST(CounterRandomTest, DrawIOfAKeyIsSplitMix64sOutputISeededWithTheKey) {
  for (std::uint64_t key : {0ULL, 1ULL, 0x123456789abcdefULL, ~0ULL}) {
    SequentialSplitMix64 reference(key);
    for (std::uint64_t i = 0; i < 1000; ++i) ASSERT_EQ(CounterBits(key, i), reference()) << i;
  }
}

TEST(CounterRandomTest, LogUnitHasFloatAccuracy) {
  // The whole range of 23-bit uniforms that NormalPair feeds it, and powers of two, where the
  // mantissa's halving switches.
  double worst = 0;
  for (std::uint32_t k = 0; k < (1u << 23); k += 17) {
    const float u = (static_cast<float>(k) + 0.5f) * 0x1p-23f;
    const double exact = std::log(static_cast<double>(u));
    worst = std::max(worst, std::abs(LogUnit(u) - exact) / std::max(1.0, std::abs(exact)));
  }
  for (int e = 1; e < 25; ++e) {
    for (float u : {std::ldexp(1.0f, -e), std::nextafter(std::ldexp(1.0f, -e), 0.0f),
                    std::ldexp(1.41421356f, -e)}) {
      const double exact = std::log(static_cast<double>(u));
      worst = std::max(worst, std::abs(LogUnit(u) - exact) / std::max(1.0, std::abs(exact)));
    }
  }
  // A few units of float's 6e-8 relative step (absolute below |ln u| = 1): -2 ln u is the squared
  // radius, so this is a relative error below 1e-6 in a deviate.
  EXPECT_LT(worst, 5e-7);
}

TEST(CounterRandomTest, NormalPairIsTheRadiusAndAngleOfItsBits) {
  // g0 = r cos(theta), g1 = r sin(theta), r^2 = -2 ln u1 (u1 from the low word's top 23 bits), theta = quadrant pi/2 + x,
  // x = ((22 bits) + 1/2) 2^-22 pi/2 - pi/4 (high word).
  for (std::uint64_t i = 0; i < 20000; ++i) {
    const std::uint64_t bits = CounterBits(99, i);
    float g0, g1;
    NormalPair(bits, g0, g1);
    const double u1 = ((static_cast<std::uint32_t>(bits) >> 9) + 0.5) * 0x1p-23;
    const std::uint32_t high = static_cast<std::uint32_t>(bits >> 32);
    const double theta = (high >> 30) * std::numbers::pi / 2 +
                         (((high >> 8) & 0x3fffffu) + 0.5) * 0x1p-22 * std::numbers::pi / 2 -
                         std::numbers::pi / 4;
    const double r = std::sqrt(-2 * std::log(u1));
    // Float arithmetic: a few units of 6e-8 relative to r (at most 5.9).
    ASSERT_NEAR(g0, r * std::cos(theta), 1e-6 * std::max(1.0, r)) << i;
    ASSERT_NEAR(g1, r * std::sin(theta), 1e-6 * std::max(1.0, r)) << i;
  }
}

TEST(CounterRandomTest, FillNormalsIsTheDeviatesByNumberFromAnyStart) {
  for (std::uint64_t first : {0ULL, 1ULL, 1023ULL, 1024ULL, 5000001ULL}) {
    for (size_t count : {size_t{0}, size_t{1}, size_t{2}, size_t{1023}, size_t{3001}}) {
      std::vector<float> out(count + 1, -100.0f);
      FillNormals(7, first, count, out.data());
      for (size_t i = 0; i < count; ++i) {
        ASSERT_EQ(out[i], NormalDeviate(7, first + i)) << first << " + " << i;
      }
      EXPECT_EQ(out[count], -100.0f) << "wrote past count";
    }
  }
}

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(CounterRandomTest, DeviatesAreStandardNormalAndIndependent) {
  // 2^22 deviates of one key (a 1280 x 720 frame's depth draws, 4.5 times). Each statistic is
  // judged against its own sampling spread under the null hypothesis (independent standard
  // normals), at 5 standard errors: mean 1/sqrt(N), variance sqrt(2/N), skewness sqrt(6/N),
  // excess kurtosis sqrt(24/N), a tail fraction sqrt(p(1-p)/N), a correlation 1/sqrt(N); and the
  // Kolmogorov-Smirnov distance to Phi below 1.95/sqrt(N) (its 0.1 % critical value). A wrong
  // polynomial, a lost bit or a correlated pair fails by far more.
  const size_t N = size_t{1} << 22;
  std::vector<float> g(N);
  FillNormals(2026, 0, N, g.data());
  const double n = static_cast<double>(N);
  double sum = 0, sum2 = 0, sum3 = 0, sum4 = 0, lag1 = 0, lag2 = 0, pair_sq = 0;
  double beyond[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < N; ++i) {
    const double x = g[i];
    sum += x, sum2 += x * x, sum3 += x * x * x, sum4 += x * x * x * x;
    if (i + 1 < N) lag1 += x * g[i + 1];  // the pair's own two deviates every other i
    if (i + 2 < N) lag2 += x * g[i + 2];  // neighbouring pairs
    if (i % 2 == 0) pair_sq += (x * x - 1) * (g[i + 1] * g[i + 1] - 1);  // shared radius
    for (int k = 1; k <= 3; ++k) beyond[k] += std::abs(x) > k ? 1 : 0;
  }
  const double mean = sum / n, variance = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(variance, 1.0, 5 * std::sqrt(2 / n));
  EXPECT_NEAR(sum3 / n, 0.0, 5 * std::sqrt(6 / n)) << "skewness";
  EXPECT_NEAR(sum4 / n - 3, 0.0, 5 * std::sqrt(24 / n)) << "excess kurtosis";
  for (int k = 1; k <= 3; ++k) {
    const double p = 2 * Phi(-k);
    EXPECT_NEAR(beyond[k] / n, p, 5 * std::sqrt(p * (1 - p) / n)) << "P(|g| > " << k << ")";
  }
  EXPECT_NEAR(lag1 / n, 0.0, 5 / std::sqrt(n)) << "neighbouring deviates";
  EXPECT_NEAR(lag2 / n, 0.0, 5 / std::sqrt(n)) << "deviates two apart";
  // g0^2 and g1^2 share the radius: with a uniform angle they are still independent (chi-square
  // with 1 degree of freedom each, variance 2): their covariance's spread is 2/sqrt(N/2).
  EXPECT_NEAR(pair_sq / (n / 2), 0.0, 5 * 2 / std::sqrt(n / 2)) << "a pair's squares";
  std::vector<float> sorted = g;
  std::sort(sorted.begin(), sorted.end());
  double ks = 0;
  for (size_t i = 0; i < N; ++i) {
    const double cdf = Phi(sorted[i]);
    ks = std::max({ks, std::abs(cdf - i / n), std::abs(cdf - (i + 1) / n)});
  }
  EXPECT_LT(ks, 1.95 / std::sqrt(n)) << "Kolmogorov-Smirnov distance to Phi";
}

TEST(CounterRandomTest, KeysGiveIndependentStreams) {
  // Two frames' keys as the simulator makes them (consecutive draws of its stream here stand-ins:
  // neighbouring integers, the hardest case for a counter-based generator): the same pixel's
  // deviates are uncorrelated, within 5 standard errors of 1/sqrt(N).
  const size_t N = size_t{1} << 20;
  std::vector<float> a(N), b(N);
  for (std::uint64_t key : {0ULL, 1ULL, 41ULL}) {
    FillNormals(key, 0, N, a.data());
    FillNormals(key + 1, 0, N, b.data());
    double product = 0;
    for (size_t i = 0; i < N; ++i) product += static_cast<double>(a[i]) * b[i];
    EXPECT_NEAR(product / static_cast<double>(N), 0.0, 5 / std::sqrt(static_cast<double>(N)))
        << "keys " << key << " and " << key + 1;
  }
}

TEST(CounterRandomTest, BitsAreBalanced) {
  // Every bit of 2^20 draws is set half of the time, within 5 standard errors (0.5/sqrt(N)).
  const int N = 1 << 20;
  std::vector<int> ones(64, 0);
  for (int i = 0; i < N; ++i) {
    const std::uint64_t bits = CounterBits(3, static_cast<std::uint64_t>(i));
    for (int b = 0; b < 64; ++b) ones[static_cast<size_t>(b)] += static_cast<int>((bits >> b) & 1);
  }
  for (int b = 0; b < 64; ++b) {
    EXPECT_NEAR(ones[static_cast<size_t>(b)] / double(N), 0.5, 5 * 0.5 / std::sqrt(double(N)))
        << "bit " << b;
  }
}

}  // namespace
}  // namespace rigidcal::sim
