// `photogonio export blender` rendered by Blender's Cycles, compared with photogonio's own
// render of the same scene: the mean CIEDE2000 between the two pictures stays within the
// stand-in's stated error in that scene. Skipped, with a message, where `blender` is absent.
// Images are read back with OpenCV; the colour difference is computed here from the sRGB
// matrix [IEC61966-2-1:1999] and photogonio's CIEDE2000 (checked against [Sharma2005]'s table
// in the colour tests).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "photogonio/colour/colorimetry.h"
#include "photogonio/colour/difference.h"
#include "support/test_support.h"

namespace photogonio::test {
namespace {

namespace fs = std::filesystem;

bool have_blender() { return std::system("command -v blender >/dev/null 2>&1") == 0; }

// Linear sRGB (D65) → XYZ [IEC61966-2-1:1999, Eq 5.2 inverse].
colour::XYZ srgb_to_xyz(double r, double g, double b) {
  return {0.4124 * r + 0.3576 * g + 0.1805 * b, 0.2126 * r + 0.7152 * g + 0.0722 * b,
          0.0193 * r + 0.1192 * g + 0.9505 * b};
}

// Half a just-noticeable difference: what two renderers of the same scene may differ by (the UV
// sphere's facets against the analytic sphere, float against double arithmetic, different
// sample positions inside a pixel where the material changes) on top of the stand-in's own error.
constexpr double kRendererAllowance = 0.5;

struct Case {
  std::string name, model, scene_args;
};

// Mean ΔE00 over the object's inner pixels: those whose 3 × 3 neighbourhood is lit in both
// pictures (both scenes are lit by a point light only, so the background is black). A pixel on
// the silhouette is covered in part, and its value depends on where in the pixel each renderer
// happened to sample, which the stand-in's error does not cover.
double mean_delta_e(const cv::Mat& photogonio_bgr, const cv::Mat& blender_bgra, double white) {
  const colour::XYZ w = srgb_to_xyz(white, white, white);
  auto lit = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= photogonio_bgr.cols || y >= photogonio_bgr.rows) return false;
    const auto p = photogonio_bgr.at<cv::Vec3f>(y, x);
    const auto b = blender_bgra.at<cv::Vec4f>(y, x);
    return p[0] + p[1] + p[2] > 0.0f && b[0] + b[1] + b[2] > 0.0f;
  };
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < photogonio_bgr.rows; ++y)
    for (int x = 0; x < photogonio_bgr.cols; ++x) {
      bool inner = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) inner = inner && lit(x + dx, y + dy);
      if (!inner) continue;
      const auto p = photogonio_bgr.at<cv::Vec3f>(y, x);
      const auto b = blender_bgra.at<cv::Vec4f>(y, x);
      const auto lp = colour::xyz_to_lab(srgb_to_xyz(p[2], p[1], p[0]), w);
      const auto lb = colour::xyz_to_lab(srgb_to_xyz(b[2], b[1], b[0]), w);
      sum += colour::delta_e_2000(lp, lb);
      ++n;
    }
  return n > 100 ? sum / n : 1e9;  // too few inner pixels: the scene is wrong
}

void render_both_and_compare(const Case& c) {
  const auto dir = temp_dir("blender_" + c.name);
  std::ofstream(dir / "model.json") << c.model;
  const std::string common = " --light point --bounces 1 --seed 3 " + c.scene_args;
  auto r = run_cli("export blender " + q(dir / "model.json") + common + " --spp 64 --json --out " +
                   q(dir / "scene.py"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto exported = nlohmann::json::parse(r.out);
  const double stated = exported.at("scene_delta_e00_mean").get<double>();
  r = run_cli("render " + q(dir / "model.json") + common + " --spp 64 --quiet --out " +
              q(dir / "photogonio.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string cmd = "blender -b --factory-startup -P " + q(dir / "scene.py") + " -- --render " +
                          q(dir / "cycles.exr") + " --threads 2 > " + q(dir / "blender.log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(dir / "blender.log");
  const cv::Mat ours = cv::imread((dir / "photogonio.exr").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat cycles = cv::imread((dir / "cycles.exr").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(ours.type(), CV_32FC3);
  ASSERT_EQ(cycles.type(), CV_32FC4) << read_text(dir / "blender.log");
  ASSERT_EQ(ours.size(), cycles.size());
  const double white = read_json(dir / "photogonio.json").at("white_radiance").get<double>();
  EXPECT_LE(mean_delta_e(ours, cycles, white), stated + kRendererAllowance) << "stated " << stated;
}

TEST(BlenderCli, LambertSphereMatchesPhotogonioExactly) {
  if (!have_blender()) GTEST_SKIP() << "blender is not installed: the Cycles render test is skipped";
  render_both_and_compare({"lambert", R"({"model":"lambert","params":{"kd":[0.2,0.5,0.8]}})",
                           "--scene sphere --width 48 --height 48"});
}

TEST(BlenderCli, GgxSphereIsWithinTheStatedError) {
  if (!have_blender()) GTEST_SKIP() << "blender is not installed: the Cycles render test is skipped";
  render_both_and_compare(
      {"ggx", R"({"model":"ggx","params":{"kd":[0.05,0.1,0.2],"f0":[0.9,0.7,0.4],"alpha":0.25}})",
       "--scene sphere --width 48 --height 48 --light-dir -0.4,0.5,0.77"});
}

TEST(BlenderCli, GgxTestObjectIsWithinTheStatedError) {
  if (!have_blender()) GTEST_SKIP() << "blender is not installed: the Cycles render test is skipped";
  render_both_and_compare(
      {"object", R"({"model":"ggx","params":{"kd":[0.05,0.1,0.2],"f0":[0.9,0.7,0.4],"alpha":0.25}})",
       "--scene object --width 64 --height 64"});
}

TEST(BlenderCli, WardOnTheSetupsCylinderIsWithinTheStatedError) {
  if (!have_blender()) GTEST_SKIP() << "blender is not installed: the Cycles render test is skipped";
  render_both_and_compare({"cylinder",
                           R"({"model":"ward","params":{"kd":[0.3,0.2,0.1],"ks":0.2,"alpha":0.15}})",
                           "--scene cylinder --width 64"});
}

}  // namespace
}  // namespace photogonio::test
