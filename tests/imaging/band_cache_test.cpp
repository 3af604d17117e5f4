// Decoding each file once: a band cache serves the header and the strips' rows of a file that
// cannot be read band by band from one decode, and reads our own TIFFs band by band as before.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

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

// A job that needs the whole picture before it knows the bands: decode() gives the file's
// whole image (one decode), keep() adds rows of it, and reads inside them are served without
// decoding again; a read inside bands set later but not kept decodes the file once more.
TEST(BandCache, AWholeDecodeKeepsTheRowsAskedForAfterwards) {
  const auto dir = test::temp_dir("band-cache-keep");
  write_image8(dir / "a.png", ramp(40, 12));
  BandCache cache(std::vector<std::pair<int, int>>{});
  const Image whole = cache.decode(dir / "a.png", {});
  EXPECT_EQ(whole.height, 12);
  EXPECT_EQ(cache.decodes(), 1);
  cache.keep(dir / "a.png", whole, {{3, 6}});
  // The same file by another name: told apart by its canonical path.
  ReadOptions o;
  o.cache = &cache;
  o.row_begin = 4;
  o.row_end = 6;
  const Image kept = read_image(dir / "." / "a.png", o);
  ReadOptions direct = o;
  direct.cache = nullptr;
  EXPECT_EQ(kept.data, read_image(dir / "a.png", direct).data);
  EXPECT_EQ(read_image_header(dir / "a.png", o).height, 12);
  EXPECT_EQ(cache.decodes(), 1);
  cache.set_bands({{8, 11}});
  o.row_begin = 8;
  o.row_end = 10;
  ReadOptions rows_8_10;
  rows_8_10.row_begin = 8;
  rows_8_10.row_end = 10;
  EXPECT_EQ(read_image(dir / "a.png", o).data, read_image(dir / "a.png", rows_8_10).data);
  EXPECT_EQ(cache.decodes(), 2);
  o.row_begin = 9;  // now kept
  (void)read_image(dir / "a.png", o);
  EXPECT_EQ(cache.decodes(), 2);
}

// The header of a file OpenCV decodes, read from the file's own header (no decode), is the one
// the decode gives: size, channels and every field of the metadata.
TEST(OpenCvHeader, ExrAndDeflateTiffHeadersAreTheDecodesWithoutDecoding) {
  const auto dir = test::temp_dir("opencv-header");
  cv::Mat rgb(7, 9, CV_16UC3, cv::Scalar(100, 2000, 30000)), grey(7, 9, CV_16UC1, cv::Scalar(1234));
  std::vector<std::pair<std::string, bool>> files;
  ASSERT_TRUE(cv::imwrite((dir / "rgb.tiff").string(), rgb, {cv::IMWRITE_TIFF_COMPRESSION, 8}));
  ASSERT_TRUE(cv::imwrite((dir / "grey.tiff").string(), grey, {cv::IMWRITE_TIFF_COMPRESSION, 8}));
  files = {{"rgb.tiff", true}, {"grey.tiff", true}};
  if (have_exr_reader()) {
    cv::Mat f3, f1;
    rgb.convertTo(f3, CV_32F, 0.5);
    grey.convertTo(f1, CV_32F, 0.5);
    ASSERT_TRUE(cv::imwrite((dir / "rgb.exr").string(), f3));
    ASSERT_TRUE(cv::imwrite((dir / "grey.exr").string(), f1));
    files.push_back({"rgb.exr", false});
    files.push_back({"grey.exr", false});
  }
  for (const auto& [name, tiff] : files) {
    ASSERT_FALSE(is_band_readable(dir / name)) << name;
    const ImageHeader h = read_image_header(dir / name);
    const Image im = read_image(dir / name);
    EXPECT_EQ(h.width, im.width) << name;
    EXPECT_EQ(h.height, im.height) << name;
    EXPECT_EQ(h.channels, im.channels) << name;
    EXPECT_FALSE(h.band_readable) << name;
    const ImageMeta &a = h.meta, &b = im.meta;
    EXPECT_EQ(a.format, b.format) << name;
    EXPECT_EQ(a.bit_depth, b.bit_depth) << name;
    EXPECT_EQ(a.linear, b.linear) << name;
    EXPECT_EQ(a.white_level_stated, b.white_level_stated) << name;
    EXPECT_TRUE(a.white_level_dn == b.white_level_dn ||
                (std::isnan(a.white_level_dn) && std::isnan(b.white_level_dn)))
        << name;
    EXPECT_EQ(a.black_level_dn, b.black_level_dn) << name;
    EXPECT_EQ(a.channel_names, b.channel_names) << name;
    EXPECT_EQ(a.source_height, b.source_height) << name;
    EXPECT_EQ(a.row_offset, 0) << name;
    EXPECT_EQ(a.format, tiff ? "tiff" : "exr") << name;
  }
}

}  // namespace
}  // namespace photogonio::imaging
