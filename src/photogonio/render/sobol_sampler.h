#pragma once
// Low-discrepancy sample points for the integrator: every pair of dimensions a pixel asks for
// (the pixel jitter, then per bounce the light sample and the material sample) is the first two
// dimensions of the Sobol (0,2)-sequence [Sobol1967], index-shuffled and Owen-scrambled by a
// hash of (seed, pixel, pair) [Burley2020]. Each pair's first 2^k samples of a pixel form
// a (0,k,2)-net: every elementary interval of area 2^-k holds exactly one point, so a smooth
// integrand's error falls faster than Monte Carlo's N^-1/2, and the scrambling keeps the
// estimator unbiased and the pixels' errors independent.
#include <cstdint>

namespace photogonio::render {

// Reverses the 32 bits of x.
std::uint32_t reverse_bits32(std::uint32_t x);
// The first two Sobol dimensions at `index` as 32-bit fractions: the van der Corput sequence
// (generator matrix = identity) and the dimension of primitive polynomial x + 1 (its
// direction numbers v_{j+1} = v_j ⊕ (v_j >> 1), v_1 = 2^31) [Sobol1967].
std::uint32_t sobol_dimension0(std::uint32_t index);
std::uint32_t sobol_dimension1(std::uint32_t index);
// A nested uniform scramble of x's bits, from the most significant down, keyed by `seed`: the
// Laine–Karras hash applied to the reversed bits [Burley2020].
std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed);

// One sample of one pixel: successive 2D points of the shuffled, scrambled Sobol sequence.
class SobolSampler {
 public:
  SobolSampler(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample);
  // The next pair of dimensions, each in [0, 1).
  void next2d(double& u1, double& u2);

 private:
  std::uint64_t key_;             // hash of (seed, pixel)
  std::uint32_t reversed_index_;  // the sample index, bits reversed
  std::uint32_t pair_ = 0;
};

}  // namespace photogonio::render
