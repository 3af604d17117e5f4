#include "photogonio/colour/colorimetry.h"

#include <algorithm>
#include <cmath>

#include "photogonio/core/units.h"

namespace photogonio::colour {

namespace {

// The summation grid: `step_nm` steps over the illuminant's range within the CMF's 360–830 nm.
std::vector<double> summation_grid(const Spectrum& illuminant, const ColourMatchingFunctions& c,
                                   double step_nm) {
  const double lo = std::max(illuminant.wavelength_nm.front(), c.y.wavelength_nm.front());
  const double hi = std::min(illuminant.wavelength_nm.back(), c.y.wavelength_nm.back());
  const double first = std::ceil(lo / step_nm - 1e-9) * step_nm;
  return regular_grid(first, hi, step_nm);
}

// Per-wavelength weights S(λ) x̄(λ) w(λ) etc., normalised by k = 100 / Σ S ȳ w
// [CIE015:2018, Eq 7.2].
struct Weights {
  std::vector<double> grid, wx, wy, wz;
};
Weights weights(const Spectrum& illuminant, Observer observer, Integration rule, double step_nm) {
  const ColourMatchingFunctions& c = cmf(observer);
  Weights w;
  if (illuminant.empty()) return w;
  w.grid = summation_grid(illuminant, c, step_nm);
  const auto q = quadrature_weights(w.grid, rule);
  double sum_y = 0.0;
  for (std::size_t i = 0; i < w.grid.size(); ++i) {
    const double l = w.grid[i];
    const double s = illuminant.at(l) * q[i];
    w.wx.push_back(s * c.x.at(l));
    w.wy.push_back(s * c.y.at(l));
    w.wz.push_back(s * c.z.at(l));
    sum_y += w.wy.back();
  }
  const double k = sum_y > 0.0 ? 100.0 / sum_y : 0.0;
  for (std::size_t i = 0; i < w.grid.size(); ++i) {
    w.wx[i] *= k;
    w.wy[i] *= k;
    w.wz[i] *= k;
  }
  return w;
}

constexpr double kEpsilon = 216.0 / 24389.0;  // (6/29)³, [CIE015:2018, Eq 8.1]
constexpr double kKappa = 24389.0 / 27.0;     // (29/3)³

double lab_f(double t) { return t > kEpsilon ? std::cbrt(t) : (kKappa * t + 16.0) / 116.0; }
double lab_f_inverse(double f) {
  const double f3 = f * f * f;
  return f3 > kEpsilon ? f3 : (116.0 * f - 16.0) / kKappa;
}

}  // namespace

XYZ reflectance_to_xyz(const Spectrum& reflectance, const Spectrum& illuminant, Observer observer,
                       Integration rule, double step_nm) {
  const Weights w = weights(illuminant, observer, rule, step_nm);
  XYZ out;
  for (std::size_t i = 0; i < w.grid.size(); ++i) {
    const double r = reflectance.at_clamped(w.grid[i]);
    out.X += w.wx[i] * r;
    out.Y += w.wy[i] * r;
    out.Z += w.wz[i] * r;
  }
  return out;
}

XYZ white_point(const Spectrum& illuminant, Observer observer, Integration rule, double step_nm) {
  const Weights w = weights(illuminant, observer, rule, step_nm);
  XYZ out;
  for (std::size_t i = 0; i < w.grid.size(); ++i) {
    out.X += w.wx[i];
    out.Y += w.wy[i];
    out.Z += w.wz[i];
  }
  return out;
}

XYZ radiance_to_xyz(const Spectrum& radiance, Observer observer, Integration rule, double k_m) {
  const ColourMatchingFunctions& c = cmf(observer);
  XYZ out;
  if (radiance.empty()) return out;
  const auto grid = summation_grid(radiance, c, 1.0);
  const auto q = quadrature_weights(grid, rule);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double l = grid[i];
    const double e = radiance.at(l) * q[i];  // [CIE015:2018, Eq 7.3]: X = K_m Σ L_e,λ x̄ Δλ
    out.X += e * c.x.at(l);
    out.Y += e * c.y.at(l);
    out.Z += e * c.z.at(l);
  }
  out.X *= k_m;
  out.Y *= k_m;
  out.Z *= k_m;
  return out;
}

TristimulusWeights::TristimulusWeights(const Spectrum& illuminant, Observer observer,
                                       const std::vector<double>& grid_nm, Integration rule, double step_nm)
    : grid_nm_(grid_nm), wx_(grid_nm.size(), 0.0), wy_(grid_nm.size(), 0.0), wz_(grid_nm.size(), 0.0) {
  const Weights w = weights(illuminant, observer, rule, step_nm);
  const std::size_t n = grid_nm_.size();
  if (n == 0) return;
  // Fold the linear interpolation (and end-value extension) of R into the weights.
  for (std::size_t i = 0; i < w.grid.size(); ++i) {
    const double l = w.grid[i];
    std::size_t lo = 0, hi = 0;
    double t = 0.0;
    if (n == 1 || l <= grid_nm_.front()) {
      lo = hi = 0;
    } else if (l >= grid_nm_.back()) {
      lo = hi = n - 1;
    } else {
      hi = static_cast<std::size_t>(std::upper_bound(grid_nm_.begin(), grid_nm_.end(), l) - grid_nm_.begin());
      lo = hi - 1;
      t = (l - grid_nm_[lo]) / (grid_nm_[hi] - grid_nm_[lo]);
    }
    wx_[lo] += (1.0 - t) * w.wx[i];
    wy_[lo] += (1.0 - t) * w.wy[i];
    wz_[lo] += (1.0 - t) * w.wz[i];
    wx_[hi] += t * w.wx[i];
    wy_[hi] += t * w.wy[i];
    wz_[hi] += t * w.wz[i];
    white_.X += w.wx[i];
    white_.Y += w.wy[i];
    white_.Z += w.wz[i];
  }
}

XYZ TristimulusWeights::operator()(const double* reflectance) const {
  XYZ out;
  for (std::size_t i = 0; i < grid_nm_.size(); ++i) {
    out.X += wx_[i] * reflectance[i];
    out.Y += wy_[i] * reflectance[i];
    out.Z += wz_[i] * reflectance[i];
  }
  return out;
}

XyY xyz_to_xyy(const XYZ& c, double black_x, double black_y) {
  const double sum = c.X + c.Y + c.Z;
  if (sum == 0.0) return {black_x, black_y, 0.0};
  return {c.X / sum, c.Y / sum, c.Y};  // [CIE015:2018, Eq 7.5]
}

XYZ xyy_to_xyz(const XyY& c) {
  if (c.y == 0.0) return {0.0, 0.0, 0.0};
  return {c.x * c.Y / c.y, c.Y, (1.0 - c.x - c.y) * c.Y / c.y};
}

Lab xyz_to_lab(const XYZ& c, const XYZ& white) {
  // [CIE015:2018, Eq 8.1–8.2].
  const double fx = lab_f(c.X / white.X);
  const double fy = lab_f(c.Y / white.Y);
  const double fz = lab_f(c.Z / white.Z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

XYZ lab_to_xyz(const Lab& lab, const XYZ& white) {
  const double fy = (lab.L + 16.0) / 116.0;
  const double fx = fy + lab.a / 500.0;
  const double fz = fy - lab.b / 200.0;
  return {white.X * lab_f_inverse(fx), white.Y * lab_f_inverse(fy), white.Z * lab_f_inverse(fz)};
}

LCh lab_to_lch(const Lab& lab) {
  // [CIE015:2018, Eq 8.3–8.4].
  double h = rad_to_deg(std::atan2(lab.b, lab.a));
  if (h < 0.0) h += 360.0;
  return {lab.L, std::hypot(lab.a, lab.b), h};
}

Lab lch_to_lab(const LCh& c) {
  const double h = deg_to_rad(c.h_deg);
  return {c.L, c.C * std::cos(h), c.C * std::sin(h)};
}

UV xyz_to_uv(const XYZ& c) {
  const double d = c.X + 15.0 * c.Y + 3.0 * c.Z;  // [CIE015:2018, Eq 8.8]
  if (d == 0.0) return {0.0, 0.0};
  return {4.0 * c.X / d, 9.0 * c.Y / d};
}

}  // namespace photogonio::colour
