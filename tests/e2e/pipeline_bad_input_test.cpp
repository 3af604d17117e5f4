// `photogonio simulate` / `photogonio extract` on bad captures: a clear message, a non-zero
// exit and no output left behind.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace photogonio {
namespace {
namespace fs = std::filesystem;

void replace_in_file(const fs::path& p, const std::string& from, const std::string& to) {
  std::string s = photogonio::test::read_text(p);
  const auto pos = s.find(from);
  ASSERT_NE(pos, std::string::npos) << from;
  s.replace(pos, from.size(), to);
  std::ofstream(p) << s;
}

// A small capture through the CLI: the built-in setup cropped to 24 rows, two lights, two exposures.
fs::path make_capture(const fs::path& root, const std::string& name, const std::string& extra = "") {
  const fs::path dir = root / name;
  const auto r = test::run_cli("simulate --material red --out '" + dir.string() +
                               "' --rows 24 --lights 0,-30 --exposures 0.01,0.16 --quiet " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir;
}

class ExtractBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::temp_dir("extract-bad");
    dir_ = make_capture(root_, "cap");
    out_ = root_ / "samples.csv";
  }
  void TearDown() override { fs::remove_all(root_); }
  test::CliResult extract() {
    return test::run_cli("extract '" + (dir_ / "manifest.toml").string() + "' --out '" + out_.string() + "'");
  }
  void expect_failure(const std::string& must_contain) {
    const auto r = extract();
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find(must_contain), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out_));
    EXPECT_FALSE(fs::exists(out_.string() + ".json"));
    // Nothing else either (no temporary files beside the output).
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(root_)) files += e.is_regular_file();
    EXPECT_EQ(files, 0u);
  }
  fs::path root_, dir_, out_;
};

TEST_F(ExtractBadInput, AGoodCaptureExtracts) {
  const auto r = extract();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out_));
  const std::string sidecar = photogonio::test::read_text(out_.string() + ".json");
  for (const char* key : {"\"setup\"", "\"channels\"", "\"units\"", "\"provenance\"", "\"version\""})
    EXPECT_NE(sidecar.find(key), std::string::npos) << key;
  const std::string csv = photogonio::test::read_text(out_);
  EXPECT_NE(
      csv.find(
          "light_id,theta_l_deg,column,theta_s_deg,theta_i_deg,phi_i_deg,theta_r_deg,phi_r_deg,inplane_i_deg,"
          "inplane_r_deg,lx,ly,lz,vx,vy,vz,beta_r,u_beta_r,beta_g,u_beta_g,beta_b,u_beta_b,flags"),
      std::string::npos);
  // A second run does not overwrite without --force.
  const auto again = extract();
  EXPECT_NE(again.exit_code, 0);
}

TEST_F(ExtractBadInput, TruncatedImage) {
  const fs::path img = dir_ / "L0_0.16s.tif";
  fs::resize_file(img, fs::file_size(img) / 2);
  expect_failure("L0_0.16s.tif");
}

TEST_F(ExtractBadInput, MismatchedImageSize) {
  fs::create_directories(root_ / "other");
  const auto r = test::run_cli("simulate --material red --out '" + (root_ / "other" / "small").string() +
                               "' --rows 20 --lights 0,-30 --exposures 0.01,0.16 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  fs::copy_file(root_ / "other" / "small" / "L0_0.16s.tif", dir_ / "L0_0.16s.tif",
                fs::copy_options::overwrite_existing);
  fs::remove_all(root_ / "other");
  expect_failure("L0_0.16s.tif");
}

TEST_F(ExtractBadInput, MissingDarkFrame) {
  fs::remove(dir_ / "dark_0.01s.tif");
  expect_failure("dark");
}

TEST_F(ExtractBadInput, StripOutsideTheImage) {
  replace_in_file(dir_ / "manifest.toml", "sample_rows = [", "sample_rows = [30, 35]\n# was [");
  expect_failure("regions.sample_rows");
}

TEST_F(ExtractBadInput, SaturatedInEveryExposure) {
  fs::remove_all(dir_);
  const auto r = test::run_cli("simulate --material red --out '" + dir_.string() +
                               "' --rows 24 --lights 0 --exposures 4,8 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_failure("saturated in every exposure");
}

TEST(SimulateBadInput, UnknownMaterialLeavesNoDirectory) {
  const fs::path root = test::temp_dir("simulate-bad");
  const auto r = test::run_cli("simulate --material silver --out '" + (root / "cap").string() + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("silver"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root / "cap"));
  const auto bad_exp = test::run_cli("simulate --material red --rows 24 --exposures 0.01,-1 --out '" +
                                     (root / "cap").string() + "'");
  EXPECT_NE(bad_exp.exit_code, 0);
  EXPECT_FALSE(fs::exists(root / "cap"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace photogonio
