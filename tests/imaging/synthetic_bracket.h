#pragma once
// A synthetic exposure bracket of a glossy highlight with a known radiance field (tests only):
// a diffuse base per channel plus a Gaussian specular lobe, and a small patch so bright that
// it saturates every exposure. Sensor: Poisson shot noise (gain e-/DN), Gaussian read noise,
// black level, rounding to whole DN, clipping at the white level.
#include <cmath>
#include <random>
#include <vector>

#include "photogonio/imaging/image.h"

namespace photogonio::imaging::bracket_fixture {

struct BracketSpec {
  int width = 512, height = 24;
  std::vector<double> exposures_s = {0.001, 0.004, 0.016, 0.064};
  double diffuse_dn_per_s[3] = {600, 1500, 2400};
  double peak_dn_per_s = 2.0e6;  // specular lobe peak (all channels, times a tint)
  double lobe_centre_x = 256, lobe_sigma_x = 30;
  int hot_begin = 10, hot_end = 14;  // columns saturated in every exposure
  double hot_dn_per_s = 1.0e8;
  double gain_e_per_dn = 2.0, read_noise_dn = 3.0;
  double black_dn = 512, white_dn = 16383;
  bool noise = true, quantise = true;
  unsigned seed = 7;
};

inline double true_radiance(const BracketSpec& s, int x, int y, int c) {
  if (x >= s.hot_begin && x < s.hot_end) return s.hot_dn_per_s;
  const double tint[3] = {1.0, 0.85, 0.7};
  const double dx = (x - s.lobe_centre_x) / s.lobe_sigma_x;
  const double dy = (y - s.height / 2.0) / 40.0;  // a slight variation down the rows
  return s.diffuse_dn_per_s[c] * (1.0 + 0.05 * dy) + s.peak_dn_per_s * tint[c] * std::exp(-0.5 * dx * dx);
}

inline Image truth_image(const BracketSpec& s) {
  Image img(s.width, s.height, 3);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = static_cast<float>(true_radiance(s, x, y, c));
  img.meta.channel_names = {"r", "g", "b"};
  return img;
}

// Images as read_image would return them: black-subtracted DN, exposure and levels in meta.
inline std::vector<Image> make_bracket(const BracketSpec& s) {
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> read(0.0, s.read_noise_dn);
  std::vector<Image> out;
  for (std::size_t k = 0; k < s.exposures_s.size(); ++k) {
    const double t = s.exposures_s[k];
    Image img(s.width, s.height, 3);
    img.meta.exposure_s = t;
    img.meta.black_level_dn = s.black_dn;
    img.meta.white_level_dn = s.white_dn;
    img.meta.channel_names = {"r", "g", "b"};
    img.meta.source = "synthetic-" + std::to_string(k) + ".tif";
    img.meta.source_height = s.height;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x)
        for (int c = 0; c < 3; ++c) {
          const double mean_dn = true_radiance(s, x, y, c) * t;
          double dn = mean_dn;
          if (s.noise) {
            const double electrons = mean_dn * s.gain_e_per_dn;
            // Poisson for the shot noise (a normal beyond 1e7 e-, where it is indistinguishable).
            const double e = electrons < 1e7
                                 ? double(std::poisson_distribution<long long>(electrons)(rng))
                                 : electrons + std::sqrt(electrons) * std::normal_distribution<double>()(rng);
            dn = e / s.gain_e_per_dn + read(rng);
          }
          double raw = dn + s.black_dn;
          if (s.quantise) raw = std::round(raw);
          raw = std::clamp(raw, 0.0, s.white_dn);
          img.at(x, y, c) = static_cast<float>(raw - s.black_dn);
        }
    out.push_back(std::move(img));
  }
  return out;
}

}  // namespace photogonio::imaging::bracket_fixture
