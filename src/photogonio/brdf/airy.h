#pragma once
// Reflectance of one non-absorbing dielectric film (index n_film, thickness d) between air and a
// dielectric substrate (index n_substrate): the Airy summation of the multiply reflected waves
// ([Born1999, §7.6.1 Eq 58]; [Belcour2017, §3]).
//
// With real amplitude coefficients r01 (air → film) and r12 (film → substrate) of one
// polarisation ([Born1999, §1.5.2 Eq 21]), the sign of each coefficient is its phase shift
// (0 or π: [Belcour2017, §3], dielectric interfaces), and the Airy reflectance
//   R = |(r01 + r12 e^{iΦ}) / (1 + r01 r12 e^{iΦ})|²
// equals, with x = r01 r12 and T = (1 − r01²)(1 − r12²) the product of the two intensity
// transmittances,
//   R(Φ) = 1 − T / (1 + x² + 2 x cos Φ),
// Φ = 2π · OPD / λ, OPD = 2 n_film d cos θ_t the optical path difference of one round trip in
// the film (θ_t the angle of refraction in the film). Unpolarised light: the mean of s and p.
#include <algorithm>
#include <cmath>

#include "photogonio/core/units.h"

namespace photogonio::brdf {

// The wavelength-independent parts of R for one angle of incidence (cos θ0 on the film, from air).
struct AiryTerms {
  double t_s = 0.0, x_s = 0.0;  // s polarisation: T and x
  double t_p = 0.0, x_p = 0.0;  // p polarisation
  double opd_nm = 0.0;          // 2 n_film d cos θ_t
  // Unpolarised R for cos Φ (Φ = 2π OPD / λ).
  double reflectance(double cos_phi) const {
    return 1.0 - 0.5 * (t_s / (1.0 + x_s * x_s + 2.0 * x_s * cos_phi) +
                        t_p / (1.0 + x_p * x_p + 2.0 * x_p * cos_phi));
  }
};

inline AiryTerms airy_terms(double cos_theta0, double n_film, double thickness_nm, double n_substrate) {
  const double c0 = std::clamp(cos_theta0, 0.0, 1.0);
  const double s0_2 = 1.0 - c0 * c0;
  // Snell: sin θ1 = sin θ0 / n1, sin θ2 = sin θ0 / n2 (n ≥ 1 here: no total reflection).
  const double c1 = std::sqrt(std::max(0.0, 1.0 - s0_2 / (n_film * n_film)));
  const double c2 = std::sqrt(std::max(0.0, 1.0 - s0_2 / (n_substrate * n_substrate)));
  // Born & Wolf §1.5.2 Eq 21 (n0 = 1).
  const double r01s = (c0 - n_film * c1) / (c0 + n_film * c1);
  const double r12s = (n_film * c1 - n_substrate * c2) / (n_film * c1 + n_substrate * c2);
  const double r01p = (n_film * c0 - c1) / (n_film * c0 + c1);
  const double r12p = (n_substrate * c1 - n_film * c2) / (n_substrate * c1 + n_film * c2);
  AiryTerms a;
  a.x_s = r01s * r12s;
  a.t_s = (1.0 - r01s * r01s) * (1.0 - r12s * r12s);
  a.x_p = r01p * r12p;
  a.t_p = (1.0 - r01p * r01p) * (1.0 - r12p * r12p);
  a.opd_nm = 2.0 * n_film * thickness_nm * c1;
  return a;
}

// Unpolarised film reflectance at one wavelength.
inline double airy_reflectance(double wavelength_nm, double cos_theta0, double n_film, double thickness_nm,
                               double n_substrate) {
  const AiryTerms a = airy_terms(cos_theta0, n_film, thickness_nm, n_substrate);
  return a.reflectance(std::cos(2.0 * kPi * a.opd_nm / wavelength_nm));
}

}  // namespace photogonio::brdf
