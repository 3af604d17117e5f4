#pragma once
// The Mitsuba 3 material the scene export writes, evaluated the way Mitsuba 3 evaluates
// it, and its least-squares fit to a reflectance model.
//
// The stand-in is Mitsuba's `blendbsdf` of a `diffuse` and a `roughconductor` BSDF, i.e.
//   f(l, v) = D_c / π + S_c · F_c(v·h) · D(h) · G₁(l) G₁(v) / (4 cosθ_l cosθ_v)
// per channel c, with D the Beckmann or GGX distribution of roughness α, G₁ Smith's masking
// function in Mitsuba's separable form (Beckmann through [Walter2007]'s rational
// approximation, Eq 27; GGX exact, Eq 34) and F the conductor Fresnel factor of a complex index
// η + ik (F = 1 for Mitsuba's `material = "none"`). D_c and S_c are the effective weights:
// blendbsdf's weight w splits them into diffuse reflectance D_c/(1 − w) and specular_reflectance
// S_c/w (mitsuba_export.h).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "photogonio/brdf/model.h"

namespace photogonio::render {

using brdf::MicrofacetDistribution;                       // beckmann | ggx (brdf/capabilities.h)
std::string distribution_name(MicrofacetDistribution d);  // "beckmann" | "ggx" (Mitsuba's spelling)

struct MitsubaStandIn {
  std::vector<double> diffuse;   // D_c per output channel (f_d = D_c/π)
  std::vector<double> specular;  // S_c per output channel
  MicrofacetDistribution distribution = MicrofacetDistribution::ggx;
  double alpha = 0.1;          // Mitsuba's alpha (Beckmann: RMS slope; GGX: Trowbridge–Reitz α)
  bool unit_fresnel = true;    // roughconductor material "none" (η = 0, k = 1: F = 1)
  std::vector<double> eta, k;  // per channel, when !unit_fresnel

  std::size_t channel_count() const { return diffuse.size(); }
  // f_r(l, v) for channel c (1/sr) in the local frame (z = normal); 0 below the surface.
  double eval(const Eigen::Vector3d& l, const Eigen::Vector3d& v, std::size_t c) const;
  // The specular term without S_c: F_c D G / (4 cosθ_l cosθ_v).
  double lobe(const Eigen::Vector3d& l, const Eigen::Vector3d& v, std::size_t c) const;
};

// Unpolarised Fresnel reflectance of a conductor with complex index η + ik at cos θ_i
// ([Born1999, §14.2]; complex-angle form of the Fresnel equations).
double fresnel_conductor(double cos_theta_i, double eta, double k);
// The conductor n + ik (n, k ≥ 0) whose normal-incidence reflectance ((n−1)² + k²)/((n+1)² + k²)
// is f0 (clamped to [0, 0.999]) and whose Fresnel factor is nearest Schlick's curve
// f0 + (1 − f0)(1 − cosθ)⁵ [Schlick1994] in least squares over cosθ ∈ [0, 1] weighted by cosθ.
// The search runs along [Gulbrandsen2014]'s family of that f0: n = g(1 − r)/(1 + r) +
// (1 − g)(1 + √r)/(1 − √r), k = √((r(n + 1)² − (n − 1)²)/(1 − r)), g ∈ [0, 1] (g = 0: the
// dielectric of that f0).
struct ConductorIndex {
  double eta = 1.5, k = 0.0;
};
ConductorIndex conductor_nearest_schlick(double f0);

// Microfacet distribution D(h) and Smith masking G₁(w, h) as Mitsuba 3 evaluates them
// ([Walter2007, Eq 25, 27, 33, 34]; isotropic).
double microfacet_d(MicrofacetDistribution d, double alpha, const Eigen::Vector3d& h);
double microfacet_g1(MicrofacetDistribution d, double alpha, const Eigen::Vector3d& w,
                     const Eigen::Vector3d& h);

// Direction pairs for measuring how far the stand-in is from the model: stratified, jittered
// points in half/difference angles (dense near the specular peak), about `count` of them;
// weight(i) is the quadrature weight of pair i for ∫∫ g(l, v) cos²θ_l cos²θ_v dω_l dω_v (the
// squared differences of f cosθ_l cosθ_v: what a picture sees, with little say for grazing
// pairs), 0 for pairs below the surface.
struct ComparisonPairs {
  brdf::DirectionBatch dirs;
  Eigen::ArrayXd weight;
};
ComparisonPairs comparison_pairs(std::size_t count, std::uint64_t seed);

// The relative L2 error ‖(f_mitsuba − f) cosθ_l cosθ_v‖ / ‖f cosθ_l cosθ_v‖ over all pairs of
// directions, summed over channels; target(i, c) = the model's f in output channels.
double relative_error(const MitsubaStandIn& s, const ComparisonPairs& pairs, const Eigen::ArrayXXd& target);

struct StandInFit {
  MitsubaStandIn standin;
  double relative_error = 0.0;  // on the fit's own direction pairs
  std::string mapping;          // how the model's parameters were carried over
  bool exact = false;           // the model is exactly a Mitsuba BSDF (lambert)
};

// Fits the stand-in to `model` seen through `to_output` (output channels × model channels: the
// colour transform, identity for camera channels): the Fresnel factor and distribution follow
// the model's own recipe (brdf::Model::stand_in_recipe: ggx → GGX with the conductor of its f0
// nearest Schlick's curve (conductor_nearest_schlick); cook-torrance → Beckmann with its η; ward → Beckmann,
// F = 1; lambert → diffuse, exact); for the others both distributions are tried with F = 1. α is searched
// (log grid + golden section), and D_c, S_c are the non-negative weighted linear least-squares solution for
// each α.
StandInFit fit_mitsuba_standin(const brdf::Model& model, const Eigen::MatrixXd& to_output, std::size_t pairs,
                               std::uint64_t seed);

// The same least-squares fit with the Fresnel factor fixed at 1 and one given distribution, α
// searched up to alpha_max (a renderer whose lobe is colour × D G₁ G₁ / (4 cosθ_l cosθ_v), e.g.
// Cycles' Glossy BSDF, whose roughness r gives α = r² ≤ 1). Lambert maps exactly.
StandInFit fit_unit_fresnel_standin(const brdf::Model& model, const Eigen::MatrixXd& to_output,
                                    std::size_t pairs, std::uint64_t seed,
                                    MicrofacetDistribution distribution, double alpha_max);

}  // namespace photogonio::render
