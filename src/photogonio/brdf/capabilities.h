#pragma once
// What a model says about itself to the modules that use it, so that they ask the model
// instead of testing its name: its capability flags (sampling, isotropy, spectral channels,
// reciprocity) and the recipe of its stand-in in a renderer's diffuse + microfacet material.
#include <string>
#include <vector>

#include "photogonio/core/enum_names.h"

namespace photogonio::brdf {

struct ModelCapabilities {
  // sample()/pdf() draw from the model's own lobe (mixed with cosine sampling), not from the
  // cosine-weighted hemisphere only. Depends on the instance: a lobe of weight 0 is not drawn.
  bool samples_lobe = false;
  // f_r(l, v) is unchanged when l and v turn together about the normal (no alpha_x ≠ alpha_y,
  // no cx ≠ cy).
  bool isotropic = true;
  // The channels are wavelengths and f_r is defined per wavelength; otherwise they are colour
  // channels (r, g, b, camera channels, X, Y, Z) whatever their names.
  bool spectral = false;
  // f(l, v) = f(v, l) by construction (Helmholtz reciprocity; brdf check measures it).
  bool reciprocal = true;
};

// A microfacet normal distribution: Beckmann or Trowbridge–Reitz ("ggx", [Walter2007]).
enum class MicrofacetDistribution { beckmann, ggx };
inline constexpr EnumEntry<MicrofacetDistribution> kMicrofacetDistributionNames[] = {
    {MicrofacetDistribution::beckmann, "beckmann"}, {MicrofacetDistribution::ggx, "ggx"}};
constexpr EnumTable<MicrofacetDistribution> enum_table(MicrofacetDistribution) {
  return {"microfacet distribution", kMicrofacetDistributionNames};
}

// How a model maps onto a renderer's blend of a Lambertian and a rough-conductor microfacet
// BSDF (Mitsuba 3's blendbsdf(diffuse, roughconductor); render/mitsuba_bsdf.h fits it).
struct StandInRecipe {
  // The model is kd/π exactly: the diffuse reflectance is the parameter "kd", nothing is fitted.
  bool exact_diffuse = false;
  // The distributions tried for the lobe; the one of least error is kept.
  std::vector<MicrofacetDistribution> distributions{MicrofacetDistribution::ggx,
                                                    MicrofacetDistribution::beckmann};
  // Per model channel, the normal-incidence Fresnel reflectance F0 of the model's dielectric
  // Fresnel term: the stand-in takes the exact Fresnel factor of η = (1 + √F0)/(1 − √F0), k = 0
  // (but see fresnel_schlick).
  // Empty: F = 1 (Mitsuba's material "none").
  std::vector<double> fresnel_f0;
  // The model's Fresnel term is Schlick's curve of fresnel_f0 [Schlick1994]: the stand-in takes
  // the conductor n + ik (n, k ≥ 0) with the same F0 whose exact Fresnel factor is nearest that
  // curve, instead of the dielectric of the same F0.
  bool fresnel_schlick = false;
  // How the parameters are carried over, for the export's metadata; "{eta}" and "{k}" stand for
  // the lists of the stand-in's η and k in output channels.
  std::string mapping;
};

}  // namespace photogonio::brdf
