// capture init's pieces on hand-made inputs: the light id in a file name, the bands of a picture
// built row by row, the strip rows inside a band.
#include <gtest/gtest.h>

#include "photogonio/core/error.h"
#include "photogonio/geometry/batch_geometry.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/measure/capture_scan.h"
#include "photogonio/measure/strip_detect.h"

namespace photogonio::measure {
namespace {

geometry::Setup setup_with(const std::vector<std::string>& ids) {
  geometry::Setup s = geometry::default_setup({0.0});
  s.lights.clear();
  double theta = 0.0;
  for (const auto& id : ids) {
    geometry::Light l;
    l.id = id;
    l.theta_deg = theta;
    theta -= 5.0;
    s.lights.push_back(l);
  }
  return s;
}

TEST(CaptureScan, LightIdInFileNameNeedsBoundaries) {
  const auto s = setup_with({"L2", "L29", "L-20", "L0"});
  EXPECT_EQ(light_in_name("L29_0.04s", s, "x"), "L29");
  EXPECT_EQ(light_in_name("L2_0.04s", s, "x"), "L2");
  EXPECT_EQ(light_in_name("capture-L2", s, "x"), "L2");
  EXPECT_EQ(light_in_name("L-20_0.01s", s, "x"), "L-20");
  EXPECT_EQ(light_in_name("L0_0.01s", s, "x"), "L0");
  EXPECT_EQ(light_in_name("L2.5_0.01s", s, "x"), "");  // a light "L2.5", not L2
  EXPECT_EQ(light_in_name("XL2_0.01s", s, "x"), "");
  EXPECT_EQ(light_in_name("L20_0.01s", s, "x"), "");
  EXPECT_THROW(light_in_name("L2_L29", s, "x"), InputError);
}

TEST(CaptureScan, DarkFramesAndImageExtensionsByName) {
  EXPECT_TRUE(is_dark_name("dir/dark_0.01s.tif"));
  EXPECT_TRUE(is_dark_name("Dark-1.NEF"));
  EXPECT_FALSE(is_dark_name("L0_dark.tif"));
  EXPECT_TRUE(is_image_extension(".nef"));
  EXPECT_TRUE(is_image_extension(".exr"));
  EXPECT_FALSE(is_image_extension(".toml"));
  EXPECT_FALSE(is_image_extension(".json"));
}

// A picture of three materials in rows [0, 20), [20, 41), [41, 60) with a blurred boundary (one
// row of the mean of its neighbours at 20), a column ramp in each, and a black margin.
imaging::Image banded_picture() {
  imaging::Image im(80, 60, 1, 0.0f);
  for (int y = 0; y < 60; ++y)
    for (int x = 10; x < 70; ++x) {
      const double ramp = 1.0 + 0.01 * x;
      double v = y < 20 ? 900.0 : (y < 41 ? 300.0 : 2000.0);
      if (y == 20) v = 600.0;
      im.at(x, y, 0) = static_cast<float>(v * ramp);
    }
  im.meta.source = "banded";
  return im;
}

TEST(StripDetect, FindsTheBandsBetweenEdges) {
  const DetectedBands b = detect_bands(banded_picture(), 10, 70);
  ASSERT_EQ(b.bands.size(), 3u);
  // Rows next to an edge are not inside a band: [0, 19), [22, 40), [42, 60).
  EXPECT_EQ(b.bands[0].begin, 0);
  EXPECT_EQ(b.bands[0].end, 19);
  EXPECT_EQ(b.bands[1].begin, 22);
  EXPECT_EQ(b.bands[1].end, 40);
  EXPECT_EQ(b.bands[2].begin, 42);
  EXPECT_EQ(b.bands[2].end, 60);
  const auto [a, c] = bands_nearest(b, 40.5, "banded");
  EXPECT_EQ(a.begin, 22);
  EXPECT_EQ(c.begin, 42);
}

TEST(StripDetect, StripRowsKeepAMarginAndLieNearestTheCentre) {
  StripDetectOptions o;
  o.max_strip_rows = 5;
  // A band above the centre: its last rows before the margin.
  const RowBand above = strip_rows({0, 31}, 31.5, o, "x");
  EXPECT_EQ(above.end, 31 - 3);  // margin round(0.1 × 31) = 3
  EXPECT_EQ(above.count(), 5);
  const RowBand below = strip_rows({33, 64}, 31.5, o, "x");
  EXPECT_EQ(below.begin, 36);
  EXPECT_EQ(below.count(), 5);
  EXPECT_THROW(strip_rows({10, 13}, 31.5, o, "x"), InputError);
  // A tall band: the margin stays an edge's width (10 rows), the strip next to it.
  const RowBand tall = strip_rows({0, 1295}, 1295.5, o, "x");
  EXPECT_EQ(tall.end, 1285);
  EXPECT_EQ(tall.count(), 5);
}

TEST(StripDetect, OneBandIsNotTwoStrips) {
  imaging::Image im(40, 30, 1, 500.0f);
  im.meta.source = "flat";
  EXPECT_THROW(bands_nearest(detect_bands(im, 0, 40), 15.0, "flat"), InputError);
}

// A diffuse white's profile rendered from a setup (∝ cos θ_i / |PL|², 0 off the cylinder): the
// simple edge measurement finds the setup's own silhouette and terminator. The cylinder's
// silhouette is a step from 0, so the half-height crossing is half a pixel from the last column
// on the cylinder, as the prediction says; the terminator's extrapolated ramp meets zero within
// a pixel of the first unlit column.
}  // namespace
}  // namespace photogonio::measure
