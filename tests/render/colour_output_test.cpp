// Colour output: Bradford against published matrices, the sRGB matrices, the environment's
// sampling density, EXR/HDR round trips and ΔE00 images.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "photogonio/colour/difference.h"
#include "photogonio/core/error.h"
#include "photogonio/core/provenance.h"
#include "photogonio/core/units.h"
#include "photogonio/render/comparison.h"
#include "photogonio/render/image_output.h"
#include "photogonio/render/sampler.h"
#include "render_test_support.h"
#include "support/test_support.h"

namespace photogonio::render {
namespace {

TEST(Bradford, D65ToD50MatchesLindbloomsPublishedMatrix) {
  // [Lindbloom], Bradford D65 → D50.
  const Eigen::Matrix3d a = bradford_adaptation({0.95047, 1.0, 1.08883}, {0.96422, 1.0, 0.82521});
  Eigen::Matrix3d expected;
  expected << 1.0478112, 0.0228866, -0.0501270, 0.0295424, 0.9904844, -0.0170491, -0.0092345, 0.0150436,
      0.7521316;
  EXPECT_LT((a - expected).cwiseAbs().maxCoeff(), 2e-4);
}

TEST(Srgb, MatricesInvertAndWhiteMapsToOne) {
  const Eigen::Matrix3d id = xyz_to_linear_srgb() * linear_srgb_to_xyz();
  EXPECT_LT((id - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-3);
  const Eigen::Vector3d w = xyz_to_linear_srgb() * Eigen::Vector3d(0.95047, 1.0, 1.08883);
  EXPECT_NEAR(w.minCoeff(), 1.0, 2e-3);
  EXPECT_NEAR(w.maxCoeff(), 1.0, 2e-3);
  EXPECT_NEAR(srgb_encode(0.0031308), 0.04045, 1e-5);
  EXPECT_NEAR(srgb_encode(0.5), 0.735357, 1e-5);
}

TEST(SrgbMode, CameraWhiteBecomesSrgbWhiteThroughBradford) {
  colour::ColourMatrix m;
  m.channels = {"r", "g", "b"};
  // A camera whose white (1,1,1) lands on illuminant A's white (x = 0.4476, y = 0.4074).
  m.to_xyz = Eigen::MatrixXd(3, 3);
  m.to_xyz << 0.5, 0.3, 0.2983, 0.25, 0.7, 0.05, 0.0, 0.05, 0.3058;
  const auto t = make_colour_transform(ColourMode::srgb, m.channels, m);
  const Eigen::Vector3d white = t.to_output * Eigen::Vector3d::Ones();
  EXPECT_NEAR(white.x() / white.y(), 1.0, 1e-3);
  EXPECT_NEAR(white.z() / white.y(), 1.0, 1e-3);
}

TEST(SrgbMode, WithoutAMatrixThreeChannelsAreTakenAsLinearSrgb) {
  const auto t = make_colour_transform(ColourMode::srgb, {"r", "g", "b"}, std::nullopt);
  EXPECT_EQ((t.to_output - Eigen::MatrixXd::Identity(3, 3)).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_FALSE(t.assumption.empty());
  const auto grey = make_colour_transform(ColourMode::srgb, {"y"}, std::nullopt);
  EXPECT_EQ(grey.output_channels(), 3);
  EXPECT_EQ((grey.to_output - Eigen::MatrixXd::Ones(3, 1)).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(make_colour_transform(ColourMode::srgb, {"a", "b", "c", "d"}, std::nullopt), InputError);
}

TEST(Environment, DensityIntegratesToOneAndSamplesFollowIt) {
  const Environment env = studio_environment(3, 128, 64);
  // ∫ pdf dω by a fine midpoint rule on the sphere.
  double integral = 0.0;
  const int nt = 400, np = 800;
  for (int i = 0; i < nt; ++i) {
    const double th = kPi * (i + 0.5) / nt;
    for (int j = 0; j < np; ++j) {
      const double ph = 2.0 * kPi * (j + 0.5) / np - kPi;
      const Eigen::Vector3d d(std::sin(th) * std::sin(ph), std::cos(th), -std::sin(th) * std::cos(ph));
      integral += env.pdf(d) * std::sin(th) * (kPi / nt) * (2.0 * kPi / np);
    }
  }
  EXPECT_NEAR(integral, 1.0, 2e-3);
  // Monte Carlo estimate of the irradiance from above with the sampler equals the quadrature.
  Sampler rng(1, 0, 0);
  double est = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    Eigen::Vector3d d;
    double pdf = 0.0;
    if (!env.sample(rng.next(), rng.next(), d, pdf)) continue;
    double l[3];
    env.radiance(d, l);
    est += std::max(0.0, d.y()) * l[0] / pdf;
  }
  est /= n;
  EXPECT_NEAR(est / env.irradiance(Eigen::Vector3d::UnitY())[0], 1.0, 0.01);
}

TEST(Environment, RadianceHdrAndExrMapsAreReadWithRgbOrderAndRefusedWhenBad) {
  const auto dir = test::temp_dir("render-env");
  cv::Mat m(8, 16, CV_32FC3, cv::Scalar(0.5, 1.0, 2.0));  // B, G, R
  for (const std::string ext : {".hdr", ".exr"}) {
    const auto path = dir / ("map" + ext);
    ASSERT_TRUE(cv::imwrite(path.string(), m));
    const Environment env = load_environment(path, 3);
    double l[3];
    env.radiance(Eigen::Vector3d::UnitY(), l);
    EXPECT_NEAR(l[0], 2.0, 0.02) << ext;
    EXPECT_NEAR(l[2], 0.5, 0.02) << ext;
  }
  EXPECT_THROW(load_environment(dir / "missing.exr", 3), InputError);
  cv::Mat square(8, 8, CV_32FC3, cv::Scalar(1, 1, 1));
  cv::imwrite((dir / "square.exr").string(), square);
  EXPECT_THROW(load_environment(dir / "square.exr", 3), InputError);
  std::ofstream(dir / "junk.hdr") << "not an image";
  EXPECT_THROW(load_environment(dir / "junk.hdr", 3), InputError);
}

TEST(Outputs, LinearExrHoldsTheRenderedValuesAndPngIsTheSrgbEncoding) {
  const auto dir = test::temp_dir("render-out");
  SceneOptions o;
  o.width_px = 12;
  o.height_px = 10;
  o.lighting.kind = "uniform";
  o.lighting.strength = 0.5;
  const Scene scene = sphere_scene(testing::lambert(0.8, 0.4, 0.2), o);
  RenderOptions ro;
  ro.samples_per_pixel = 2;
  ro.sampling = Sampling::material;
  const auto img = render(scene, ro);
  const auto t = make_colour_transform(ColourMode::camera, img.channel_names, std::nullopt);
  const auto w = write_render(dir / "x.png", img, t, {}, nlohmann::json{{"scene", "sphere"}});
  const cv::Mat exr = cv::imread(w.linear.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(exr.type(), CV_32FC3);
  EXPECT_FLOAT_EQ(exr.at<cv::Vec3f>(5, 6)[2], img.at(6, 5, 0));  // BGR in OpenCV
  const cv::Mat png = cv::imread(w.png.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.type(), CV_8UC3);
  EXPECT_EQ(png.at<cv::Vec3b>(5, 6)[2], static_cast<int>(std::lround(255 * srgb_encode(0.4))));  // ρL = 0.4
  const auto meta = read_json_file(w.json);
  EXPECT_EQ(meta["colour"]["mode"], "camera");
  EXPECT_TRUE(meta["colour"].contains("assumption"));
}

TEST(DeltaE, IdenticalRendersDifferByZeroAndAGreyShiftIsMeasured) {
  SceneOptions o;
  o.width_px = 16;
  o.height_px = 16;
  o.lighting.kind = "uniform";
  const Scene a = sphere_scene(testing::lambert(0.5, 0.5, 0.5), o);
  const Scene b = sphere_scene(testing::lambert(0.5, 0.5, 0.5 * 1.2), o);
  RenderOptions ro;
  ro.samples_per_pixel = 1;
  ro.sampling = Sampling::material;
  const auto ia = render(a, ro), ib = render(b, ro);
  const auto t = make_colour_transform(ColourMode::camera, ia.channel_names, std::nullopt);
  EXPECT_EQ(delta_e_image(ia, ia, t, 1.0).mean, 0.0);
  const auto d = delta_e_image(ia, ib, t, 1.0);
  // Every object pixel has the same pair of colours: ΔE00 of those two Labs.
  const auto la = to_lab(ia, t, 1.0), lb = to_lab(ib, t, 1.0);
  const std::size_t centre = 8 * 16 + 8;
  EXPECT_NEAR(d.mean, colour::delta_e_2000(la[centre], lb[centre]), 1e-9);
  EXPECT_GT(d.mean, 1.0);
}

}  // namespace
}  // namespace photogonio::render
