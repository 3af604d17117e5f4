#include "photogonio/geometry/cylinder_edges.h"

#include <cmath>

#include <gtest/gtest.h>

#include "photogonio/core/units.h"
#include "photogonio/geometry/pixel_geometry.h"

namespace photogonio::geometry {
namespace {

// On the optical centre's row of an untilted pinhole, the tangent rays leave the camera at
// ±asin(R/d_C) from the line to the axis; a camera yawed by ψ sees them at ±asin(R/d_C) − ψ
// from its optical axis: column = c_x + f tan(±asin(R/d_C) − ψ).
TEST(CylinderEdges, SilhouettesAreTheTangentRays) {
  for (double yaw_deg : {0.0, 2.0, -1.3}) {
    geometry::Setup s = default_setup({-20.0});
    s.camera.yaw_deg = yaw_deg;
    const double alpha = std::asin(s.cylinder.radius_mm / s.camera.distance_mm);
    const double psi = deg_to_rad(yaw_deg);
    const PredictedEdges e = predict_edges(s, 0, s.camera.principal_y_px);
    ASSERT_EQ(e.silhouettes.size(), 2u);
    EXPECT_EQ(e.silhouettes[0].side, EdgeSide::kLeft);
    EXPECT_NEAR(e.silhouettes[0].column_px,
                s.camera.principal_x_px + s.camera.focal_px * std::tan(-alpha - psi), 1e-6);
    EXPECT_NEAR(e.silhouettes[1].column_px,
                s.camera.principal_x_px + s.camera.focal_px * std::tan(alpha - psi), 1e-6);
    // A light at θ_L = −20° (image-left) lights the left silhouette, not the right one.
    EXPECT_TRUE(e.silhouettes[0].lit);
    EXPECT_FALSE(e.silhouettes[1].lit);
  }
}

// For a light at the axis' height the terminator is where the tangent from the light touches the
// cylinder: θ_S = θ_L ± acos(R/d_L); only θ_L + acos(R/d_L) is on the visible side for θ_L = −20°.
TEST(CylinderEdges, TheTerminatorIsWhereTheTangentFromTheLightTouches) {
  const geometry::Setup s = default_setup({-20.0, 0.0});
  const PredictedEdges e = predict_edges(s, 0, s.camera.principal_y_px);
  ASSERT_EQ(e.terminators.size(), 1u);
  EXPECT_NEAR(e.terminators[0].theta_s_deg, -20.0 + rad_to_deg(std::acos(56.0 / 1922.0)), 1e-6);
  EXPECT_TRUE(e.terminators[0].lit_on_left);
  // θ_L = 0: both terminators (±88.3°) lie beyond the silhouettes (±84.9°); both silhouettes lit.
  const PredictedEdges f = predict_edges(s, 1, s.camera.principal_y_px);
  EXPECT_TRUE(f.terminators.empty());
  ASSERT_EQ(f.silhouettes.size(), 2u);
  EXPECT_TRUE(f.silhouettes[0].lit && f.silhouettes[1].lit);
}

// On a tilted, distorted camera with an elevated light the predictions agree with the per-pixel
// model on either side of each edge: the ray hits just inside a silhouette and misses just
// outside; the light is lit on one side of a terminator and not on the other.
TEST(CylinderEdges, AgreeWithThePixelModelOnATiltedDistortedCamera) {
  geometry::Setup s = default_setup({35.0, -47.0});
  s.camera.k1 = -0.08;
  s.camera.k2 = 0.02;
  s.camera.yaw_deg = 0.4;
  s.camera.pitch_deg = -0.3;
  s.camera.roll_deg = 0.7;
  s.lights[1].elevation_deg = 4.6;
  const double row = 900.0;
  for (int li = 0; li < 2; ++li) {
    const PredictedEdges e = predict_edges(s, li, row);
    ASSERT_EQ(e.silhouettes.size(), 2u);
    for (const auto& sil : e.silhouettes) {
      const double in = sil.side == EdgeSide::kLeft ? 1e-3 : -1e-3;
      EXPECT_TRUE(surface_point(s, sil.column_px + in, row).has_value());
      EXPECT_FALSE(surface_point(s, sil.column_px - in, row).has_value());
    }
    ASSERT_EQ(e.terminators.size(), 1u);
    const auto& t = e.terminators[0];
    const double toward_lit = t.lit_on_left ? -1e-3 : 1e-3;
    const auto lit = surface_point(s, t.column_px + toward_lit, row);
    const auto dark = surface_point(s, t.column_px - toward_lit, row);
    ASSERT_TRUE(lit && dark);
    EXPECT_GT(light_geometry(*lit, s.lights[static_cast<std::size_t>(li)]).l_local.z(), 0.0);
    EXPECT_LT(light_geometry(*dark, s.lights[static_cast<std::size_t>(li)]).l_local.z(), 0.0);
    EXPECT_GT(e.dtheta_s_dcolumn_deg, 0.0);
  }
}

}  // namespace
}  // namespace photogonio::geometry
