#include "photogonio/measure/edge_columns.h"

#include <algorithm>
#include <cmath>

#include "photogonio/geometry/batch_geometry.h"

namespace photogonio::measure {

EdgeColumns simple_edge_columns(const geometry::Setup& setup, const std::string& light_id, double row,
                                const std::vector<float>& profile) {
  EdgeColumns e;
  std::size_t li = 0;
  while (li < setup.lights.size() && setup.lights[li].id != light_id) ++li;
  if (li == setup.lights.size() || profile.empty()) return e;
  const geometry::RowGeometry g = geometry::row_geometry(setup, row);
  const int w = static_cast<int>(g.size());
  int h0 = -1, h1 = -1;
  for (int k = 0; k < w; ++k)
    if (g.hit[static_cast<std::size_t>(k)]) {
      if (h0 < 0) h0 = k;
      h1 = k;
    }
  if (h0 < 0) return e;
  const auto& irr = g.light[li].irradiance_rel;
  auto lit = [&](int k) {
    return k >= 0 && k < w && g.hit[static_cast<std::size_t>(k)] && irr[static_cast<std::size_t>(k)] > 0.0;
  };
  // The lit side: the silhouette column with light on it (the brighter edge when both are lit).
  const bool right_lit =
      lit(h1) && (!lit(h0) || irr[static_cast<std::size_t>(h1)] >= irr[static_cast<std::size_t>(h0)]);
  const bool any_lit = lit(h0) || lit(h1);
  const int dir = right_lit ? -1 : 1;  // from the lit silhouette into the cylinder
  const int edge = right_lit ? h1 : h0;
  double peak = 0.0;
  for (int k = h0; k <= h1; ++k)
    peak = std::max(peak, static_cast<double>(profile[static_cast<std::size_t>(k)]));
  if (!(peak > 0.0)) return e;
  if (any_lit) {
    e.silhouette_predicted = edge - dir * 0.5;
    // Measured: coming from outside the cylinder, the half-height crossing of the step up to
    // the level 3 columns inside the first bright column.
    const int start = edge - dir * 8;
    for (int k = std::clamp(start, 0, w - 1); k >= 0 && k < w; k += dir) {
      if (profile[static_cast<std::size_t>(k)] < 0.05 * peak) continue;
      const int inner = std::clamp(k + 3 * dir, 0, w - 1);
      const double level = 0.5 * profile[static_cast<std::size_t>(inner)];
      const int prev = k - dir;
      if (prev < 0 || prev >= w) break;
      const double a = profile[static_cast<std::size_t>(prev)], b = profile[static_cast<std::size_t>(k)];
      if (b > a && level > a)
        e.silhouette_measured = prev + dir * std::clamp((level - a) / (b - a), 0.0, 1.0);
      break;
    }
  }
  // The terminator: between a lit column and an unlit one inside the cylinder's picture.
  for (int k = h0; k < h1; ++k)
    if (lit(k) != lit(k + 1)) {
      e.terminator_predicted = k + 0.5;
      // Measured: a line through the ramp's columns between 3 % and 25 % of the peak on the lit
      // side nearest the terminator, in θ_S (where cos θ_i is nearly linear), extrapolated to
      // zero and mapped back to a column.
      const int into_lit = lit(k) ? -1 : 1;
      const int first_lit = lit(k) ? k : k + 1;
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      int n = 0;
      for (int j = first_lit + into_lit * 12, steps = 0; steps < 400 && j >= h0 && j <= h1;
           j += into_lit, ++steps) {
        const double v = profile[static_cast<std::size_t>(j)];
        if (v > 0.25 * peak) break;
        if (v < 0.03 * peak) continue;
        const double t = g.theta_s_rad[static_cast<std::size_t>(j)];
        sx += t, sy += v, sxx += t * t, sxy += t * v, ++n;
      }
      if (n >= 3) {
        const double den = n * sxx - sx * sx;
        const double slope = (n * sxy - sx * sy) / den;
        const double icpt = (sy - slope * sx) / n;
        const double theta0 = slope != 0.0 ? -icpt / slope : std::numeric_limits<double>::quiet_NaN();
        // θ_S increases with the column across the cylinder's picture.
        for (int j = h0; j < h1 && std::isfinite(theta0); ++j) {
          const double t0 = g.theta_s_rad[static_cast<std::size_t>(j)],
                       t1 = g.theta_s_rad[static_cast<std::size_t>(j + 1)];
          if ((theta0 - t0) * (theta0 - t1) <= 0.0 && t1 != t0) {
            e.terminator_measured = j + (theta0 - t0) / (t1 - t0);
            break;
          }
        }
      }
      break;
    }
  return e;
}

}  // namespace photogonio::measure
