// The scrambled Sobol points against their defining properties: the first two Sobol dimensions'
// generator matrices [Sobol1967], the (0,k,2)-net property that shuffling and Owen scrambling
// keep [Burley2020], unbiasedness, and the error of a smooth integral against Monte Carlo.
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "photogonio/render/sampler.h"
#include "photogonio/render/sobol_sampler.h"

namespace photogonio::render {
namespace {

TEST(Sobol, TheFirstTwoDimensionsFollowTheirDirectionNumbers) {
  // Dimension 0 is the van der Corput sequence: 0, 1/2, 1/4, 3/4, 1/8, 5/8, 3/8, 7/8.
  const double vdc[] = {0.0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875};
  // Dimension 1 (polynomial x + 1; direction numbers 1/2, 3/4, 5/8, 15/16):
  // 0, 1/2, 3/4, 1/4, 5/8, 1/8, 3/8, 7/8 (SciPy's unscrambled qmc.Sobol gives these points in
  // Gray-code order: index i there is index i ⊕ (i >> 1) here).
  const double second[] = {0.0, 0.5, 0.75, 0.25, 0.625, 0.125, 0.375, 0.875};
  for (std::uint32_t i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(sobol_dimension0(i) * 0x1.0p-32, vdc[i]) << i;
    EXPECT_DOUBLE_EQ(sobol_dimension1(i) * 0x1.0p-32, second[i]) << i;
  }
  // Every 32-bit index against the definition: the XOR of the direction numbers of its set bits.
  std::uint32_t state = 12345u;
  for (int k = 0; k < 100000; ++k) {
    state = state * 1664525u + 1013904223u;
    std::uint32_t expected = 0, direction = 0x80000000u;
    for (int bit = 0; bit < 32; ++bit, direction ^= direction >> 1)
      if ((state >> bit) & 1u) expected ^= direction;
    ASSERT_EQ(sobol_dimension1(state), expected) << state;
  }
  EXPECT_EQ(reverse_bits32(1u), 0x80000000u);
  EXPECT_EQ(reverse_bits32(0x12345678u), 0x1e6a2c48u);
}

TEST(Sobol, EachPairOfAPixelIsA0k2NetAfterShufflingAndScrambling) {
  // Every elementary interval [i/2^a, (i+1)/2^a) × [j/2^(k−a), (j+1)/2^(k−a)) of area 2^-k
  // holds exactly one of the first 2^k points, for every split a = 0..k.
  for (int k : {4, 6, 8}) {
    const int n = 1 << k;
    for (std::uint64_t pixel : {0ull, 17ull, 123456ull})
      for (int pair = 0; pair < 5; ++pair) {
        std::vector<double> u1(n), u2(n);
        for (int s = 0; s < n; ++s) {
          SobolSampler rng(7, pixel, static_cast<std::uint64_t>(s));
          for (int p = 0; p <= pair; ++p) rng.next2d(u1[s], u2[s]);
        }
        for (int a = 0; a <= k; ++a) {
          std::vector<int> count(n, 0);
          for (int s = 0; s < n; ++s) {
            const int i = static_cast<int>(std::floor(u1[s] * (1 << a)));
            const int j = static_cast<int>(std::floor(u2[s] * (1 << (k - a))));
            ++count[static_cast<std::size_t>(i * (1 << (k - a)) + j)];
          }
          for (int c : count)
            ASSERT_EQ(c, 1) << "k " << k << " pixel " << pixel << " pair " << pair << " a " << a;
        }
      }
  }
}

// ∫∫ exp(u1) cos(u2) du1 du2 over the unit square = (e − 1) sin 1.
double smooth(double u1, double u2) { return std::exp(u1) * std::cos(u2); }
const double kSmoothIntegral = (std::exp(1.0) - 1.0) * std::sin(1.0);

template <class Rng>
std::vector<double> pixel_estimates(int pixels, int samples, int pair, std::uint64_t seed) {
  std::vector<double> est(static_cast<std::size_t>(pixels));
  for (int p = 0; p < pixels; ++p) {
    double sum = 0.0;
    for (int s = 0; s < samples; ++s) {
      Rng rng(seed, static_cast<std::uint64_t>(p), static_cast<std::uint64_t>(s));
      double u1 = 0.0, u2 = 0.0;
      for (int q = 0; q <= pair; ++q) rng.next2d(u1, u2);
      sum += smooth(u1, u2);
    }
    est[static_cast<std::size_t>(p)] = sum / samples;
  }
  return est;
}

TEST(Sobol, UnbiasedAndFarMoreAccurateThanMonteCarloOnASmoothIntegral) {
  const int pixels = 4000, samples = 64;
  // Monte Carlo's standard error per pixel: σ_f / √N with σ_f² = E[f²] − (E f)²,
  // E[f²] = (e² − 1)/2 · (1/2 + sin 2 / 4).
  const double ef2 = (std::exp(2.0) - 1.0) / 2.0 * (0.5 + std::sin(2.0) / 4.0);
  const double mc_error = std::sqrt((ef2 - kSmoothIntegral * kSmoothIntegral) / samples);
  for (int pair : {0, 3}) {
    const auto est = pixel_estimates<SobolSampler>(pixels, samples, pair, 3);
    double mean = 0.0, sq = 0.0;
    for (double e : est) {
      mean += e - kSmoothIntegral;
      sq += (e - kSmoothIntegral) * (e - kSmoothIntegral);
    }
    mean /= pixels;
    const double rms = std::sqrt(sq / pixels);
    // Unbiased: the mean error over the pixels within 4 of its own standard errors.
    EXPECT_LT(std::abs(mean), 4.0 * rms / std::sqrt(pixels)) << "pair " << pair;
    // A scrambled net's error on a smooth integrand falls as N^-3/2 against Monte Carlo's N^-1/2
    // [Owen1997]: at N = 64 it must be several times smaller; a quarter is a loose bound.
    EXPECT_LT(rms, 0.25 * mc_error) << "pair " << pair;
  }
  // The independent stream is plain Monte Carlo: its RMS error is σ_f/√N (within 10 %, the
  // sampling error of an RMS over 4000 pixels being about 1 %).
  const auto mc = pixel_estimates<Sampler>(pixels, samples, 0, 3);
  double sq = 0.0;
  for (double e : mc) sq += (e - kSmoothIntegral) * (e - kSmoothIntegral);
  EXPECT_NEAR(std::sqrt(sq / pixels) / mc_error, 1.0, 0.1);
}

TEST(Sobol, PixelsAndPairsAreDecorrelated) {
  // The same sample index in two pixels, or two pairs of one pixel, must not give the same
  // point: the correlation of u1 across 4096 (pixel, pair) draws is that of independent numbers.
  const int n = 4096;
  double sxy = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0;
  for (int p = 0; p < n; ++p) {
    SobolSampler rng(5, static_cast<std::uint64_t>(p), 0);
    double a1 = 0.0, a2 = 0.0, b1 = 0.0, b2 = 0.0;
    rng.next2d(a1, a2);
    rng.next2d(b1, b2);
    sx += a1, sy += b1, sxy += a1 * b1, sxx += a1 * a1, syy += b1 * b1;
  }
  const double cov = sxy / n - sx / n * sy / n;
  const double r = cov / std::sqrt((sxx / n - sx / n * sx / n) * (syy / n - sy / n * sy / n));
  EXPECT_LT(std::abs(r), 4.0 / std::sqrt(n));  // 4 standard errors of a null correlation
  EXPECT_NEAR(sx / n, 0.5, 4.0 * std::sqrt(1.0 / 12.0 / n));
}

}  // namespace
}  // namespace photogonio::render
