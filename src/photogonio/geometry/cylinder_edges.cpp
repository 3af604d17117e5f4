#include "photogonio/geometry/cylinder_edges.h"

#include <cmath>
#include <functional>

#include "photogonio/core/units.h"
#include "photogonio/geometry/camera_model.h"
#include "photogonio/geometry/pixel_geometry.h"

namespace photogonio::geometry {
namespace {

// Bisection of a sign change of f on [a, b] (f(a), f(b) of opposite signs) to 1e-9 px.
double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 80 && b - a > 1e-9; ++i) {
    const double m = 0.5 * (a + b);
    const double fm = f(m);
    if ((fm > 0.0) == (fa > 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// The roots of f on [lo, hi], found on a grid of `step` px and refined by bisection.
std::vector<double> roots(const std::function<double(double)>& f, double lo, double hi, double step) {
  std::vector<double> out;
  double a = lo, fa = f(lo);
  while (a < hi) {
    const double b = std::min(a + step, hi);
    const double fb = f(b);
    if (std::isfinite(fa) && std::isfinite(fb) && (fa > 0.0) != (fb > 0.0)) out.push_back(bisect(f, a, b));
    a = b;
    fa = fb;
  }
  return out;
}

}  // namespace

std::optional<double> theta_s_at_deg(const Setup& setup, double column_px, double row_px) {
  const auto sp = surface_point(setup, column_px, row_px);
  if (!sp) return std::nullopt;
  return rad_to_deg(sp->theta_s_rad);
}

PredictedEdges predict_edges(const Setup& setup, int light_index, double row_px) {
  const CameraModel cam(setup.camera);
  const double r = setup.cylinder.radius_mm;
  const Eigen::Vector3d c = cam.centre_mm();
  // The ray–circle discriminant in the XZ plane (the cylinder's axis is +Y): ≥ 0 where the ray
  // meets the cylinder, 0 on the tangent ray ([PaperIII, Eq 7]: the nearer intersection).
  const auto discriminant = [&](double col) {
    const Eigen::Vector3d d = cam.ray_world(col, row_px);
    const double a = d.x() * d.x() + d.z() * d.z();
    const double b = 2.0 * (c.x() * d.x() + c.z() * d.z());
    const double k = c.x() * c.x() + c.z() * c.z() - r * r;
    return b * b - 4.0 * a * k;
  };
  const double w = setup.camera.width_px;
  const auto tangents = roots(discriminant, -w, 2.0 * w, 2.0);
  PredictedEdges e;
  if (tangents.size() != 2) return e;
  const double left = tangents[0], right = tangents[1];
  e.axis_column_px = 0.5 * (left + right);
  const auto ts0 = theta_s_at_deg(setup, e.axis_column_px - 0.5, row_px);
  const auto ts1 = theta_s_at_deg(setup, e.axis_column_px + 0.5, row_px);
  if (ts0 && ts1) e.dtheta_s_dcolumn_deg = std::abs(*ts1 - *ts0);

  const Eigen::Vector3d lp = light_position_mm(setup.lights.at(static_cast<std::size_t>(light_index)));
  // n·(L − P) · R = P_x L_x + P_z L_z − R²: its sign is the sign of cos θ_i.
  const auto facing = [&](double col) {
    const auto sp = surface_point(setup, col, row_px);
    if (!sp) return std::numeric_limits<double>::quiet_NaN();
    return (sp->point_mm.x() * lp.x() + sp->point_mm.z() * lp.z()) / r - r;
  };
  const double inside = std::min(0.5, 0.25 * (right - left));
  const auto in_image = [&](double col) { return col >= -0.5 && col <= w - 0.5; };
  e.silhouettes.push_back({EdgeSide::kLeft, left, facing(left + inside) > 0.0, in_image(left)});
  e.silhouettes.push_back({EdgeSide::kRight, right, facing(right - inside) > 0.0, in_image(right)});
  const double lo = left + 1e-6, hi = right - 1e-6;
  if (lo < hi)
    for (double col : roots(facing, lo, hi, 2.0)) {
      PredictedTerminator t;
      t.column_px = col;
      t.lit_on_left = facing(std::max(lo, col - 1.0)) > 0.0;
      t.theta_s_deg = theta_s_at_deg(setup, col, row_px).value_or(0.0);
      e.terminators.push_back(t);
    }
  return e;
}

}  // namespace photogonio::geometry
