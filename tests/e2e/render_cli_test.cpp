// End to end through the CLI: `photogonio render` (pixel values against a closed form,
// determinism for a seed), `photogonio report` on a small `photogonio run` directory, and
// `photogonio export mitsuba` / `export merl`. Images are read back with OpenCV, not with
// photogonio's own code.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/test_support.h"

namespace photogonio::test {
namespace {

namespace fs = std::filesystem;

// sRGB encoding [IEC61966-2-1:1999, Eq 5.1] to 8 bits.
int srgb8(double linear) {
  const double e = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
  return static_cast<int>(std::lround(255.0 * std::clamp(e, 0.0, 1.0)));
}

TEST(RenderCli, LambertSphereInAUniformEnvironmentIsAlbedoTimesRadiance) {
  const auto dir = temp_dir("render_cli");
  std::ofstream(dir / "lambert.json") << R"({"model":"lambert","params":{"kd":[0.2,0.5,0.8]}})";
  const auto r = run_cli("render " + q(dir / "lambert.json") +
                         " --light uniform --strength 2 --sampling material --width 32 --height 32 --spp 4 "
                         "--seed 5 --quiet --out " +
                         q(dir / "a.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "a.png"));
  ASSERT_TRUE(fs::exists(dir / "a.exr"));
  ASSERT_TRUE(fs::exists(dir / "a.json"));
  const cv::Mat exr = cv::imread((dir / "a.exr").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(exr.type(), CV_32FC3);
  ASSERT_EQ(exr.rows, 32);
  // A convex Lambertian body under uniform radiance L reflects L_o = ρ L in every direction
  // (∫ ρ/π L cos θ dω = ρ L); with cosine sampling every path sample carries exactly ρ L.
  // The corners show the environment itself (L = 2). OpenCV's channel order is B, G, R.
  const double rho[3] = {0.2, 0.5, 0.8};
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{16, 16}, {10, 20}, {22, 12}})
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(exr.at<cv::Vec3f>(y, x)[2 - c], 2.0 * rho[c], 1e-5) << x << "," << y;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(exr.at<cv::Vec3f>(0, 0)[c], 2.0, 1e-5);
  // PNG: exposure 0 maps the radiance of a white diffuser (L = 2) to white.
  const cv::Mat png = cv::imread((dir / "a.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(png.type(), CV_8UC3);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(png.at<cv::Vec3b>(16, 16)[2 - c], srgb8(rho[c]), 1) << c;
  EXPECT_NE(read_text(dir / "a.json").find("\"seed\": 5"), std::string::npos);
}

TEST(RenderCli, DefaultIsDisplayColourThroughTheRunsMatrix) {
  // A run directory: the model beside camera_to_xyz.json with M̂ = 2 × the sRGB matrix
  // [IEC61966-2-1:1999]. Its white 2·(D65) is D65 after normalisation (no adaptation), so linear
  // sRGB = (XYZ → sRGB)·M̂·c = 2c up to the four-digit matrices' product (1e-3).
  const auto dir = temp_dir("render_cli_display");
  std::ofstream(dir / "lambert.json") << R"({"model":"lambert","params":{"kd":[0.2,0.5,0.8]}})";
  std::ofstream(dir / "camera_to_xyz.json")
      << R"({"channels":["r","g","b"],"to_xyz":[[0.8248,0.7152,0.361],[0.4252,1.4304,0.1444],)"
      << R"([0.0386,0.2384,1.901]]})";
  const auto r = run_cli("render " + q(dir / "lambert.json") +
                         " --light uniform --strength 2 --sampling material --width 16 --height 16 --spp 2 "
                         "--quiet --out " +
                         q(dir / "a.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat exr = cv::imread((dir / "a.exr").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(exr.type(), CV_32FC3);
  const double rho[3] = {0.2, 0.5, 0.8};
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(exr.at<cv::Vec3f>(8, 8)[2 - c], 2.0 * 2.0 * rho[c], 4e-3 * rho[c]) << c;
  EXPECT_EQ(read_json(dir / "a.json").at("colour").at("mode"), "srgb");
  // --colour camera keeps the channels.
  ASSERT_EQ(
      run_cli("render " + q(dir / "lambert.json") +
              " --colour camera --light uniform --strength 2 --sampling material --width 16 --height 16 "
              "--spp 2 --quiet --out " +
              q(dir / "b.png"))
          .exit_code,
      0);
  const cv::Mat cam = cv::imread((dir / "b.exr").string(), cv::IMREAD_UNCHANGED);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(cam.at<cv::Vec3f>(8, 8)[2 - c], 2.0 * rho[c], 1e-5) << c;
}

TEST(RenderCli, SameSeedGivesTheSameImageWhateverTheThreads) {
  const auto dir = temp_dir("render_cli_seed");
  std::ofstream(dir / "ward.json")
      << R"({"model":"ward","params":{"kd":[0.1,0.2,0.3],"ks":0.1,"alpha":0.1}})";
  auto render = [&](const std::string& name, int seed, int threads) {
    const auto r = run_cli("render " + q(dir / "ward.json") +
                           " --width 24 --height 24 --spp 4 --quiet --seed " + std::to_string(seed) +
                           " --threads " + std::to_string(threads) + " --out " + q(dir / (name + ".png")));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return cv::imread((dir / (name + ".exr")).string(), cv::IMREAD_UNCHANGED);
  };
  const cv::Mat a = render("a", 3, 1), b = render("b", 3, 2), c = render("c", 4, 2);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);  // a different seed gives different noise
  // An existing output needs --force.
  EXPECT_NE(run_cli("render " + q(dir / "ward.json") + " --width 8 --height 8 --spp 1 --quiet --out " +
                    q(dir / "a.png"))
                .exit_code,
            0);
}

TEST(ReportCli, SmallRunDirectoryGivesAPageWithEverySection) {
  const auto dir = temp_dir("report_cli");
  auto r = run_cli(
      "simulate --material gold --rows 16 --lights 0,-30 --exposures 0.04,0.16 --stride 8 --quiet --out " +
      q(dir / "cap"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("run " + q(dir / "cap" / "manifest.toml") + " --models ward --stride 8 --quiet --out " +
              q(dir / "run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("report " + q(dir / "run") + " --render-size 32 --render-spp 4 --json --out " +
              q(dir / "r.html"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = read_text(dir / "r.html");
  ASSERT_FALSE(html.empty());
  for (const char* id :
       {"setup", "coverage", "curves", "chromaticity", "study", "residuals", "parameters", "renders"})
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);  // the render, inlined
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);              // nothing from outside
  EXPECT_NE(r.out.find("\"fits\": 1"), std::string::npos) << r.out;
}

TEST(ExportCli, MitsubaSceneAndMerlAlias) {
  const auto dir = temp_dir("export_cli");
  std::ofstream(dir / "lambert.json") << R"({"model":"lambert","params":{"kd":[0.25,0.5,0.75]}})";
  auto r =
      run_cli("export mitsuba " + q(dir / "lambert.json") + " --light uniform --out " + q(dir / "l.xml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string xml = read_text(dir / "l.xml");
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"", 0), 0u);
  EXPECT_NE(xml.find("<scene version=\"3.0.0\">"), std::string::npos);
  EXPECT_NE(xml.find("<bsdf type=\"diffuse\" id=\"material\">"), std::string::npos);
  EXPECT_NE(xml.find("<rgb name=\"reflectance\" value=\"0.25, 0.5, 0.75\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<emitter type=\"constant\">"), std::string::npos);
  EXPECT_NE(r.out.find("relative error: 0 % (exact mapping)"), std::string::npos) << r.out;
  // Existing outputs need --force.
  EXPECT_NE(run_cli("export mitsuba " + q(dir / "lambert.json") + " --out " + q(dir / "l.xml")).exit_code, 0);

  // A glossy model on the test object in the studio: XML, PLY and the environment map.
  std::ofstream(dir / "ggx.json") << R"({"model":"ggx","params":{"kd":[0.1,0.2,0.3],"f0":0.04,"alpha":0.2}})";
  r = run_cli("export mitsuba " + q(dir / "ggx.json") + " --scene test-object --json --out " +
              q(dir / "g.xml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text(dir / "g.xml").find("<bsdf type=\"blendbsdf\" id=\"material\">"), std::string::npos);
  EXPECT_EQ(read_text(dir / "g_object.ply").rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  const cv::Mat map = cv::imread((dir / "g_envmap.exr").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(map.empty());
  EXPECT_EQ(map.cols, 2 * map.rows);
  EXPECT_NE(r.out.find("\"relative_error\""), std::string::npos);

  // The cylinder scene is not exported: an error and nothing written.
  r = run_cli("export mitsuba " + q(dir / "ggx.json") + " --scene cylinder --out " + q(dir / "c.xml"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--scene"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "c.xml"));

  // Bad input: a missing model, an --out that is not .xml; nothing written.
  r = run_cli("export mitsuba " + q(dir / "missing.json") + " --out " + q(dir / "m.xml"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m.xml"));
  r = run_cli("export mitsuba " + q(dir / "ggx.json") + " --out " + q(dir / "m.txt"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "m.txt"));

  // `export merl` is `merl export`.
  r = run_cli("export merl " + q(dir / "lambert.json") + " --quiet --out " + q(dir / "l.binary"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fs::file_size(dir / "l.binary"), 12u + 3u * 1458000u * 8u);
  EXPECT_TRUE(fs::exists(dir / "l.binary.json"));
}

}  // namespace
}  // namespace photogonio::test
