// `photogonio capture init` on the simulator's captures: the strips it finds lie inside the
// simulator's sample and reference regions, its columns are the ones the simulator's own
// manifest measures unsaturated and usable, and its manifest extracts to the same radiance
// factors as the simulator's manifest within the noise. Every bad input: exit 2, a message, no
// manifest.
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "photogonio/core/csv.h"
#include "support/test_support.h"

namespace photogonio::test {
namespace {

namespace fs = std::filesystem;

// A small simulated capture: 24 rows about the optical centre, three lights, three exposures.
fs::path simulate_small_capture(const std::string& tag, const std::string& extra = "") {
  const fs::path dir = temp_dir(tag);
  const auto r = run_cli(
      "simulate --material gold --rows 24 --lights 0,-20,-40 --exposures 0.01,0.04,0.16 "
      "--seed 3 --quiet " +
      extra + " --out " + q(dir / "cap"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir;
}

struct TableRow {
  double beta = 0, u = 0;
  std::string flags;
};
// (light, column) → β, u_β of channel g, flags.
std::map<std::pair<std::string, int>, TableRow> read_beta_g(const fs::path& csv) {
  const CsvTable t = read_csv(csv);
  std::map<std::pair<std::string, int>, TableRow> out;
  for (std::size_t i = 0; i < t.row_count(); ++i)
    out[{t.text(i, t.column_index("light_id")), static_cast<int>(t.number(i, "column"))}] = {
        t.number(i, "beta_g"), t.number(i, "u_beta_g"), t.text(i, t.column_index("flags"))};
  return out;
}

// The simulator's reference_rows / radiance_factor line of its manifest.
std::string manifest_field_line(const std::string& text, const std::string& key) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, std::regex("\n(" + key + " = [^\n]*)"))) << key;
  return m.size() > 1 ? m[1].str() : "";
}

TEST(CaptureInitCli, FindsTheSimulatorsStripsAndColumnsAndExtractsTheSameBeta) {
  const fs::path dir = simulate_small_capture("capinit_sim");
  const fs::path cap = dir / "cap";
  auto r = run_cli("capture init " + q(cap) + " --setup " + q(cap / "setup.toml") + " --out " +
                   q(dir / "manifest.toml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // The simulator: sample above the boundary row ceil(c_y), the reference white below; 24 rows
  // about the centre of the built-in 2592-row sensor: c_y = 11.5, boundary 12.
  const int boundary = 12;
  const int s0 = j["sample_rows"][0], s1 = j["sample_rows"][1];
  const int r0 = j["reference_rows"][0], r1 = j["reference_rows"][1];
  EXPECT_GE(s0, 0);
  EXPECT_LE(s1, boundary);
  EXPECT_GT(s1 - s0, 1);
  EXPECT_GE(r0, boundary);
  EXPECT_LE(r1, 24);
  EXPECT_GT(r1 - r0, 1);
  EXPECT_EQ(j["reference"], "below");
  EXPECT_EQ(j["reference_decided_by"], "profile");

  // Extract both manifests; ours with the simulator's reference factor (a hand edit).
  const std::string sim_manifest = read_text(cap / "manifest.toml");
  std::string ours = read_text(dir / "manifest.toml");
  ours = std::regex_replace(ours, std::regex("radiance_factor = [^\n]*"),
                            manifest_field_line(sim_manifest, "radiance_factor"));
  write_text(dir / "manifest.toml", ours);
  r = run_cli("extract " + q(cap / "manifest.toml") + " --quiet --out " + q(dir / "sim.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("extract " + q(dir / "manifest.toml") + " --quiet --out " + q(dir / "ours.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto sim = read_beta_g(dir / "sim.csv");
  const auto mine = read_beta_g(dir / "ours.csv");

  // Columns: every column written is one the simulator's manifest measures neither saturated
  // nor outside the usable region; the column just outside each end is not (or is the usable
  // region's end).
  const int c0 = j["columns"][0], c1 = j["columns"][1];
  ASSERT_LT(c0, c1);
  auto clean = [&](const std::string& light, int column) {
    const auto it = sim.find({light, column});
    return it != sim.end() && it->second.flags.empty();
  };
  const int u0 = j["usable_region"][0], u1 = j["usable_region"][1];
  for (const std::string light : {"L0", "L-20", "L-40"}) {
    for (int c = c0; c < c1; ++c) EXPECT_TRUE(clean(light, c)) << light << " column " << c;
  }
  auto every_light_clean = [&](int column) {
    return clean("L0", column) && clean("L-20", column) && clean("L-40", column);
  };
  EXPECT_TRUE(c0 == u0 || !every_light_clean(c0 - 1)) << c0;
  EXPECT_TRUE(c1 == u1 || !every_light_clean(c1)) << c1;

  // β: the same within the noise of the two (independent rows) measurements: 5 standard
  // deviations of the difference, the simulator's u_β standing for both (ours averages more
  // rows, so its noise is not larger).
  int compared = 0;
  for (const auto& [key, m] : mine) {
    const auto it = sim.find(key);
    if (it == sim.end() || !m.flags.empty() || !it->second.flags.empty()) continue;
    EXPECT_LE(std::abs(m.beta - it->second.beta), 5.0 * std::sqrt(2.0) * it->second.u + 1e-12)
        << key.first << " column " << key.second << ": " << m.beta << " vs " << it->second.beta;
    ++compared;
  }
  EXPECT_GE(compared, 3 * (c1 - c0));
}

TEST(CaptureInitCli, PreviewIsOnePictureWithAPanelPerLight) {
  const fs::path dir = simulate_small_capture("capinit_preview");
  const fs::path cap = dir / "cap";
  const auto r = run_cli("capture init " + q(cap) + " --setup " + q(cap / "setup.toml") + " --out " +
                         q(dir / "m.toml") + " --preview " + q(dir / "preview.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat png = cv::imread((dir / "preview.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.type(), CV_8UC3);
  // Three panels (title 26 px + the picture stretched to 140 px) 4 px apart, and a 64-px legend.
  EXPECT_EQ(png.rows, 3 * (26 + 140 + 4) + 64);
  EXPECT_EQ(png.cols, 1000);
}

TEST(CaptureInitCli, GroupsByACsvAndFindsDarkFramesGivenApart) {
  const fs::path dir = simulate_small_capture("capinit_csv");
  const fs::path cap = dir / "cap", photos = dir / "photos", darks = dir / "darks";
  fs::create_directories(photos);
  fs::create_directories(darks);
  std::string csv = "file,light_id\n";
  int k = 0;
  for (const auto& e : fs::directory_iterator(cap)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".tif") continue;
    if (name.rfind("dark", 0) == 0) {
      fs::copy_file(e.path(), darks / ("lens_cap_" + name.substr(5)));
      continue;
    }
    const std::string light = name.substr(0, name.find('_'));
    const std::string renamed = "IMG_" + std::to_string(k++) + ".tif";
    fs::copy_file(e.path(), photos / renamed);
    csv += "photos/" + renamed + "," + light + "\n";
  }
  write_text(dir / "lights.csv", csv);
  auto r = run_cli("capture init " + q(photos) + " --dark " + q(darks) + " --setup " + q(cap / "setup.toml") +
                   " --lights-from " + q(dir / "lights.csv") + " --reference-factor 0.9 --out " +
                   q(dir / "m.toml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string m = read_text(dir / "m.toml");
  EXPECT_NE(m.find("dark = [\"darks/lens_cap_0.04s.tif\"]"), std::string::npos) << m;
  EXPECT_NE(m.find("radiance_factor = 0.9"), std::string::npos);
  r = run_cli("extract " + q(dir / "m.toml") + " --quiet --out " + q(dir / "s.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Dark frames listed in the grouping CSV with the light id "dark": their exposure_s must agree
// with the one the file records (within 1 %), as an image's must; then they are matched to the
// images like any dark frame.
TEST(CaptureInitCli, ACsvRowMarksADarkFrameAndItsExposureIsChecked) {
  const fs::path dir = simulate_small_capture("capinit_csv_dark");
  const fs::path cap = dir / "cap", photos = dir / "photos";
  fs::create_directories(photos);
  std::string csv = "file,light_id,exposure_s\n", wrong = csv;
  int k = 0;
  for (const auto& e : fs::directory_iterator(cap)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".tif") continue;
    const bool dark = name.rfind("dark", 0) == 0;
    // "dark_0.04s.tif" / "L-20_0.04s.tif": the exposure between the last '_' and the 's'.
    const std::string exposure = name.substr(name.rfind('_') + 1, name.size() - name.rfind('_') - 6);
    const std::string renamed = "IMG_" + std::to_string(k++) + ".tif";
    fs::copy_file(e.path(), photos / renamed);
    const std::string light = dark ? "dark" : name.substr(0, name.find('_'));
    csv += "photos/" + renamed + "," + light + "," + exposure + "\n";
    wrong += "photos/" + renamed + "," + light + "," + (dark ? "9" : exposure) + "\n";
  }
  write_text(dir / "lights.csv", csv);
  write_text(dir / "wrong.csv", wrong);
  const std::string common = "capture init " + q(photos) + " --setup " + q(cap / "setup.toml") +
                             " --reference-factor 0.9 --out " + q(dir / "m.toml") + " --lights-from ";
  auto r = run_cli(common + q(dir / "lights.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string m = read_text(dir / "m.toml");
  EXPECT_NE(m.find("3 dark frame(s)"), std::string::npos) << m;
  EXPECT_EQ(m.find("dark = []"), std::string::npos) << m;
  fs::remove(dir / "m.toml");
  r = run_cli(common + q(dir / "wrong.csv"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("wrong.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("exposure_s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("dark frame"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m.toml"));
}

TEST(CaptureInitCli, AMattSampleNeedsTheReferenceSaid) {
  // A Lambertian grey sample: both strips' profiles are a diffuse white's (up to noise), so the
  // profile cannot decide; --reference does.
  const fs::path dir = temp_dir("capinit_matt");
  write_text(dir / "lambert.json", R"({"model":"lambert","params":{"kd":[0.3,0.3,0.3]}})");
  auto r =
      run_cli("simulate --material " + q(dir / "lambert.json") +
              " --rows 24 --lights 0,-20 --exposures 0.04,0.16 --seed 3 --quiet --out " + q(dir / "cap"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string common = "capture init " + q(dir / "cap") + " --setup " + q(dir / "cap" / "setup.toml") +
                             " --out " + q(dir / "m.toml");
  r = run_cli(common);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot tell the reference white from the sample"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--reference above|below"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m.toml"));
  r = run_cli(common + " --reference below --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["reference_decided_by"], "--reference");
  EXPECT_GE(j["reference_rows"][0].get<int>(), 12);
}

// Each case: what is done to a fresh capture, the arguments after the photographs, and a part
// of the message.
struct CaptureBadCase {
  std::string name;
  std::function<void(const fs::path& cap)> spoil;
  std::string args;
  std::string message;
};

TEST(CaptureInitCli, EveryBadInputIsExitTwoWithAMessageAndNoManifest) {
  const fs::path dir = simulate_small_capture("capinit_bad");
  const fs::path cap = dir / "cap";
  const std::vector<CaptureBadCase> cases{
      {"no exposure time",
       [](const fs::path& c) {
         cv::imwrite((c / "L0_extra.png").string(),
                     cv::Mat(24, 3872, CV_16UC3, cv::Scalar(1000, 1000, 1000)));
       },
       "", "L0_extra.png: field 'exposure_s': the image records no exposure time"},
      {"an image of no light",
       [](const fs::path& c) { fs::copy_file(c / "L0_0.01s.tif", c / "L7_0.01s.tif"); }, "",
       "L7_0.01s.tif: the file name names no light of the setup"},
      {"a light without images",
       [](const fs::path& c) {
         for (const char* e : {"0.01", "0.04", "0.16"}) fs::remove(c / ("L-40_" + std::string(e) + "s.tif"));
       },
       "", "light 'L-40' of the setup has no images"},
      {"a CSV light not in the setup",
       [](const fs::path& c) {
         write_text(c.parent_path() / "g.csv", "file,light_id\ncap/L0_0.01s.tif,L9\n");
       },
       "--lights-from GROUPING", "field 'light_id': 'L9' is not a light of the setup"},
      {"a percentage as reference factor", [](const fs::path&) {}, "--reference-factor 90",
       "did you mean 0.9?"},
      {"an unknown reference side", [](const fs::path&) {}, "--reference left",
       "unknown reference side 'left'"},
      {"a missing folder", [](const fs::path& c) { fs::remove_all(c / "nothing"); }, "MISSING",
       "no such file or folder"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const fs::path work = dir / ("case" + std::to_string(i++));
    fs::create_directories(work);
    fs::copy(cap, work / "cap", fs::copy_options::recursive);
    c.spoil(work / "cap");
    std::string args = std::regex_replace(c.args, std::regex("GROUPING"), q(work / "g.csv"));
    std::string photos = q(work / "cap");
    if (args == "MISSING") {
      args.clear();
      photos = q(work / "cap" / "nothing");
    }
    const auto r = run_cli("capture init " + photos + " --setup " + q(work / "cap" / "setup.toml") + " " +
                           args + " --out " + q(work / "m.toml"));
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(work / "m.toml")) << c.name;
  }
  // An existing manifest is not replaced without --force.
  write_text(dir / "old.toml", "x");
  const auto r = run_cli("capture init " + q(cap) + " --setup " + q(cap / "setup.toml") + " --out " +
                         q(dir / "old.toml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(read_text(dir / "old.toml"), "x");
}

}  // namespace
}  // namespace photogonio::test
