#pragma once
// The spectral side of the thin-film model: per-channel weights that turn a reflectance defined
// per wavelength into a camera channel's value under a light,
//   F_k = Σ_i W(i, k) F(λ_i),  W(i, k) = Q_k(λ_i) I(λ_i) Δλ_i / Σ_j Q_k(λ_j) I(λ_j) Δλ_j
// [PaperVI, Eq 4–5], on a grid uniform in wavenumber ν = 1/λ over 380–780 nm.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "photogonio/brdf/airy.h"

namespace photogonio::brdf {

struct SpectralChannels {
  static constexpr double kFirstNm = 380.0, kLastNm = 780.0;
  // 201 samples: Δν = 6.7e-6 /nm, 18 samples per fringe period 1/OPD at the largest optical path
  // difference of the search range (OPD = 2 · 2.8 · 1500 nm), so that a channel's value is a
  // smooth function of d over the whole range.
  static constexpr std::size_t kSamples = 201;

  // camera: "generic" or an SSF CSV; spd: "A" | "D50" | "D65" | "E" | a spectrum CSV.
  // InputError for "rgb" (no sensitivities) and for a channel that sees nothing of the light.
  SpectralChannels(const std::string& camera, const std::string& spd);

  std::string camera_spec, spd_spec;
  std::vector<std::string> channels;
  double nu_first = 0.0, nu_step = 0.0;  // ν_i = nu_first + i nu_step (1/nm; nu_step < 0)
  Eigen::MatrixXd weights;               // kSamples × channels, columns sum to 1

  // The film's unpolarised Airy reflectance in each channel (out: one value per channel).
  void film_reflectance(const AiryTerms& a, double* out) const;
};

}  // namespace photogonio::brdf
