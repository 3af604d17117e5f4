#pragma once
// The built-in spectral materials: a Lambertian base with a spectral albedo plus one
// microfacet specular lobe (GGX distribution, Smith masking) whose Fresnel term is spectral:
//   β(λ; l, v) = ρ_d(λ) + π · D(h) G(l, v) F(λ, cos θ_d) / (4 cos θ_i cos θ_r)
// ([Walter2007, Eq 20] (f_r), [Walter2007, Eq 33] (D_GGX), [Walter2007, Eq 34] (G1);
// β = π f_r), θ_d the angle between l and the half vector h.
#include <functional>
#include <string>
#include <vector>

#include "photogonio/simulate/material.h"

namespace photogonio::simulate {

// Fresnel reflectance at wavelength λ (nm) for cos θ_d.
enum class FresnelKind {
  kSchlick,   // F = F0(λ) + (1 − F0(λ)) (1 − cos θ_d)^5 [Schlick1994, Eq 15]
  kThinFilm,  // Airy summation, film of index n_film, thickness d on a substrate [Born1999, §7.6]
  kTwoFilms,  // two stacked films (the outer one of kThinFilm, an inner one under it) on a substrate
};

struct SpectralMaterialParams {
  std::string name;
  std::function<double(double)> diffuse;  // ρ_d(λ) (radiance factor of the Lambertian base)
  FresnelKind fresnel = FresnelKind::kSchlick;
  std::function<double(double)> f0;      // Schlick: F0(λ)
  double film_index = 1.45;              // thin film: refractive index of the film
  double film_thickness_nm = 330.0;      // thin film: thickness
  double substrate_index = 1.9;          // thin film: refractive index of the substrate (real)
  double inner_film_index = 1.45;        // two films: the inner film's index (between film and substrate)
  double inner_film_thickness_nm = 0.0;  // two films: its thickness
  double specular_weight = 1.0;          // lobe scale (≤ 1: a partly covering clear coat)
  double alpha = 0.2;                    // GGX roughness (α = r²)
  std::string description;               // one line for docs / JSON
};

class SpectralMaterial : public Material {
 public:
  explicit SpectralMaterial(SpectralMaterialParams p) : p_(std::move(p)) {}
  std::string name() const override { return p_.name; }
  bool spectral() const override { return true; }
  void radiance_factor_spectral(const brdf::DirectionBatch& dirs, const std::vector<double>& grid_nm,
                                Eigen::ArrayXXd& out) const override;
  nlohmann::json to_json() const override;

  // The lobe's Fresnel reflectance at λ and cos θ_d (exposed for tests).
  double fresnel(double wavelength_nm, double cos_theta_d) const;
  const SpectralMaterialParams& params() const { return p_; }

 private:
  SpectralMaterialParams p_;
};

// The parameters of a built-in material by name; InputError when unknown.
SpectralMaterialParams builtin_material_params(const std::string& name);

// Thin-film reflectance (unpolarised: mean of s and p) of a non-absorbing film of index n1 and
// thickness d between air and a substrate of index n2, at wavelength λ and angle of incidence
// with cos θ0 (Airy; [Born1999, §7.6.1, Eq 58]).
double thin_film_reflectance(double wavelength_nm, double cos_theta0, double n1, double thickness_nm,
                             double n2);

// The same for two stacked non-absorbing films, air | n1, d1 | n2, d2 | substrate n3: the Airy
// summation applied twice, the inner film and the substrate taken as one interface of complex
// amplitude reflectance ([Born1999, §7.6.1 Eq 58] applied recursively, which is the
// characteristic-matrix result of [Born1999, §1.6.3] for two layers).
double two_film_reflectance(double wavelength_nm, double cos_theta0, double n1, double d1_nm, double n2,
                            double d2_nm, double n3);

}  // namespace photogonio::simulate
