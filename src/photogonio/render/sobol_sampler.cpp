#include "photogonio/render/sobol_sampler.h"

#include "photogonio/render/sampler.h"

namespace photogonio::render {

std::uint32_t reverse_bits32(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

std::uint32_t sobol_dimension0(std::uint32_t index) { return reverse_bits32(index); }

namespace {

// The Laine–Karras hash: each step mixes only lower bits into higher ones, so on reversed bits
// a bit's flip depends only on the bits above it — a nested uniform (Owen) scramble.
std::uint32_t laine_karras(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

// Pascal's triangle mod 2 applied to the bits (see sobol_dimension1): bit i becomes the XOR of
// the bits j ⊇ i.
std::uint32_t superset_xor(std::uint32_t y) {
  y ^= (y >> 1) & 0x55555555u;
  y ^= (y >> 2) & 0x33333333u;
  y ^= (y >> 4) & 0x0f0f0f0fu;
  y ^= (y >> 8) & 0x00ff00ffu;
  y ^= (y >> 16) & 0x0000ffffu;
  return y;
}

}  // namespace

std::uint32_t sobol_dimension1(std::uint32_t index) {
  // The generator matrix is Pascal's triangle mod 2: by Lucas' theorem C(j, i) is odd exactly
  // when the bits of i are a subset of those of j, so fraction bit i is the XOR of the index
  // bits j ⊇ i — a superset transform, five shift-and-mask steps instead of a loop over bits.
  return reverse_bits32(superset_xor(index));
}

std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed) {
  return reverse_bits32(laine_karras(reverse_bits32(x), seed));
}

SobolSampler::SobolSampler(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample)
    : key_(splitmix64_mix(seed ^ splitmix64_mix(pixel * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL))),
      reversed_index_(reverse_bits32(static_cast<std::uint32_t>(sample))) {}

void SobolSampler::next2d(double& u1, double& u2) {
  const std::uint64_t h = splitmix64_mix(key_ + 0x9e3779b97f4a7c15ULL * (pair_ + 1));
  ++pair_;
  // index' = nested_uniform_scramble(index, seed): shuffled per pixel and pair, so that the pairs
  // are not correlated with one another; its low k bits still run through every value over 2^k
  // samples (and the high bits stay fixed), which keeps the net.
  const std::uint32_t index = reverse_bits32(laine_karras(reversed_index_, static_cast<std::uint32_t>(h)));
  // Then each coordinate Owen-scrambled: nested_uniform_scramble(sobol_dimension0(index)) and
  // nested_uniform_scramble(sobol_dimension1(index)), with the reversals that cancel left out.
  const std::uint32_t h2 = static_cast<std::uint32_t>(h >> 32);
  const std::uint32_t x = reverse_bits32(laine_karras(index, h2));
  const std::uint32_t y = reverse_bits32(laine_karras(superset_xor(index), h2 * 0x2545f491u + 0x9e3779b9u));
  constexpr double kTwoToMinus32 = 0x1.0p-32;
  // A 32-bit fraction plus half a unit of its last place: never exactly 0 or 1.
  u1 = (static_cast<double>(x) + 0.5) * kTwoToMinus32;
  u2 = (static_cast<double>(y) + 0.5) * kTwoToMinus32;
}

}  // namespace photogonio::render
