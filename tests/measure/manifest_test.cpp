#include "photogonio/measure/manifest.h"

#include <fstream>

#include <gtest/gtest.h>

#include "photogonio/core/error.h"
#include "support/test_support.h"

namespace photogonio::measure {
namespace {
namespace fs = std::filesystem;

class ManifestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("manifest");
    geometry::Setup s = geometry::default_setup({0.0, -20.0});
    s.camera.height_px = 40;
    s.camera.principal_y_px = 19.5;
    std::ofstream(dir_ / "setup.toml") << geometry::to_toml(s);
    for (const char* f : {"a1.tif", "a2.tif", "b1.tif", "dark1.tif", "dark2.tif"})
      std::ofstream(dir_ / f) << "x";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string base(
      const std::string& reference = "[reference]\ntype = \"white-on-cylinder\"\nradiance_factor = 0.9\n") {
    return "setup = \"setup.toml\"\ncamera = \"generic\"\nlight_spd = \"A\"\ncolumn_stride = 2\n"
           "row_average = \"median-mad\"\n\n[regions]\nsample_rows = [10, 15]\nreference_rows = [25, "
           "30]\n\n" +
           reference +
           "\n[[lights]]\nid = \"L0\"\ndark = \"dark1.tif\"\n  [[lights.images]]\n  file = \"a1.tif\"\n  "
           "exposure_s = 0.01\n"
           "  [[lights.images]]\n  file = \"a2.tif\"\n  exposure_s = 0.04\n  dark = [\"dark2.tif\"]\n"
           "\n[[lights]]\nid = \"L-20\"\n  [[lights.images]]\n  file = \"b1.tif\"\n  dark = []\n";
  }
  Manifest parse(const std::string& text) { return parse_manifest(text, dir_ / "manifest.toml"); }
  void expect_error(const std::string& text, const std::string& field) {
    try {
      parse(text);
      ADD_FAILURE() << "no error for " << field;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("manifest.toml"), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
};

TEST_F(ManifestTest, ReadsEveryFieldAndResolvesRelativePaths) {
  const Manifest m = parse(base());
  EXPECT_EQ(m.setup.camera.height_px, 40);
  ASSERT_TRUE(m.camera);
  EXPECT_EQ(m.camera->channel_count(), 3u);
  EXPECT_EQ(m.column_stride, 2);
  EXPECT_EQ(m.row_average, imaging::RowAverage::kMedianMad);
  EXPECT_EQ(m.sample_rows.begin, 10);
  EXPECT_EQ(m.reference_rows.end, 30);
  ASSERT_EQ(m.reference.radiance_factor.size(), 3u);
  EXPECT_DOUBLE_EQ(m.reference.radiance_factor[1], 0.9);
  ASSERT_EQ(m.lights.size(), 2u);
  EXPECT_EQ(m.lights[0].images[0].file, dir_ / "a1.tif");
  EXPECT_EQ(m.lights[0].images[0].dark, std::vector<fs::path>{dir_ / "dark1.tif"});  // the light's default
  EXPECT_EQ(m.lights[0].images[1].dark, std::vector<fs::path>{dir_ / "dark2.tif"});
  EXPECT_TRUE(std::isnan(m.lights[1].images[0].exposure_s));  // from the file
  EXPECT_TRUE(m.lights[1].images[0].dark.empty());
  EXPECT_FALSE(m.uncertainty.stated);
  EXPECT_EQ(m.column_end, m.setup.camera.width_px);
}

TEST_F(ManifestTest, ReferenceRadianceFactorFromASpectrumGoesThroughTheCamera) {
  std::ofstream(dir_ / "white.csv") << "wavelength_nm,value\n380,0.5\n780,0.5\n";
  const Manifest m =
      parse(base("[reference]\ntype = \"white-on-cylinder\"\nradiance_factor = \"white.csv\"\n"));
  for (double k : m.reference.radiance_factor) EXPECT_NEAR(k, 0.5, 1e-9);
}

TEST_F(ManifestTest, FlatTile) {
  const Manifest m =
      parse(base("[reference]\ntype = \"flat-tile\"\nradiance_factor = [0.99, 0.98, 0.97]\n"
                 "centre_mm = [0, -10, 70]\nnormal = [0, 0, 2]\ncolumns = [100, 120]\n"));
  EXPECT_EQ(m.reference.kind, ReferenceKind::kFlatTile);
  EXPECT_DOUBLE_EQ(m.reference.tile_normal.z(), 1.0);
  EXPECT_EQ(m.reference.tile_column_end, 120);
}

TEST_F(ManifestTest, BadFieldsAreNamed) {
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = base();
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return s.replace(p, from.size(), to);
  };
  expect_error(with("sample_rows = [10, 15]", "sample_rows = [38, 45]"), "regions.sample_rows");
  expect_error(with("reference_rows = [25, 30]", "reference_rows = [12, 14]"), "regions.reference_rows");
  expect_error(with("dark = \"dark1.tif\"", "dark = \"nodark.tif\""), "lights[0].dark");
  expect_error(with("  dark = []\n", ""), "lights[1].images[0].dark");
  expect_error(with("id = \"L-20\"", "id = \"L-99\""), "lights[1].id");
  expect_error(with("exposure_s = 0.01", "exposure_s = -1"), "lights[0].images[0].exposure_s");
  expect_error(with("file = \"a1.tif\"", "file = \"missing.tif\""), "lights[0].images[0].file");
  expect_error(with("column_stride = 2", "column_stride = 0"), "column_stride");
  expect_error(with("column_stride = 2", "colum_stride = 2"), "colum_stride");
  expect_error(with("type = \"white-on-cylinder\"", "type = \"grey-card\""), "reference.type");
  expect_error(with("radiance_factor = 0.9", "radiance_factor = [0.9, 0.9]"), "reference.radiance_factor");
  expect_error(with("camera = \"generic\"", "camera = \"nocam.csv\""), "camera");
  expect_error(with("setup = \"setup.toml\"", "setup = \"nosetup.toml\""), "setup");
  expect_error(with("[regions]", "[regions]\nbogus = 1"), "regions.bogus");
  expect_error("setup = \"setup.toml\"\n[regions\n", "manifest.toml");
}

TEST_F(ManifestTest, ContradictionsAreNamedWithTheirLine) {
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = base();
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return s.replace(p, from.size(), to);
  };
  auto message = [&](const std::string& text) -> std::string {
    try {
      parse(text);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  // b1.tif (line 29 of base()) listed first as a2.tif's file (line 22).
  const std::string twice = message(with("file = \"a2.tif\"", "file = \"./b1.tif\""));
  EXPECT_NE(twice.find("manifest.toml:29: field 'lights[1].images[0].file'"), std::string::npos) << twice;
  EXPECT_NE(twice.find("listed twice (also line 22, lights[0].images[1].file)"), std::string::npos) << twice;
  // An image as its own dark frame, per image and through the light's default.
  const std::string own = message(with("dark = [\"dark2.tif\"]", "dark = [\"dark2.tif\", \"a2.tif\"]"));
  EXPECT_NE(own.find("field 'lights[0].images[1].dark'"), std::string::npos) << own;
  EXPECT_NE(own.find("its own dark frame"), std::string::npos) << own;
  const std::string own_light = message(with("dark = \"dark1.tif\"", "dark = \"a1.tif\""));
  EXPECT_NE(own_light.find("field 'lights[0].dark'"), std::string::npos) << own_light;
  // exposure_override states that exposure_s wins: it needs one.
  const std::string lone = message(with("  dark = []\n", "  dark = []\n  exposure_override = true\n"));
  EXPECT_NE(lone.find("lights[1].images[0].exposure_override"), std::string::npos) << lone;
  const Manifest m = parse(with("exposure_s = 0.04", "exposure_s = 0.04\n  exposure_override = true"));
  EXPECT_TRUE(m.lights[0].images[1].exposure_override);
  EXPECT_FALSE(m.lights[0].images[0].exposure_override);
  const Manifest plain = parse(base());
  EXPECT_EQ(plain.lights[0].images[0].line, 20);  // its exposure_s
  EXPECT_EQ(plain.lights[1].images[0].line, 29);  // its file (no exposure_s)
}

TEST_F(ManifestTest, GeometricUncertaintyInlineOrByPath) {
  std::string s = base();
  s.insert(0, "uncertainty = \"sigmas.toml\"\n");
  std::ofstream(dir_ / "sigmas.toml") << "[cylinder]\nradius_mm = 5\n[[light]]\nid = \"*\"\ntheta_deg = 4\n";
  const Manifest m = parse(s);
  EXPECT_TRUE(m.uncertainty.stated);
  EXPECT_DOUBLE_EQ(m.uncertainty.sigmas.radius_mm, 5.0);
  EXPECT_DOUBLE_EQ(m.uncertainty.sigmas.for_light("L0").theta_deg, 4.0);
  const auto files = m.input_files();
  EXPECT_NE(std::find(files.begin(), files.end(), dir_ / "sigmas.toml"), files.end());
}

}  // namespace
}  // namespace photogonio::measure
