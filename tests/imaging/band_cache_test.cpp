// Decoding each file once: a band cache serves the header and the strips' rows of a file that
// cannot be read band by band from one decode, and reads our own TIFFs band by band as before.
#include <gtest/gtest.h>

#include "photogonio/imaging/band_cache.h"
#include "photogonio/imaging/image_io.h"
#include "support/test_support.h"

namespace photogonio::imaging {
namespace {

Image ramp(int w, int h) {
  Image im(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = static_cast<float>(100 * y + x + c);
  im.meta.exposure_s = 0.01;
  return im;
}

TEST(BandCache, AnOpenCvFileIsDecodedOnceAndItsBandsAreTheFilesRows) {
  const auto dir = test::temp_dir("band-cache");
  write_image8(dir / "a.png", ramp(40, 10));  // 8-bit PNG: decoded by OpenCV
  ASSERT_FALSE(is_band_readable(dir / "a.png"));
  BandCache cache({{2, 5}, {7, 9}});
  ReadOptions o;
  o.cache = &cache;
  const ImageHeader h = read_image_header(dir / "a.png", o);
  EXPECT_EQ(h.width, 40);
  EXPECT_EQ(h.height, 10);
  for (auto [b, e] : {std::pair{2, 5}, std::pair{3, 4}, std::pair{7, 9}, std::pair{2, 5}}) {
    ReadOptions band = o;
    band.row_begin = b;
    band.row_end = e;
    band.exposure_s = 0.5;
    const Image im = read_image(dir / "a.png", band);
    ReadOptions direct = band;
    direct.cache = nullptr;
    const Image want = read_image(dir / "a.png", direct);
    EXPECT_EQ(im.data, want.data) << b << ".." << e;
    EXPECT_EQ(im.meta.row_offset, b);
    EXPECT_DOUBLE_EQ(im.meta.exposure_s, 0.5);
  }
  EXPECT_EQ(cache.decodes(), 1);
  // A band outside the kept ones is read from the file, not from the cache.
  ReadOptions other = o;
  other.row_begin = 0;
  other.row_end = 2;
  EXPECT_EQ(read_image(dir / "a.png", other).height, 2);
  EXPECT_EQ(cache.decodes(), 1);
}

TEST(BandCache, OurTiffsAreReadBandByBandNotCached) {
  const auto dir = test::temp_dir("band-cache-tiff");
  write_tiff16(dir / "a.tif", ramp(40, 10));
  ASSERT_TRUE(is_band_readable(dir / "a.tif"));
  BandCache cache({{2, 5}});
  ReadOptions o;
  o.cache = &cache;
  o.row_begin = 2;
  o.row_end = 5;
  EXPECT_EQ(read_image(dir / "a.tif", o).at(1, 0, 0), 201.0f);
  EXPECT_EQ(cache.decodes(), 0);
}

}  // namespace
}  // namespace photogonio::imaging
