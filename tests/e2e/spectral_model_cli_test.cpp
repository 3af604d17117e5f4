// A model defined per wavelength (thin-film) through every command that takes a model: brdf eval
// (--camera, --spd), merl export, render and simulate --material MODEL.json, each seeing the
// model through a camera's sensitivities under a light; and a SampleTable whose channels have no
// known sensitivities refused for it by fit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "e2e/small_setup.h"
#include "photogonio/core/csv.h"
#include "support/test_support.h"

namespace photogonio {
namespace {

namespace fs = std::filesystem;
using test::q;

constexpr double kPiValue = 3.141592653589793;

// A film of thickness d (nm): n 1.45 on n 2.4, GGX α 0.2, in the generic camera under A.
std::string film_json(double d_nm) {
  return nlohmann::json{
      {"model", "thin-film"},
      {"camera", "generic"},
      {"spd", "A"},
      {"params",
       {{"kd", {0.04, 0.12, 0.09}}, {"alpha", 0.2}, {"d", d_nm}, {"n_film", 1.45}, {"n_substrate", 2.4}}}}
      .dump();
}

// d = 0 is the bare substrate: F = ((1 − n2)/(1 + n2))² at normal incidence whatever the
// wavelength, so every channel of any camera under any light sees it; with l = v = n, GGX
// D = 1/(π α²) and G = 1: f = kd/π + F/(4π α²) ([Walter2007, Eq 20, 33]).
double bare_substrate_normal_f(double kd) {
  const double f0 = std::pow((1.0 - 2.4) / (1.0 + 2.4), 2);
  return kd / kPiValue + f0 / (4.0 * kPiValue * 0.2 * 0.2);
}

class SpectralModelCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("spectral_model_cli");
    std::ofstream(dir_ / "bare.json") << film_json(0.0);
    std::ofstream(dir_ / "film.json") << film_json(350.0);
    std::ofstream(dir_ / "normal.csv") << "theta_i_deg,phi_i_deg,theta_r_deg,phi_r_deg\n0,0,0,0\n";
  }
  fs::path dir_;
  const std::string nikon_ = test::reference_data("camera_nikon_d200_ssf.csv").string();
};

TEST_F(SpectralModelCli, BrdfEvalIntegratesOverTheCameraAndTheLight) {
  auto eval = [&](const std::string& model, const std::string& extra, const std::string& out) {
    const auto r = test::run_cli("brdf eval " + q(dir_ / model) + " --directions " + q(dir_ / "normal.csv") +
                                 extra + " --out " + q(dir_ / out));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_csv(dir_ / out);
  };
  // The bare substrate: the same closed form through the Nikon under D65 as through its own camera.
  const auto bare = eval("bare.json", " --camera " + q(nikon_) + " --spd D65", "bare.csv");
  const double kd[3] = {0.04, 0.12, 0.09};
  const char* f[3] = {"f_r", "f_g", "f_b"};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(bare.number(0, f[c]), bare_substrate_normal_f(kd[c]), 1e-9) << f[c];
  // A 350 nm film is coloured: its channels change with the light.
  const auto under_a = eval("film.json", " --spd A", "a.csv");
  const auto under_d65 = eval("film.json", " --spd D65", "d65.csv");
  double largest = 0.0;
  for (int c = 0; c < 3; ++c)
    largest = std::max(largest, std::abs(under_a.number(0, f[c]) / under_d65.number(0, f[c]) - 1.0));
  EXPECT_GT(largest, 0.01);
  // No sensitivities: a clear error, nothing written.
  const auto rgb = test::run_cli("brdf eval " + q(dir_ / "film.json") + " --directions " +
                                 q(dir_ / "normal.csv") + " --camera rgb --out " + q(dir_ / "rgb.csv"));
  EXPECT_EQ(rgb.exit_code, 2) << rgb.err;
  EXPECT_NE(rgb.err.find("no known spectral sensitivities"), std::string::npos) << rgb.err;
  EXPECT_FALSE(fs::exists(dir_ / "rgb.csv"));
}

TEST_F(SpectralModelCli, MerlExportTabulatesTheFilmThroughTheCamera) {
  const auto e = test::run_cli("merl export " + q(dir_ / "bare.json") + " --camera " + q(nikon_) +
                               " --spd D65 --out " + q(dir_ / "bare.binary") + " --quiet");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  // The sidecar's model is the one tabulated: the camera and light given.
  std::ifstream sidecar(dir_ / "bare.binary.json");
  const auto j = nlohmann::json::parse(sidecar);
  EXPECT_EQ(j["model"]["spd"], "D65");
  const auto v = test::run_cli("merl eval " + q(dir_ / "bare.binary") + " --directions " +
                               q(dir_ / "normal.csv") + " --out " + q(dir_ / "v.csv"));
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const auto t = read_csv(dir_ / "v.csv");
  // The table's first bin (θ_h = θ_d = 0) holds the normal-incidence value.
  EXPECT_NEAR(t.number(0, "f_g"), bare_substrate_normal_f(0.12), 1e-6 * bare_substrate_normal_f(0.12));
  const auto rgb = test::run_cli("merl export " + q(dir_ / "film.json") + " --camera rgb --out " +
                                 q(dir_ / "rgb.binary") + " --quiet");
  EXPECT_EQ(rgb.exit_code, 2) << rgb.err;
  EXPECT_FALSE(fs::exists(dir_ / "rgb.binary"));
}

TEST_F(SpectralModelCli, RenderSeesTheFilmUnderTheGivenLight) {
  auto render = [&](const std::string& model, const std::string& spd, const std::string& name) {
    const auto r = test::run_cli("render " + q(dir_ / model) +
                                 " --width 24 --height 24 --spp 4 --threads 1 --camera generic --spd " + spd +
                                 " --seed 3 --quiet --out " + q(dir_ / (name + ".png")));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return cv::imread((dir_ / (name + ".exr")).string(), cv::IMREAD_UNCHANGED);
  };
  // A wavelength-independent film (d = 0) renders the same under A and D65 (to the rounding of
  // the channel weights' sums); the coloured film does not: the light's SPD is integrated.
  const cv::Mat bare_a = render("bare.json", "A", "bare_a"),
                bare_d65 = render("bare.json", "D65", "bare_d65");
  const cv::Mat film_a = render("film.json", "A", "film_a"),
                film_d65 = render("film.json", "D65", "film_d65");
  ASSERT_FALSE(bare_a.empty());
  ASSERT_FALSE(film_a.empty());
  const double top = cv::norm(bare_a, cv::NORM_INF);
  ASSERT_GT(top, 0.0);
  EXPECT_LT(cv::norm(bare_a, bare_d65, cv::NORM_INF), 1e-5 * top);
  EXPECT_GT(cv::norm(film_a, film_d65, cv::NORM_INF), 1e-2 * cv::norm(film_a, cv::NORM_INF));
}

TEST_F(SpectralModelCli, SimulateCapturesTheFilmThroughTheCaptureCameraAndFitRefusesRgbTables) {
  std::ofstream(dir_ / "setup.toml") << test::kSmallSetupThreeLights;
  auto capture = [&](const std::string& camera, const std::string& name) {
    auto r = test::run_cli("simulate --material " + q(dir_ / "film.json") + " --camera " + camera +
                           " --spd D65 --setup " + q(dir_ / "setup.toml") +
                           " --lights 0,-20,-40 --noise none --out " + q(dir_ / name) + " --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    r = test::run_cli("extract " + q(dir_ / name / "manifest.toml") + " --out " + q(dir_ / (name + ".csv")) +
                      " --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_csv(dir_ / (name + ".csv"));
  };
  // Through the Nikon under D65 (the model names the generic camera under A): the extracted β
  // are π f of the model seen by the Nikon under D65, evaluated by brdf eval.
  const auto t = capture(q(nikon_), "nikon");
  std::ofstream dirs(dir_ / "dirs.csv");
  dirs << "theta_i_deg,phi_i_deg,theta_r_deg,phi_r_deg\n";
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < t.row_count() && rows.size() < 40; i += 3)
    if (t.text(i, t.column_index("flags")).empty()) {
      rows.push_back(i);
      dirs << t.text(i, t.column_index("theta_i_deg")) << "," << t.text(i, t.column_index("phi_i_deg")) << ","
           << t.text(i, t.column_index("theta_r_deg")) << "," << t.text(i, t.column_index("phi_r_deg"))
           << "\n";
    }
  dirs.close();
  ASSERT_GE(rows.size(), 20u);
  auto eval = [&](const std::string& extra, const std::string& out) {
    const auto r = test::run_cli("brdf eval " + q(dir_ / "film.json") + " --directions " +
                                 q(dir_ / "dirs.csv") + extra + " --out " + q(dir_ / out));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_csv(dir_ / out);
  };
  const auto seen = eval(" --camera " + q(nikon_) + " --spd D65", "seen.csv");
  const auto own = eval("", "own.csv");
  double worst_seen = 0.0, worst_own = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (const char* c : {"r", "g", "b"}) {
      const double beta = t.number(rows[k], std::string("beta_") + c);
      worst_seen =
          std::max(worst_seen, std::abs(beta / (kPiValue * seen.number(k, std::string("f_") + c)) - 1.0));
      worst_own =
          std::max(worst_own, std::abs(beta / (kPiValue * own.number(k, std::string("f_") + c)) - 1.0));
    }
  // Noiseless extraction is exact to 0.5 % (tests/e2e/fit_cli_test.cpp's Ward); the model's own
  // camera and light would be further off than that.
  EXPECT_LT(worst_seen, 0.005);
  EXPECT_GT(worst_own, 0.01);

  // "rgb": the channels carry no sensitivities; the capture sees the model's own channels, and
  // fitting thin-film to its samples is bad input naming the sidecar's camera.
  capture("rgb", "rgb");
  const auto fit = test::run_cli("fit " + q(dir_ / "rgb.csv") + " --model thin-film --out " +
                                 q(dir_ / "fit.json") + " --quiet");
  EXPECT_EQ(fit.exit_code, 2) << fit.err;
  EXPECT_NE(fit.err.find("capture.camera"), std::string::npos) << fit.err;
  EXPECT_FALSE(fs::exists(dir_ / "fit.json"));
}

}  // namespace
}  // namespace photogonio
