#include "photogonio/measure/cylinder_edges.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace photogonio::measure {
namespace {

// Pixels that integrate a linear radiance over the part of their area on the cylinder, edge at
// `edge_px` with the cylinder on the right of it; a background level outside.
std::vector<double> step_profile(double edge_px, int n, double background) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    const double a = std::max(edge_px, c - 0.5), b = c + 0.5;  // the covered part of the pixel
    const double covered = std::max(0.0, b - a);
    const double level = covered > 0.0 ? 100.0 + 0.05 * (0.5 * (a + b) - 100.0) : 0.0;  // mean over it
    v[static_cast<std::size_t>(c)] = background + covered * level;
  }
  return v;
}

TEST(MeasureCylinderEdges, TheSilhouetteIsTheAreaTheStepCovers) {
  for (double edge : {60.0, 60.3, 60.5, 60.77}) {
    const auto left = step_profile(edge, 220, 0.2);
    const auto m = measure_silhouette(left, geometry::EdgeSide::kLeft);
    ASSERT_TRUE(m.has_value()) << edge;
    EXPECT_NEAR(*m, edge, 1e-3) << edge;
    std::vector<double> right(left.rbegin(), left.rend());  // the mirror image: edge at n − 1 − e
    const auto r = measure_silhouette(right, geometry::EdgeSide::kRight);
    ASSERT_TRUE(r.has_value());
    EXPECT_NEAR(*r, 219.0 - edge, 1e-3);
  }
  // No dark background: nothing to measure.
  std::vector<double> bright(220, 50.0);
  EXPECT_FALSE(measure_silhouette(bright, geometry::EdgeSide::kLeft).has_value());
}

// A ramp v = A u + B u² (u = t − c) reaching zero at t, dark beyond: the quadratic fit gives t.
TEST(MeasureCylinderEdges, TheTerminatorIsWhereTheRampReachesZero) {
  for (double t : {150.37, 149.0, 151.9}) {
    std::vector<double> v(260, 0.0);
    for (int c = 0; c < 260; ++c) {
      const double u = t - c;
      v[static_cast<std::size_t>(c)] = u > 0.0 ? u + 0.002 * u * u : 0.0;
    }
    const auto m = measure_terminator(v, true, t + 3.0);
    ASSERT_TRUE(m.has_value()) << t;
    EXPECT_NEAR(*m, t, 1e-6);
    std::vector<double> mirrored(v.rbegin(), v.rend());
    const auto r = measure_terminator(mirrored, false, 259.0 - t);
    ASSERT_TRUE(r.has_value());
    EXPECT_NEAR(*r, 259.0 - t, 1e-6);
  }
  // A step to black (a silhouette, not a ramp) is not a terminator.
  std::vector<double> step(260, 0.0);
  for (int c = 0; c < 150; ++c) step[static_cast<std::size_t>(c)] = 100.0;
  EXPECT_FALSE(measure_terminator(step, true, 150.0).has_value());
}

}  // namespace
}  // namespace photogonio::measure
