// Camera response curves: the CSV, linearisation, [Debevec1997] recovery from a bracket of
// 8-bit files, and the refusals of mixed brackets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "imaging/synthetic_bracket.h"
#include "photogonio/core/error.h"
#include "photogonio/imaging/hdr.h"
#include "photogonio/imaging/image_io.h"
#include "photogonio/imaging/response_curve.h"
#include "support/test_support.h"

namespace photogonio::imaging {
namespace {

namespace fs = std::filesystem;
constexpr double kGamma = 2.2;

// A scene whose radiance spans four decades across the columns (and a little down the rows),
// so that every code is reached by several exposures.
double scene(int x, int y, int width) {
  return std::pow(10.0, -4.0 + 4.0 * x / (width - 1.0)) * (1.0 + 0.01 * y);
}

// An 8-bit gamma-2.2 bracket of that scene: code = round(255 · clamp(X t)^(1/2.2)).
std::vector<fs::path> write_gamma_bracket(const fs::path& dir, const std::vector<double>& times,
                                          int width = 400, int height = 16) {
  std::vector<fs::path> files;
  for (std::size_t k = 0; k < times.size(); ++k) {
    Image im(width, height, 3);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        for (int c = 0; c < 3; ++c) {
          const double e = std::clamp(scene(x, y, width) * times[k] * (1.0 - 0.1 * c), 0.0, 1.0);
          im.at(x, y, c) = static_cast<float>(std::round(255.0 * std::pow(e, 1.0 / kGamma)));
        }
    files.push_back(dir / ("e" + std::to_string(k) + ".png"));
    write_image8(files.back(), im);
  }
  return files;
}

TEST(ResponseCurve, RecoveredFromAGammaBracketMatchesTheKnownCurve) {
  const fs::path dir = test::temp_dir("crf-recover");
  const std::vector<double> times{1.0, 1.0 / 4, 1.0 / 16, 1.0 / 64, 1.0 / 256};
  const auto files = write_gamma_bracket(dir, times);
  const ResponseRecovery r = recover_response(files, times);
  ASSERT_EQ(r.curve.code.size(), 256u);
  ASSERT_EQ(r.curve.channel_count(), 3);
  EXPECT_EQ(r.format, "png");
  for (int c = 0; c < 3; ++c) {
    // The curve's scale is arbitrary: compare shapes after the mean log ratio over codes 32..224.
    double mean_log = 0;
    int n = 0;
    for (int z = 32; z <= 224; ++z, ++n)
      mean_log += std::log(r.curve.normalised(c, z) / std::pow(z / 255.0, kGamma));
    mean_log /= n;
    for (int z = 32; z <= 224; ++z) {
      // Rounding to whole codes moves a pixel's exposure by up to half a code, a relative
      // exposure of kGamma / (2 z); the recovered curve must stay within twice that.
      const double tolerance = kGamma / z;
      const double ratio =
          std::exp(std::log(r.curve.normalised(c, z) / std::pow(z / 255.0, kGamma)) - mean_log);
      EXPECT_NEAR(ratio, 1.0, tolerance) << "channel " << c << " code " << z;
    }
  }
}

TEST(ResponseCurve, CsvRoundTripsAndLinearisesCodes) {
  const fs::path dir = test::temp_dir("crf-csv");
  ResponseCurve g;
  g.channels = {"r", "g", "b"};
  g.exposure.assign(3, {});
  for (int z = 0; z < 256; ++z) {
    g.code.push_back(z);
    for (auto& e : g.exposure) e.push_back(std::pow(std::max(z, 1) / 255.0, kGamma));
  }
  test::write_text(dir / "crf.csv", response_curve_csv(g, {"gamma 2.2"}));
  const ResponseCurve back = read_response_curve(dir / "crf.csv");
  ASSERT_EQ(back.code.size(), 256u);
  Image im(2, 1, 3);
  im.meta.linear = false;
  im.at(0, 0, 0) = 128;
  im.at(1, 0, 2) = 255;
  linearise(im, back);
  EXPECT_TRUE(im.meta.linear);
  EXPECT_NEAR(im.at(0, 0, 0), kLinearisedFullScaleDn * std::pow(128 / 255.0, kGamma), 1e-3);
  EXPECT_NEAR(im.at(1, 0, 2), kLinearisedFullScaleDn, 1e-3);
  EXPECT_DOUBLE_EQ(im.meta.white_level_dn, kLinearisedFullScaleDn);
}

TEST(ResponseCurve, BadCsvNamesFileLineAndColumn) {
  const fs::path dir = test::temp_dir("crf-bad");
  test::write_text(dir / "dec.csv", "code,r\n0,0.1\n1,0.3\n2,0.2\n");
  try {
    read_response_curve(dir / "dec.csv");
    FAIL() << "a decreasing curve was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("dec.csv:4"), std::string::npos) << m;
    EXPECT_NE(m.find("'r'"), std::string::npos) << m;
  }
  test::write_text(dir / "nocode.csv", "level,r\n0,0.1\n1,0.3\n");
  EXPECT_THROW(read_response_curve(dir / "nocode.csv"), InputError);
}

TEST(ResponseCurve, ABracketMixingFormatsOrLinearFilesIsRefused) {
  const fs::path dir = test::temp_dir("crf-mixed");
  const auto files = write_gamma_bracket(dir, {1.0, 0.25}, 32, 4);
  Image lin(32, 4, 3, 100.0f);
  lin.meta.exposure_s = 0.5;
  write_tiff16(dir / "lin.tif", lin);
  try {
    recover_response({files[0], dir / "lin.tif"}, {1.0, 0.5});
    FAIL() << "a linear TIFF in the bracket was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lin.tif"), std::string::npos) << e.what();
  }
  Image jpg(32, 4, 3, 100.0f);
  write_image8(dir / "e.jpg", jpg);
  try {
    recover_response({files[0], dir / "e.jpg"}, {1.0, 0.5});
    FAIL() << "a bracket of a PNG and a JPEG was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mix"), std::string::npos) << e.what();
  }
  // No exposure times in PNGs and none given.
  EXPECT_THROW(recover_response(files), InputError);
}

TEST(ResponseCurve, NonLinearFilesAreRefusedByTheLinearMergeAndLinearisedWithACurve) {
  const fs::path dir = test::temp_dir("crf-merge");
  const std::vector<double> times{1.0, 0.25};
  const auto files = write_gamma_bracket(dir, times, 64, 4);
  std::vector<BracketFile> bracket;
  for (std::size_t k = 0; k < files.size(); ++k) bracket.push_back({files[k], times[k], {}, "", 0, ""});
  try {
    merge_linear_files(bracket);
    FAIL() << "8-bit PNGs were merged as linear";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("non-linear"), std::string::npos) << e.what();
  }
  ResponseCurve g;
  g.channels = {"y"};
  g.exposure.assign(1, {});
  for (int z = 0; z < 256; ++z) {
    g.code.push_back(z);
    g.exposure[0].push_back(std::pow(std::max(z, 1) / 255.0, kGamma));
  }
  ReadOptions ro;
  ro.response = &g;
  const HdrResult r = merge_linear_files(bracket, {}, ro);
  // Where neither exposure clips, the merged radiance is the scene's to the codes' rounding.
  for (int x = 8; x < 40; ++x) {
    const double want = scene(x, 0, 64) * kLinearisedFullScaleDn;
    const double code = 255.0 * std::pow(scene(x, 0, 64), 1.0 / kGamma);
    EXPECT_NEAR(r.radiance.at(x, 0, 0) / want, 1.0, kGamma / code) << x;
  }
}

}  // namespace
}  // namespace photogonio::imaging
