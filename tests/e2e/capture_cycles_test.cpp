// `photogonio capture init` and `extract` on a capture rendered by an independent renderer:
// Blender's Cycles (tests/e2e/cycles_capture.py builds the scene from the setup). The strips it
// finds lie in the rendered sample and white bands, and the radiance factor extracted from its
// manifest is the closed form of the BSDF Cycles rendered, computed here. Skipped, with a
// message, where `blender` is absent. Cost: two 400 × 32 renders at 16 samples per pixel
// (about 5 s of CPU with Blender's start-up).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "photogonio/core/csv.h"
#include "support/test_support.h"

namespace photogonio::test {
namespace {

namespace fs = std::filesystem;

bool cycles_available() { return std::system("command -v blender >/dev/null 2>&1") == 0; }

constexpr double kCyclesPi = 3.14159265358979323846;

struct StripRows {
  int begin = 0, end = 0;  // [begin, end)
};

// The sample's BSDF as Cycles evaluates it: a Diffuse BSDF (roughness 0: Lambert, kd/π) plus a
// Glossy BSDF with GGX: D of Trowbridge–Reitz [Walter2007, Eq 33] with α = roughness², Smith's
// separable G1(l) G1(v) [Walter2007, Eq 34], no Fresnel, times its colour.
struct CyclesSample {
  double diffuse[3] = {0.05, 0.1, 0.2};
  double glossy[3] = {0.9, 0.7, 0.4};
  double roughness = 0.4;

  // β = π f_r for directions l, v in the local frame (z the normal), channel c.
  double beta(const double l[3], const double v[3], int c) const {
    const double a = roughness * roughness, a2 = a * a;
    double h[3] = {l[0] + v[0], l[1] + v[1], l[2] + v[2]};
    const double n = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double cos_h = h[2] / n, cos_i = l[2], cos_o = v[2];
    const double t = cos_h * cos_h * (a2 - 1.0) + 1.0;
    const double d = a2 / (kCyclesPi * t * t);
    auto g1 = [&](double cos_w) {
      return 2.0 * cos_w / (cos_w + std::sqrt(a2 + (1.0 - a2) * cos_w * cos_w));
    };
    const double specular = glossy[c] * d * g1(cos_i) * g1(cos_o) / (4.0 * cos_i * cos_o);
    return kCyclesPi * (diffuse[c] / kCyclesPi + specular);
  }
};

TEST(CaptureCycles, StripsAndBetaOfACyclesCaptureMatchTheClosedForm) {
  if (!cycles_available()) GTEST_SKIP() << "blender is not installed: the Cycles capture test is skipped";
  const fs::path dir = temp_dir("capture_cycles");
  fs::create_directories(dir / "photos");
  // A small camera: 400 × 32 px, f 1800 px, the principal point off the centre, a small yaw.
  write_text(
      dir / "setup.toml",
      "[cylinder]\nradius_mm = 56.0\n\n[camera]\ndistance_mm = 630.0\nfocal_px = 1800.0\nwidth_px = 400\n"
      "height_px = 32\nprincipal_px = [203.5, 15.5]\nyaw_deg = 0.3\n\n"
      "[[light]]\nid = \"L-20\"\ntheta_deg = -20.0\ndistance_mm = 1922.0\n\n"
      "[[light]]\nid = \"L-35\"\ntheta_deg = -35.0\ndistance_mm = 1922.0\n");
  const CyclesSample s;
  const nlohmann::json scene{
      {"setup",
       {{"cylinder", {{"radius_mm", 56.0}}},
        {"camera",
         {{"distance_mm", 630.0},
          {"focal_px", 1800.0},
          {"width_px", 400},
          {"height_px", 32},
          {"principal_x_px", 203.5},
          {"principal_y_px", 15.5},
          {"yaw_deg", 0.3}}},
        {"lights",
         {{{"id", "L-20"}, {"theta_deg", -20.0}, {"distance_mm", 1922.0}},
          {{"id", "L-35"}, {"theta_deg", -35.0}, {"distance_mm", 1922.0}}}}}},
      {"sample",
       {{"diffuse_colour", {s.diffuse[0], s.diffuse[1], s.diffuse[2]}},
        {"glossy_colour", {s.glossy[0], s.glossy[1], s.glossy[2]}},
        {"roughness", s.roughness}}},
      {"white_colour", {0.9, 0.9, 0.9}},
      {"light_power_w", 5e5},  // the white's radiance ≈ 3000 (EXR units): far above underexposed_dn
      {"spp", 16},
      {"segments", 4096},
      {"half_height_mm", 20.0},
      {"threads", 2}};
  write_text(dir / "scene.json", scene.dump(2));
  const fs::path script = fs::path(PHOTOGONIO_SOURCE_DIR) / "tests" / "e2e" / "cycles_capture.py";
  const std::string cmd = "blender -b --factory-startup -P " + q(script) + " -- " + q(dir / "scene.json") +
                          " " + q(dir / "photos") + " > " + q(dir / "blender.log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(dir / "blender.log");
  // An EXR records no exposure time: the grouping CSV gives it.
  write_text(dir / "lights.csv",
             "file,light_id,exposure_s\nphotos/L-20.exr,L-20,1\nphotos/L-35.exr,L-35,1\n");

  auto r =
      run_cli("capture init " + q(dir / "photos") + " --setup " + q(dir / "setup.toml") + " --lights-from " +
              q(dir / "lights.csv") + " --reference-factor 0.9 --json --out " + q(dir / "manifest.toml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // The plane y = 0 between the bands projects onto the row c_y = 15.5: the sample's rows are
  // 0–15, the white's 16–31.
  EXPECT_GE(j["sample_rows"][0].get<int>(), 0);
  EXPECT_LE(j["sample_rows"][1].get<int>(), 16);
  EXPECT_GE(j["reference_rows"][0].get<int>(), 16);
  EXPECT_LE(j["reference_rows"][1].get<int>(), 32);
  EXPECT_EQ(j["reference"], "below");
  // The geometry check on the renderer's pictures: each light's lit silhouette and every
  // terminator the check measures (L-20's, at θ_S = 70°, lies within 10 px of the right silhouette
  // on this small sensor, where a terminator cannot be told from the silhouette and is left out)
  // measured and within the check's tolerance (0.5° of θ_S) of the true setup's prediction.
  EXPECT_TRUE(j["geometry_check"]["passed"].get<bool>()) << r.out;
  EXPECT_EQ(j["geometry_check"]["measured"].get<int>(), 3) << r.out;
  for (const auto& e : j["geometry_check"]["edges"]) EXPECT_TRUE(e["measured"].get<bool>()) << e.dump();
  EXPECT_LT(j["geometry_check"]["max_abs_error_deg"].get<double>(), 0.5) << r.out;
  // A camera 20 mm off is caught on the same pictures: exit 2, no manifest.
  std::string wrong = read_text(dir / "setup.toml");
  wrong.replace(wrong.find("distance_mm = 630.0"), 19, "distance_mm = 610.0");
  write_text(dir / "wrong.toml", wrong);
  const auto bad =
      run_cli("capture init " + q(dir / "photos") + " --setup " + q(dir / "wrong.toml") + " --lights-from " +
              q(dir / "lights.csv") + " --reference-factor 0.9 --out " + q(dir / "wrong_manifest.toml"));
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("the geometry check failed"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "wrong_manifest.toml"));

  r = run_cli("extract " + q(dir / "manifest.toml") + " --quiet --out " + q(dir / "samples.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // The renderer's noise, from the pictures: per column and channel, the scatter of each strip's
  // rows about their mean gives the standard error of the strip's mean (the rows of a strip see
  // nearly the same directions, so the scatter is the sampling noise, plus a little of the
  // directions' change from row to row: an over-estimate), and so of β's relative error.
  const StripRows sample{j["sample_rows"][0].get<int>(), j["sample_rows"][1].get<int>()};
  const StripRows reference{j["reference_rows"][0].get<int>(), j["reference_rows"][1].get<int>()};
  std::map<std::string, cv::Mat> pictures;
  for (const std::string id : {"L-20", "L-35"}) {
    pictures[id] = cv::imread((dir / "photos" / (id + ".exr")).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(pictures[id].type(), CV_32FC3) << id;
  }
  auto relative_noise = [&](const std::string& id, int column, int bgr) {
    double sum = 0.0;
    for (const StripRows& b : {sample, reference}) {
      double m = 0.0, m2 = 0.0;
      for (int y = b.begin; y < b.end; ++y) {
        const double v = pictures[id].at<cv::Vec3f>(y, column)[bgr];
        m += v;
        m2 += v * v;
      }
      const int n = b.end - b.begin;
      m /= n;
      const double var = std::max(0.0, (m2 / n - m * m) * n / (n - 1));
      sum += var / n / (m * m);
    }
    return std::sqrt(sum);
  };

  const CsvTable t = read_csv(dir / "samples.csv");
  // The closed form's sample radiance β · cos θ_i and the white's cos θ_i per (light, column): a
  // Cycles pixel is the box average over its footprint where extract evaluates the pixel's
  // centre, which differs by the second-order term g''/24 of each (per unit column).
  struct Expected {
    double beta[3], sample_radiance[3], white_radiance;
  };
  std::map<std::pair<std::string, int>, Expected> expected;
  for (std::size_t i = 0; i < t.row_count(); ++i) {
    const double l[3] = {t.number(i, "lx"), t.number(i, "ly"), t.number(i, "lz")};
    const double v[3] = {t.number(i, "vx"), t.number(i, "vy"), t.number(i, "vz")};
    Expected e{};
    for (int c = 0; c < 3; ++c) {
      e.beta[c] = s.beta(l, v, c);
      e.sample_radiance[c] = e.beta[c] * l[2];
    }
    e.white_radiance = l[2];
    expected[{t.text(i, t.column_index("light_id")), static_cast<int>(t.number(i, "column"))}] = e;
  }
  int compared = 0;
  for (std::size_t i = 0; i < t.row_count(); ++i) {
    if (!t.text(i, t.column_index("flags")).empty()) continue;
    const std::string id = t.text(i, t.column_index("light_id"));
    const int column = static_cast<int>(t.number(i, "column"));
    const auto here = expected.find({id, column}), left = expected.find({id, column - 1}),
               right = expected.find({id, column + 1});
    if (left == expected.end() || right == expected.end()) continue;  // an end of the table
    const char* names[3] = {"beta_r", "beta_g", "beta_b"};
    for (int c = 0; c < 3; ++c) {
      const double relative_error = t.number(i, names[c]) / here->second.beta[c] - 1.0;
      // The renderer's noise: 5 standard errors, pooled over the 17 columns about this one within
      // the columns written (a standard deviation from a strip's few rows alone is uncertain by
      // a quarter).
      double pooled = 0.0;
      int n = 0;
      for (int k = column - 8; k <= column + 8; ++k) {
        if (k < j["columns"][0].get<int>() || k >= j["columns"][1].get<int>()) continue;
        pooled += std::pow(relative_noise(id, k, 2 - c), 2);
        ++n;
      }
      // The box filter's term, counted twice (the curvature from the neighbouring columns is an
      // estimate; the rows' footprint adds less).
      auto curvature = [](double a, double b, double c2) { return (a - 2.0 * b + c2) / b; };
      const double box = std::abs(curvature(left->second.sample_radiance[c], here->second.sample_radiance[c],
                                            right->second.sample_radiance[c]) -
                                  curvature(left->second.white_radiance, here->second.white_radiance,
                                            right->second.white_radiance)) /
                         24.0;
      EXPECT_LE(std::abs(relative_error), 5.0 * std::sqrt(pooled / n) + 2.0 * box + 1e-6)
          << id << " column " << column << " channel " << c;
    }
    ++compared;
  }
  // Every column of both lights in the usable region but the table's ends is compared.
  EXPECT_GE(compared, 2 * (j["columns"][1].get<int>() - j["columns"][0].get<int>() - 2));
  EXPECT_GT(compared, 400);
}

}  // namespace
}  // namespace photogonio::test
