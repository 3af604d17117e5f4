// `photogonio capture check` and the geometry check of `extract` on simulated captures: the
// true setup passes; a setup 20 mm, 1 %, 5 px and 2° off fails (exit 2, a message naming what
// is likely wrong, nothing written); `--refine-setup` recovers θ_S within 0.2° of the truth on
// every usable column from such setups over several perturbation seeds; swapped strips are
// refused with both row ranges named; the ruler's ticks join the fit when the manifest has them.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "e2e/geometry_rows.h"
#include "photogonio/core/csv.h"
#include "support/test_support.h"

namespace photogonio {
namespace {
namespace fs = std::filesystem;
using test::q;
using test::theta_s_of_row;

struct SetupValues {
  double distance_mm = 650.0, focal_px = 9850.0, principal_x_px = 1203.5, yaw_deg = 0.1;
  std::vector<double> theta_l_deg = {-20.0, -30.0, -40.0};
};

// A 2400 × 40 px sensor with the built-in setup's resolution (the cylinder spans ≈ 1700
// columns); every light on one side, the case where the edges alone leave the camera
// undetermined.
std::string setup_toml(const SetupValues& v) {
  std::ostringstream s;
  s.precision(12);
  s << "[cylinder]\nradius_mm = 56.0\n[camera]\ndistance_mm = " << v.distance_mm
    << "\nfocal_px = " << v.focal_px << "\nwidth_px = 2400\nheight_px = 40\nprincipal_px = ["
    << v.principal_x_px << ", 19.5]\nyaw_deg = " << v.yaw_deg << "\n";
  for (double t : v.theta_l_deg)
    s << "[[light]]\nid = \"L" << t << "\"\ntheta_deg = " << t << "\ndistance_mm = 1922.0\n";
  return s.str();
}

// The columns extract finds usable (not flagged outside_usable) for some light of a capture.
std::set<int> usable_columns(const fs::path& manifest, const fs::path& out) {
  const auto r = test::run_cli("extract " + q(manifest) + " --quiet --force --out " + q(out));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const CsvTable t = read_csv(out);
  std::set<int> cols;
  const std::size_t c = t.column_index("column"), f = t.column_index("flags");
  for (std::size_t i = 0; i < t.row_count(); ++i)
    if (t.text(i, f).find("outside_usable") == std::string::npos)
      cols.insert(static_cast<int>(t.number(i, c)));
  return cols;
}

std::string replace_setup_line(const std::string& text, const std::string& setup) {
  return std::regex_replace(text, std::regex(R"((^|\n)setup\s*=\s*"[^"]*")"), "$1setup = \"" + setup + "\"");
}

class CaptureCheck : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::temp_dir("capture-check"); }
  void TearDown() override { fs::remove_all(dir_); }

  // A noisy capture of the true setup (material, seed, further simulate options) in dir_/name.
  fs::path simulate(const std::string& name, const std::string& material, int seed,
                    const std::string& more = "") {
    std::ofstream(dir_ / "truth.toml") << setup_toml(truth_);
    const auto r = test::run_cli("simulate --material " + material + " --setup " + q(dir_ / "truth.toml") +
                                 " --exposures 0.04,0.16,0.64 --noise default --seed " +
                                 std::to_string(seed) + " --quiet " + more + " --out " + q(dir_ / name));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir_ / name;
  }

  SetupValues truth_;
  fs::path dir_;
};

TEST_F(CaptureCheck, TheTrueSetupPassesAndAPerturbedOneFailsWithAMessageAndNoOutput) {
  const fs::path cap = simulate("cap", "munsell-white", 3);
  const auto ok = test::run_cli("capture check " + q(cap / "manifest.toml") + " --json");
  ASSERT_EQ(ok.exit_code, 0) << ok.err << ok.out;
  const nlohmann::json j = nlohmann::json::parse(ok.out);
  EXPECT_TRUE(j["check"]["passed"].get<bool>());
  // Each light's lit silhouette and terminator measured (3 lights × 2 edges); with the true setup
  // they agree within the pixel grid (the simulator samples pixel centres: ±0.5 px of a silhouette
  // is 0.03° of θ_S at the axis).
  EXPECT_EQ(j["check"]["measured"].get<int>(), 6) << ok.out;
  EXPECT_LT(j["check"]["max_abs_error_deg"].get<double>(), 0.1) << ok.out;

  // The camera 20 mm nearer than it is: the silhouette moves by ≈ 30 px.
  SetupValues wrong = truth_;
  wrong.distance_mm -= 20.0;
  std::ofstream(cap / "wrong.toml") << setup_toml(wrong);
  test::write_text(cap / "wrong_manifest.toml",
                   replace_setup_line(test::read_text(cap / "manifest.toml"), "wrong.toml"));
  const auto bad = test::run_cli("capture check " + q(cap / "wrong_manifest.toml"));
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("the geometry check failed"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("distance_mm"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("--refine-setup"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("calibrate ruler"), std::string::npos) << bad.err;
  const auto ex = test::run_cli("extract " + q(cap / "wrong_manifest.toml") + " --out " + q(dir_ / "s.csv"));
  EXPECT_EQ(ex.exit_code, 2) << ex.err;
  EXPECT_NE(ex.err.find("the geometry check failed"), std::string::npos) << ex.err;
  EXPECT_FALSE(fs::exists(dir_ / "s.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "s.csv.json"));
  // With the check off, extract runs.
  const auto off = test::run_cli("extract " + q(cap / "wrong_manifest.toml") +
                                 " --geometry-tolerance-deg 0 --quiet --out " + q(dir_ / "s.csv"));
  EXPECT_EQ(off.exit_code, 0) << off.err;

  // One light's θ_L 2° off: its terminator names it.
  SetupValues light_off = truth_;
  light_off.theta_l_deg[1] += 2.0;
  // (the light keeps its id: the manifest names it)
  std::string lt = setup_toml(light_off);
  lt = std::regex_replace(lt, std::regex("id = \"L-28\""), "id = \"L-30\"");
  std::ofstream(cap / "light.toml") << lt;
  test::write_text(cap / "light_manifest.toml",
                   replace_setup_line(test::read_text(cap / "manifest.toml"), "light.toml"));
  const auto lb = test::run_cli("capture check " + q(cap / "light_manifest.toml"));
  EXPECT_EQ(lb.exit_code, 2) << lb.err;
  EXPECT_NE(lb.err.find("light 'L-30' theta_deg"), std::string::npos) << lb.err;
}

TEST_F(CaptureCheck, RefiningAPerturbedSetupRecoversTheTrueAngles) {
  const fs::path cap = simulate("cap", "munsell-white", 7);
  const std::string manifest = test::read_text(cap / "manifest.toml");
  const std::set<int> usable = usable_columns(cap / "manifest.toml", dir_ / "truth.csv");
  ASSERT_GT(usable.size(), 1000u);
  // Rows of the sample and the reference strips (rows 13–17 and 22–26 of 40).
  const int rows[] = {15, 24};
  std::vector<std::map<int, double>> truth;
  for (int row : rows) truth.push_back(theta_s_of_row(dir_ / "truth.toml", row, dir_ / "t.csv"));
  // Perturbations of 20 mm, 1 %, 5 px and 2° (the yaw or a light's θ_L) with random signs; the
  // seeds are fixed so that a failure can be reproduced.
  for (unsigned seed : {11u, 12u, 13u}) {
    std::mt19937 rng(seed);
    const auto sign = [&] { return std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0 : -1.0; };
    SetupValues p = truth_;
    p.distance_mm += 20.0 * sign();
    p.focal_px *= 1.0 + 0.01 * sign();
    p.principal_x_px += 5.0 * sign();
    const int which = std::uniform_int_distribution<int>(0, 3)(rng);  // 0: yaw, else a light
    std::string toml;
    if (which == 0) {
      p.yaw_deg += 2.0 * sign();
      toml = setup_toml(p);
    } else {
      const double t = p.theta_l_deg[static_cast<std::size_t>(which - 1)];
      p.theta_l_deg[static_cast<std::size_t>(which - 1)] += 2.0 * sign();
      toml = setup_toml(p);
      std::ostringstream id;
      id << "id = \"L" << p.theta_l_deg[static_cast<std::size_t>(which - 1)] << "\"";
      std::ostringstream true_id;
      true_id << "id = \"L" << t << "\"";
      toml = std::regex_replace(toml, std::regex(id.str()), true_id.str());
    }
    const std::string name = "p" + std::to_string(seed);
    fs::create_directories(dir_ / name);
    std::ofstream(cap / (name + ".toml")) << toml;
    const fs::path mf = cap / (name + "_manifest.toml");
    test::write_text(mf, replace_setup_line(manifest, name + ".toml"));
    const auto before = test::run_cli("capture check " + q(mf));
    EXPECT_EQ(before.exit_code, 2) << "seed " << seed << ": " << before.err;

    const auto r = test::run_cli("capture check " + q(mf) + " --refine-setup");
    ASSERT_EQ(r.exit_code, 0) << "seed " << seed << ": " << r.err << r.out;
    const fs::path refined = cap / (name + ".refined.toml");
    ASSERT_TRUE(fs::exists(refined)) << r.out;
    const std::string text = test::read_text(refined);
    EXPECT_NE(text.find("# Residuals"), std::string::npos) << text;
    EXPECT_NE(text.find("camera.distance_mm = "), std::string::npos) << text;
    // The manifest now uses it, the old value kept in a comment.
    const std::string rewritten = test::read_text(mf);
    EXPECT_NE(rewritten.find("setup = \"" + name + ".refined.toml\""), std::string::npos) << rewritten;
    EXPECT_NE(rewritten.find("was: setup = \"" + name + ".toml\""), std::string::npos) << rewritten;
    double worst = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < std::size(rows); ++i) {
      const auto g = theta_s_of_row(refined, rows[i], dir_ / "g.csv");
      for (const auto& [col, ts] : truth[i]) {
        if (!usable.count(col)) continue;
        const auto it = g.find(col);
        ASSERT_NE(it, g.end()) << "seed " << seed << ": column " << col << " misses the refined cylinder";
        worst = std::max(worst, std::abs(it->second - ts));
        ++n;
      }
    }
    EXPECT_EQ(n, 2 * usable.size());
    EXPECT_LT(worst, 0.2) << "seed " << seed << "\n" << r.out;
    // The refined manifest passes the check and extracts.
    const auto again = test::run_cli("capture check " + q(mf) + " --quiet");
    EXPECT_EQ(again.exit_code, 0) << again.err;
  }
}

// With the manifest's [ruler] band the ruler's ticks join the fit, and fit to a few hundredths
// of a degree (the ruler's own accuracy, docs/geometry.md).
TEST_F(CaptureCheck, TheRulersTicksJoinTheRefinement) {
  const fs::path cap = simulate("cap", "munsell-white", 4, "--ruler");
  SetupValues p = truth_;
  p.distance_mm += 20.0;
  p.focal_px *= 1.01;
  p.principal_x_px += 5.0;
  p.yaw_deg += 2.0;
  std::ofstream(cap / "p.toml") << setup_toml(p);
  test::write_text(cap / "p_manifest.toml",
                   replace_setup_line(test::read_text(cap / "manifest.toml"), "p.toml"));
  const auto r = test::run_cli("capture check " + q(cap / "p_manifest.toml") + " --refine-setup --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  bool ruler = false;
  for (const auto& g : j["refinement"]["residuals"])
    if (g["group"] == "ruler") {
      ruler = true;
      EXPECT_GE(g["count"].get<int>(), 10);
      EXPECT_LT(g["rms_after"].get<double>(), 0.1);  // the ruler's own accuracy is 0.02°
    }
  EXPECT_TRUE(ruler) << r.out;
  EXPECT_TRUE(j["refined_check"]["passed"].get<bool>());
  EXPECT_NE(test::read_text(cap / "p.refined.toml").find("angular ruler's ticks"), std::string::npos);
}

TEST_F(CaptureCheck, SwappedStripsAreRefusedNamingBothRowRanges) {
  const fs::path cap = simulate("cap", "gold", 5);
  std::string text = test::read_text(cap / "manifest.toml");
  std::smatch s, r;
  ASSERT_TRUE(std::regex_search(text, s, std::regex(R"(sample_rows\s*=\s*\[[^\]]*\])")));
  ASSERT_TRUE(std::regex_search(text, r, std::regex(R"(reference_rows\s*=\s*\[[^\]]*\])")));
  const std::string sample = s.str(), reference = r.str();
  text = std::regex_replace(text, std::regex(R"(sample_rows\s*=\s*\[[^\]]*\])"), "SAMPLE_ROWS");
  text = std::regex_replace(text, std::regex(R"(reference_rows\s*=\s*\[[^\]]*\])"), "REFERENCE_ROWS");
  text = std::regex_replace(text, std::regex("SAMPLE_ROWS"),
                            "sample_rows" + reference.substr(reference.find(' ')));
  text = std::regex_replace(text, std::regex("REFERENCE_ROWS"),
                            "reference_rows" + sample.substr(sample.find(' ')));
  test::write_text(cap / "swapped.toml", text);
  // The unswapped capture extracts.
  const auto good =
      test::run_cli("extract " + q(cap / "manifest.toml") + " --quiet --out " + q(dir_ / "g.csv"));
  EXPECT_EQ(good.exit_code, 0) << good.err;
  const auto bad = test::run_cli("extract " + q(cap / "swapped.toml") + " --out " + q(dir_ / "s.csv"));
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("the strips look swapped"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("reference rows 13:18"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("sample rows 22:27"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "s.csv"));
  const auto chk = test::run_cli("capture check " + q(cap / "swapped.toml"));
  EXPECT_EQ(chk.exit_code, 2) << chk.err;
  EXPECT_NE(chk.err.find("the strips look swapped"), std::string::npos) << chk.err;
}

// `capture init` runs the same check on the manifest it finds: with a setup 20 mm, 1 %, 5 px and
// 2° off it refuses (exit 2, nothing written); with --refine-setup it writes SETUP.refined.toml
// beside the manifest, the manifest uses it, and θ_S is within 0.2° of the truth on every usable
// column of the sample strip's centre row.
TEST_F(CaptureCheck, CaptureInitRefusesAPerturbedSetupAndRefinesItOnRequest) {
  const fs::path cap = simulate("cap", "gold", 9);
  const std::set<int> usable = usable_columns(cap / "manifest.toml", dir_ / "truth.csv");
  ASSERT_GT(usable.size(), 1000u);
  SetupValues p = truth_;
  p.distance_mm -= 20.0;
  p.focal_px *= 0.99;
  p.principal_x_px -= 5.0;
  p.yaw_deg -= 2.0;
  fs::create_directories(dir_ / "init");
  std::ofstream(dir_ / "init" / "p.toml") << setup_toml(p);
  const std::string common = "capture init " + q(cap) + " --setup " + q(dir_ / "init" / "p.toml") +
                             " --reference-factor 0.9 --out " + q(dir_ / "init" / "manifest.toml");
  const auto bad = test::run_cli(common);
  EXPECT_EQ(bad.exit_code, 2) << bad.err << bad.out;
  EXPECT_NE(bad.err.find("the geometry check failed"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("--refine-setup"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "init" / "manifest.toml"));
  EXPECT_FALSE(fs::exists(dir_ / "init" / "p.refined.toml"));

  const auto r = test::run_cli(common + " --refine-setup");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const fs::path refined = dir_ / "init" / "p.refined.toml";
  ASSERT_TRUE(fs::exists(refined)) << r.out;
  const std::string manifest = test::read_text(dir_ / "init" / "manifest.toml");
  EXPECT_NE(manifest.find("setup = \"p.refined.toml\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("geometry check with the refined setup:"), std::string::npos) << manifest;
  const auto truth = theta_s_of_row(dir_ / "truth.toml", 15, dir_ / "t.csv");
  const auto got = theta_s_of_row(refined, 15, dir_ / "g.csv");
  double worst = 0.0;
  for (const auto& [col, ts] : truth) {
    if (!usable.count(col)) continue;
    const auto it = got.find(col);
    ASSERT_NE(it, got.end()) << "column " << col << " misses the refined cylinder";
    worst = std::max(worst, std::abs(it->second - ts));
  }
  EXPECT_LT(worst, 0.2) << r.out;
  // The manifest written passes the check and extracts.
  const auto ex = test::run_cli("extract " + q(dir_ / "init" / "manifest.toml") + " --quiet --out " +
                                q(dir_ / "init" / "s.csv"));
  EXPECT_EQ(ex.exit_code, 0) << ex.err;
}

}  // namespace
}  // namespace photogonio
