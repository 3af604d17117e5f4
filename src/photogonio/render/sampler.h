#pragma once
// Per-pixel, per-sample random numbers: every sample's stream is a pure function of
// (seed, pixel, sample index), so the image does not depend on how threads are scheduled.
#include <cstdint>

namespace photogonio::render {

// SplitMix64 [Steele2014]:
// a 64-bit state advanced by the golden-ratio increment and finalised by a bijective mix.
inline std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Sampler {
 public:
  Sampler(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample)
      : state_(splitmix64_mix(seed ^
                              splitmix64_mix(pixel * 0x9e3779b97f4a7c15ULL + splitmix64_mix(sample + 1)))) {}
  // Uniform in [0, 1) with 53 random bits.
  double next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return static_cast<double>(splitmix64_mix(state_) >> 11) * 0x1.0p-53;
  }
  // Two successive numbers.
  void next2d(double& u1, double& u2) {
    u1 = next();
    u2 = next();
  }

 private:
  std::uint64_t state_;
};

}  // namespace photogonio::render
