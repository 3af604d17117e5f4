// The strips' rows the geometry check reads (read_strip_rows) judge saturation as extract does:
// a plain 16-bit TIFF (no white level stated) that clips at 60000 saturates there, found from
// the pile-up of its histogram, so the merged strips are those of the capture it was made from;
// taken at full scale (65535) the clipped pixels would count and the highlight's peak come out
// far too low.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "photogonio/imaging/image_io.h"
#include "photogonio/measure/manifest.h"
#include "photogonio/measure/strip_rows.h"
#include "support/test_support.h"

namespace photogonio::measure {
namespace {

namespace fs = std::filesystem;

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

double peak(const std::vector<double>& v, double scale = 1.0) {
  double p = 0.0;
  for (double x : v)
    if (std::isfinite(x)) p = std::max(p, x * scale);
  return p;
}

// The largest relative difference of `got` × scale from `want` over the columns where both
// are finite and `want` is at least a tenth of its peak.
double largest_deviation(const std::vector<double>& got, const std::vector<double>& want, double scale) {
  const double floor = 0.1 * peak(want);
  double d = 0.0;
  for (std::size_t c = 0; c < want.size(); ++c)
    if (std::isfinite(got[c]) && std::isfinite(want[c]) && want[c] >= floor)
      d = std::max(d, std::abs(got[c] * scale / want[c] - 1.0));
  return d;
}

TEST(StripRows, APlainTiffThatClipsBelowFullScaleSaturatesAtItsPileUp) {
  const fs::path dir = test::temp_dir("strip-rows-clip");
  const fs::path cap = dir / "cap", clipped = dir / "clipped";
  // The long exposure saturates the highlight and the reference white.
  const auto r = test::run_cli(
      "simulate --material red --rows 24 --lights 0,-30 --exposures 0.01,0.5 --quiet --out " + test::q(cap));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Each file black-subtracted, scaled by 4 and clipped at 60000 (the 14-bit sensor's top is
  // 4 × 15871 = 63484), written as an uncompressed 16-bit TIFF that states no white level.
  constexpr double kBlackDn = 512.0, kScale = 4.0, kClip = 60000.0;
  fs::create_directories(clipped);
  for (const auto& e : fs::directory_iterator(cap)) {
    if (e.path().extension() != ".tif") continue;
    cv::Mat m = cv::imread(e.path().string(), cv::IMREAD_UNCHANGED), f;
    ASSERT_FALSE(m.empty());
    m.convertTo(f, CV_32F, kScale, -kScale * kBlackDn);
    cv::min(f, kClip, f);
    f.convertTo(m, CV_16U);
    ASSERT_TRUE(cv::imwrite((clipped / e.path().filename()).string(), m, {cv::IMWRITE_TIFF_COMPRESSION, 1}));
  }
  ASSERT_TRUE(imaging::is_band_readable(clipped / "L0_0.5s.tif"));  // photogonio's reader, band by band
  ASSERT_FALSE(imaging::read_image_header(clipped / "L0_0.5s.tif").meta.white_level_stated);
  fs::copy_file(cap / "setup.toml", clipped / "setup.toml");
  const std::string manifest = test::read_text(cap / "manifest.toml");
  test::write_text(clipped / "manifest.toml", manifest);
  test::write_text(clipped / "full.toml",
                   replace_all(manifest, "[sensor]\n", "[sensor]\nsaturation_dn = 65535\n"));

  const auto original = read_strip_rows(load_manifest(cap / "manifest.toml"));
  const auto at_pile_up = read_strip_rows(load_manifest(clipped / "manifest.toml"));
  const auto at_full_scale = read_strip_rows(load_manifest(clipped / "full.toml"));
  ASSERT_EQ(original.size(), 2u);
  const Manifest m = load_manifest(clipped / "manifest.toml");
  int clipping = 0, misjudged = 0;
  for (std::size_t li = 0; li < original.size(); ++li) {
    for (const bool reference : {false, true}) {
      // Whether the long exposure reaches the clip in these rows.
      imaging::ReadOptions rows;
      const RowBand& band = reference ? m.reference_rows : m.sample_rows;
      rows.row_begin = band.begin;
      rows.row_end = band.end;
      const imaging::Image longest = imaging::read_image(m.lights[li].images.back().file, rows);
      const bool clips = *std::max_element(longest.data.begin(), longest.data.end()) >= kClip;
      clipping += clips;
      const auto& want = reference ? original[li].reference : original[li].sample;
      const auto& got = reference ? at_pile_up[li].reference : at_pile_up[li].sample;
      const auto& full = reference ? at_full_scale[li].reference : at_full_scale[li].sample;
      const std::string what = original[li].light_id + (reference ? " reference" : " sample");
      ASSERT_EQ(got.size(), want.size());
      // The peak (the short exposure's alone where the long one clips) within 5 % (its noise is
      // a fraction of a percent).
      EXPECT_NEAR(peak(got, 1.0 / kScale) / peak(want), 1.0, 0.05) << what;
      misjudged += clips && largest_deviation(full, want, 1.0 / kScale) > 0.1;
    }
  }
  EXPECT_GE(clipping, 1);
  // Where the long exposure clips far above the level, the clipped pixels taken as valid move
  // the merged strip by more than 10 % in some column.
  EXPECT_GE(misjudged, 1);
}

}  // namespace
}  // namespace photogonio::measure
