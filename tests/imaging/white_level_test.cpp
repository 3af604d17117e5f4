// The white level of a file that does not state it, from the pile-up at the top of its histogram.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "photogonio/imaging/hdr.h"
#include "photogonio/imaging/image_io.h"
#include "photogonio/imaging/white_level.h"
#include "support/test_support.h"

namespace photogonio::imaging {
namespace {

// Codes of a smooth scene (an exponential tail of bright pixels) clipped at `clip`.
std::vector<std::uint64_t> histogram(double clip, unsigned seed = 3) {
  std::vector<std::uint64_t> counts(65536, 0);
  std::mt19937 rng(seed);
  std::exponential_distribution<double> bright(1.0 / 4000.0);
  for (int i = 0; i < 200000; ++i) {
    const double v = std::min(std::round(bright(rng)), clip);
    ++counts[static_cast<std::size_t>(std::min(v, 65535.0))];
  }
  return counts;
}

TEST(WhiteLevel, APileUpAtTheTopIsTheLevel) {
  // exp(−20000/4000) = 0.7 % of 200 000 pixels sit on the clip: a pile-up.
  EXPECT_DOUBLE_EQ(white_level_from_histogram(histogram(20000)), 20000.0);
}

TEST(WhiteLevel, AThinTailIsNoPileUp) {
  // Unclipped (the brightest of 200 000 is near 4000 · ln 200 000 ≈ 49 000), the top codes
  // hold one pixel each.
  EXPECT_TRUE(std::isnan(white_level_from_histogram(histogram(65535))));
}

TEST(WhiteLevel, APlainTiffThatClipsIsSaturatedAtItsPileUp) {
  const auto dir = test::temp_dir("white-level");
  Image im(256, 64, 1);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) im.at(x, y, 0) = static_cast<float>(std::min(300.0 * x, 60000.0));
  im.meta.white_level_dn = std::nan("");  // a file that states no level
  im.meta.exposure_s = 0.01;
  write_tiff16(dir / "clip.tif", im);
  const ImageHeader h = read_image_header(dir / "clip.tif");
  EXPECT_FALSE(h.meta.white_level_stated);
  EXPECT_DOUBLE_EQ(white_level_of_file(dir / "clip.tif"), 60000.0);
  // The merge of that single exposure flags the clipped pixels (300 x ≥ 0.98 · 60000) saturated.
  const HdrResult r = merge_linear_files({{dir / "clip.tif", 0.01, {}, "", 0, ""}});
  for (int x = 0; x < im.width; ++x)
    EXPECT_EQ((r.flags[static_cast<std::size_t>(x)] & kHdrSaturated) != 0, 300.0 * x >= 0.98 * 60000.0) << x;
}

}  // namespace
}  // namespace photogonio::imaging
