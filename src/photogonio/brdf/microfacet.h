#pragma once
// Microfacet building blocks shared by cook-torrance, abc, ggx and thin-film.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace photogonio::brdf::detail {

// The unit half vector h = (l + v)/|l + v| of two directions above the surface [Walter2007, Eq 13].
struct HalfVector {
  double x, y, z;
};
inline HalfVector half_vector(double lx, double ly, double lz, double vx, double vy, double vz) {
  const double hx = lx + vx, hy = ly + vy, hz = lz + vz;
  const double inv_len = 1.0 / std::sqrt(hx * hx + hy * hy + hz * hz);
  return {hx * inv_len, hy * inv_len, hz * inv_len};
}

// Exact unpolarised Fresnel reflectance of a dielectric, c = v·h, g² = η² + c² − 1
// ([Cook1982, §4]; [Sole2019, Eq 2.16] with g squared as in the original).
inline double fresnel_unpolarised(double c, double eta) {
  const double g2 = eta * eta + c * c - 1.0;
  if (g2 <= 0.0) return 1.0;  // total internal reflection (η < 1)
  const double g = std::sqrt(g2);
  const double a = (g - c) / (g + c);
  const double b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
  return 0.5 * a * a * (1.0 + b * b);
}

// Cook–Torrance geometric attenuation G = min(1, 2(n·h)(n·v)/c, 2(n·h)(n·l)/c) [Sole2019, Eq 2.17].
inline double cook_torrance_g(double nh, double nl, double nv, double c) {
  const double k = 2.0 * nh / c;
  return std::min(1.0, std::min(k * nv, k * nl));
}

// Schlick's Fresnel approximation F = f0 + (1 − f0)(1 − c)⁵ [Schlick1994, Eq 24].
inline double fresnel_schlick(double c, double f0) {
  const double m = 1.0 - c;
  const double m2 = m * m;
  return f0 + (1.0 - f0) * m2 * m2 * m;
}

// Trowbridge–Reitz D = 1 / (π αx αy ((h_x/αx)² + (h_y/αy)² + h_z²)²) for a unit h
// [Heitz2014, Eq 85].
inline double ggx_d(double hx, double hy, double hz, double ax, double ay) {
  const double t = hx * hx / (ax * ax) + hy * hy / (ay * ay) + hz * hz;
  return 1.0 / (std::numbers::pi * ax * ay * t * t);
}
// Smith Λ(w) = (−1 + √(1 + (αx² w_x² + αy² w_y²)/w_z²))/2 [Heitz2014, Eq 86].
inline double ggx_lambda(double wx, double wy, double wz, double ax, double ay) {
  return 0.5 * (-1.0 + std::sqrt(1.0 + (ax * ax * wx * wx + ay * ay * wy * wy) / (wz * wz)));
}

// Beckmann Λ(a) = (erf(a) − 1)/2 + e^{−a²}/(2a√π), a = 1/(α tan θ) (Heitz 2014, Eq 72).
inline double beckmann_lambda(double cos_theta, double alpha) {
  const double c2 = cos_theta * cos_theta;
  const double tan_theta = std::sqrt(std::max(0.0, 1.0 - c2)) / cos_theta;
  if (!(tan_theta > 0.0)) return 0.0;
  const double a = 1.0 / (alpha * tan_theta);
  return 0.5 * (std::erf(a) - 1.0) + std::exp(-a * a) / (2.0 * a * std::sqrt(std::numbers::pi));
}

}  // namespace photogonio::brdf::detail
