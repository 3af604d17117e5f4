// Contradictory inputs are refused (exit 2, a message naming the manifest's line and field, no
// output): an exposure_s the file's own record contradicts, one image listed twice, an image as
// its own dark frame, a dark frame brighter than its image (docs/measure.md).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace photogonio {
namespace {
namespace fs = std::filesystem;
using test::q;

class Contradictions : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::temp_dir("contradictions");
    dir_ = root_ / "cap";
    const auto r = test::run_cli("simulate --material red --out " + q(dir_) +
                                 " --rows 24 --lights 0 --exposures 0.01,0.16 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    out_ = root_ / "samples.csv";
  }
  void TearDown() override { fs::remove_all(root_); }
  // Replaces the first `from` in the manifest by `to`.
  void edit(const std::string& from, const std::string& to) {
    std::string s = test::read_text(dir_ / "manifest.toml");
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    std::ofstream(dir_ / "manifest.toml") << s;
  }
  // The 1-based line of the first `text` in the manifest.
  long line_of(const std::string& text) {
    const std::string s = test::read_text(dir_ / "manifest.toml");
    const auto at = s.find(text);
    EXPECT_NE(at, std::string::npos) << text;
    return 1 + static_cast<long>(std::count(s.begin(), s.begin() + static_cast<long>(at), '\n'));
  }
  test::CliResult extract() {
    return test::run_cli("extract " + q(dir_ / "manifest.toml") + " --out " + q(out_) + " --quiet");
  }
  void expect_refused(const std::vector<std::string>& fragments) {
    const auto r = extract();
    EXPECT_EQ(r.exit_code, 2) << r.err;
    for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << f << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out_));
    EXPECT_FALSE(fs::exists(out_.string() + ".json"));
  }
  fs::path root_, dir_, out_;
};

TEST_F(Contradictions, AnExposureTheFileContradictsIsRefusedUnlessOverridden) {
  // The files record 0.01 s and 0.16 s; the manifest swaps them.
  edit("exposure_s = 0.01", "exposure_s = 0.16x");
  edit("exposure_s = 0.16\n", "exposure_s = 0.01\n");
  edit("exposure_s = 0.16x", "exposure_s = 0.16");
  const long line = line_of("exposure_s = 0.16");
  expect_refused({"manifest.toml:" + std::to_string(line) + ":", "lights[L0].images[0].exposure_s",
                  "L0_0.01s.tif", "exposure_override"});
  // Within 1 %: the file's rounding, accepted.
  edit("exposure_s = 0.16", "exposure_s = 0.01005");
  edit("exposure_s = 0.01\n", "exposure_s = 0.16\n");
  EXPECT_EQ(extract().exit_code, 0);
  fs::remove(out_);
  fs::remove(out_.string() + ".json");
  // 2 % off, stated as the truth: used.
  edit("exposure_s = 0.01005", "exposure_s = 0.0102\n  exposure_override = true");
  const auto r = extract();
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(Contradictions, OverrideWithoutAnExposureIsRefused) {
  edit("exposure_s = 0.01", "exposure_override = true");
  expect_refused({"manifest.toml:", "lights[0].images[0].exposure_override"});
}

TEST_F(Contradictions, TheSameImageListedTwice) {
  edit("file = \"L0_0.16s.tif\"", "file = \"./L0_0.01s.tif\"");
  expect_refused({"manifest.toml:" + std::to_string(line_of("./L0_0.01s.tif")) + ":",
                  "lights[0].images[1].file", "listed twice"});
}

TEST_F(Contradictions, AnImageAsItsOwnDarkFrame) {
  edit("dark = [\"dark_0.01s.tif\"", "dark = [\"L0_0.01s.tif\"");
  expect_refused({"manifest.toml:", "lights[0].images[0].dark", "its own dark frame"});
}

TEST_F(Contradictions, ADarkFrameBrighterThanItsImage) {
  // The 0.16 s image and its dark frame swapped on disk (both record 0.16 s).
  fs::rename(dir_ / "L0_0.16s.tif", root_ / "swap.tif");
  fs::rename(dir_ / "dark_0.16s.tif", dir_ / "L0_0.16s.tif");
  fs::rename(root_ / "swap.tif", dir_ / "dark_0.16s.tif");
  expect_refused({"manifest.toml:", "lights[L0].images[1].dark", "brighter on average", "dark_0.16s.tif"});
}

}  // namespace
}  // namespace photogonio
