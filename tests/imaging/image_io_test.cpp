#include <gtest/gtest.h>

#include <sys/resource.h>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "photogonio/core/error.h"
#include "photogonio/imaging/image_io.h"
#include "support/test_support.h"

namespace photogonio::imaging {
namespace {

namespace fs = std::filesystem;

Image ramp(int w, int h, int ch, double black) {
  Image img(w, h, ch);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < ch; ++c)
        img.at(x, y, c) = static_cast<float>((x * 37 + y * 1013 + c * 7919) % 60000);
  img.meta.black_level_dn = black;
  img.meta.white_level_dn = 65000;
  img.meta.exposure_s = 1.0 / 250.0;
  img.meta.iso = 100;
  img.meta.channel_names = ch == 3 ? std::vector<std::string>{"r", "g", "b"} : std::vector<std::string>{"y"};
  return img;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// A hand-made big-endian ("MM") classic TIFF: header, then one IFD at offset 8 of 12-byte
// entries, then whatever the test appends.
struct BigEndianTiff {
  std::vector<unsigned char> bytes = {'M', 'M', 0, 42, 0, 0, 0, 8};
  void put16(unsigned v) {
    bytes.push_back(static_cast<unsigned char>(v >> 8));
    bytes.push_back(static_cast<unsigned char>(v & 0xff));
  }
  void put32(unsigned v) {
    put16(v >> 16);
    put16(v & 0xffff);
  }
  // An entry whose value field holds `value` (a SHORT's value sits in its first two bytes).
  void entry(unsigned tag, unsigned type, unsigned count, unsigned value) {
    put16(tag);
    put16(type);
    put32(count);
    put32(value);
  }
  void short_entry(unsigned tag, unsigned v) { entry(tag, 3, 1, v << 16); }
  void long_entry(unsigned tag, unsigned v) { entry(tag, 4, 1, v); }
  void write(const fs::path& p) const {
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
};

TEST(Tiff16, RoundTripKeepsSamplesAndMetadata) {
  const fs::path p = test::temp_dir("tiff_rt") / "a.tif";
  Image img = ramp(123, 45, 3, 0);
  img.data[5] = -3.0f;  // below black after subtraction: clamped to 0 on disk
  write_tiff16(p, img);
  const Image back = read_image(p);
  ASSERT_EQ(back.width, 123);
  ASSERT_EQ(back.height, 45);
  ASSERT_EQ(back.channels, 3);
  for (std::size_t i = 0; i < img.data.size(); ++i) ASSERT_EQ(back.data[i], i == 5 ? 0.0f : img.data[i]) << i;
  EXPECT_DOUBLE_EQ(back.meta.exposure_s, 1.0 / 250.0);
  EXPECT_DOUBLE_EQ(back.meta.iso, 100);
  EXPECT_DOUBLE_EQ(back.meta.white_level_dn, 65000);
  EXPECT_TRUE(back.meta.linear);
  EXPECT_EQ(back.meta.channel_names, (std::vector<std::string>{"r", "g", "b"}));
  EXPECT_EQ(back.meta.source, p.string());
}

TEST(Tiff16, BlackLevelIsStoredOnDiskAndSubtractedOnRead) {
  const fs::path p = test::temp_dir("tiff_black") / "b.tif";
  Image img = ramp(20, 10, 1, 512);
  for (float& v : img.data) v = std::fmod(v, 60000.0f - 512.0f);
  write_tiff16(p, img);
  // OpenCV (libtiff), an independent reader, sees the raw DN: value + black.
  const cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(m.type(), CV_16UC1);
  EXPECT_EQ(m.at<std::uint16_t>(3, 7), static_cast<std::uint16_t>(img.at(7, 3, 0) + 512));
  const Image back = read_image(p);
  EXPECT_DOUBLE_EQ(back.meta.black_level_dn, 512);
  EXPECT_FLOAT_EQ(back.at(7, 3, 0), img.at(7, 3, 0));
  EXPECT_DOUBLE_EQ(back.meta.saturation_dn(), 65000 - 512);
}

TEST(Tiff16, OpenCvReadsOurFileAsRgb) {
  const fs::path p = test::temp_dir("tiff_cv") / "c.tif";
  const Image img = ramp(31, 17, 3, 0);
  write_tiff16(p, img);
  const cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(m.type(), CV_16UC3);
  const cv::Vec3w bgr = m.at<cv::Vec3w>(9, 11);
  EXPECT_EQ(bgr[2], img.at(11, 9, 0));
  EXPECT_EQ(bgr[0], img.at(11, 9, 2));
}

TEST(Tiff16, MultiStripFilesAgreeWithLibtiff) {
  const fs::path p = test::temp_dir("tiff_strips") / "s.tif";
  const Image img = ramp(3000, 150, 3, 0);  // 18 kB rows: 58 rows per 1 MB strip, 3 strips
  write_tiff16(p, img);
  const cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(m.type(), CV_16UC3);
  ReadOptions o;
  o.row_begin = 50;  // a band across the first strip boundary
  o.row_end = 120;
  const Image band = read_image(p, o);
  for (int y = 50; y < 120; ++y)
    for (int x = 0; x < 3000; x += 97)
      ASSERT_EQ(band.at(x, y - 50, 0), m.at<cv::Vec3w>(y, x)[2]) << x << "," << y;
}

TEST(Tiff16, BandReadGivesTheSameRowsAndRecordsTheOffset) {
  const fs::path p = test::temp_dir("tiff_band") / "d.tif";
  const Image img = ramp(300, 200, 3, 100);
  write_tiff16(p, img);
  ReadOptions o;
  o.row_begin = 77;
  o.row_end = 133;
  const Image band = read_image(p, o);
  ASSERT_EQ(band.height, 56);
  EXPECT_EQ(band.meta.row_offset, 77);
  EXPECT_EQ(band.meta.source_height, 200);
  for (int y = 0; y < band.height; ++y)
    for (int x = 0; x < 300; x += 13) ASSERT_EQ(band.at(x, y, 1), img.at(x, y + 77, 1));
  const ImageHeader h = read_image_header(p);
  EXPECT_EQ(h.width, 300);
  EXPECT_EQ(h.height, 200);
  EXPECT_TRUE(h.band_readable);
  o.row_end = 201;
  EXPECT_NE(message_of([&] { read_image(p, o); }).find("rows"), std::string::npos);
}

TEST(Tiff16, OverridesWinOverTheFile) {
  const fs::path p = test::temp_dir("tiff_override") / "e.tif";
  write_tiff16(p, ramp(8, 8, 1, 0));
  ReadOptions o;
  o.exposure_s = 0.5;
  o.black_level_dn = 10;
  o.white_level_dn = 4095;
  const Image img = read_image(p, o);
  EXPECT_DOUBLE_EQ(img.meta.exposure_s, 0.5);
  EXPECT_DOUBLE_EQ(img.meta.saturation_dn(), 4085);
  EXPECT_FLOAT_EQ(img.at(1, 0, 0), 37 - 10);
}

TEST(Tiff16, TruncatedFileIsAnInputErrorNamingIt) {
  const fs::path p = test::temp_dir("tiff_trunc") / "cut.tif";
  write_tiff16(p, ramp(64, 64, 3, 0));
  fs::resize_file(p, fs::file_size(p) - 1000);
  const std::string m = message_of([&] { read_image(p); });
  EXPECT_NE(m.find("cut.tif"), std::string::npos) << m;
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  EXPECT_NE(message_of([&] { read_image_header(p); }).find("truncated"), std::string::npos);
  fs::resize_file(p, 20);  // even the IFD is gone
  EXPECT_NE(message_of([&] { read_image(p); }).find("cut.tif"), std::string::npos);
}

// A hand-made big-endian ("MM") 16-bit grey TIFF, 3×2, one strip: our reader and OpenCV
// (libtiff) must agree.
TEST(Tiff16, BigEndianFilesAreReadLikeLibtiffReadsThem) {
  const fs::path p = test::temp_dir("tiff_mm") / "mm.tif";
  BigEndianTiff t;
  const unsigned n_entries = 9, pixels_at = 8 + 2 + 12 * n_entries + 4;
  t.put16(n_entries);
  t.short_entry(256, 3);
  t.short_entry(257, 2);
  t.short_entry(258, 16);
  t.short_entry(259, 1);
  t.short_entry(262, 1);
  t.long_entry(273, pixels_at);
  t.short_entry(277, 1);
  t.short_entry(278, 2);
  t.long_entry(279, 12);
  t.put32(0);
  for (unsigned v : {1u, 258u, 4660u, 65535u, 0u, 30000u}) t.put16(v);
  t.write(p);
  const Image img = read_image(p);
  const cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(m.type(), CV_16UC1);
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_EQ(img.at(x, y, 0), m.at<std::uint16_t>(y, x)) << x << "," << y;
  EXPECT_FLOAT_EQ(img.at(1, 0, 0), 258);
  EXPECT_FLOAT_EQ(img.at(0, 1, 0), 65535);
  EXPECT_TRUE(std::isnan(img.meta.exposure_s));  // no tag, no manifest: unknown
}

// A tag whose count claims more bytes than the file holds (an image description of 4 × 10⁹
// characters in a 62-byte file, a fuzzer's find) is refused as truncated before anything is
// allocated for it.
TEST(Tiff16, ATagCountPastTheEndOfTheFileIsTruncationNotAnAllocation) {
  const fs::path p = test::temp_dir("tiff_count") / "count.tif";
  BigEndianTiff t;
  t.put16(4);
  t.long_entry(256, 3);             // width
  t.long_entry(257, 2);             // height
  t.long_entry(258, 16);            // bits per sample
  t.entry(270, 2, 4000000000u, 8);  // image description: 4e9 ASCII characters from offset 8
  t.put32(0);
  t.write(p);
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  const std::string m = message_of([&] { read_image_header(p); });
  getrusage(RUSAGE_SELF, &after);
  EXPECT_NE(m.find("count.tif"), std::string::npos) << m;
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  // The process's peak memory (kB) grew by far less than the 4 GB the count claims.
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 100 * 1024);
}

// RowsPerStrip as a RATIONAL 0/0 (NaN, a fuzzer's find) is refused in words, not cast to an int.
TEST(Tiff16, ANonNumberRowsPerStripIsRefusedByName) {
  const fs::path p = test::temp_dir("tiff_rows") / "rows.tif";
  BigEndianTiff t;
  const unsigned rational_at = 8 + 2 + 12 * 4 + 4;
  t.put16(4);
  t.long_entry(256, 3);             // width
  t.long_entry(257, 2);             // height
  t.long_entry(258, 16);            // bits per sample
  t.entry(278, 5, 1, rational_at);  // rows per strip: RATIONAL
  t.put32(0);
  t.put32(0);  // 0 /
  t.put32(0);  // 0
  t.write(p);
  const std::string m = message_of([&] { read_image_header(p); });
  EXPECT_NE(m.find("rows.tif"), std::string::npos) << m;
  EXPECT_NE(m.find("RowsPerStrip"), std::string::npos) << m;
}

TEST(Tiff16, WritingIsAtomicAndRefusesNaN) {
  const fs::path dir = test::temp_dir("tiff_nan");
  Image img = ramp(8, 8, 1, 0);
  img.data[10] = std::nanf("");
  EXPECT_THROW(write_tiff16(dir / "n.tif", img), InputError);
  EXPECT_TRUE(fs::is_empty(dir));  // nothing half-written left behind
}

TEST(OpenCvFormats, SixteenBitPngAndCompressedTiffAreLinear) {
  const fs::path dir = test::temp_dir("opencv_formats");
  cv::Mat m(10, 12, CV_16UC3);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 12; ++x) m.at<cv::Vec3w>(y, x) = cv::Vec3w(100 * x, 200 * y, 7);  // B, G, R
  ASSERT_TRUE(cv::imwrite((dir / "a.png").string(), m));
  ASSERT_TRUE(cv::imwrite((dir / "a.tif").string(), m, {cv::IMWRITE_TIFF_COMPRESSION, 5}));  // LZW
  for (const char* name : {"a.png", "a.tif"}) {
    const Image img = read_image(dir / name);
    ASSERT_EQ(img.channels, 3) << name;
    EXPECT_TRUE(img.meta.linear);
    EXPECT_DOUBLE_EQ(img.meta.white_level_dn, 65535);
    EXPECT_FLOAT_EQ(img.at(5, 3, 0), 7) << name;    // R
    EXPECT_FLOAT_EQ(img.at(5, 3, 1), 600) << name;  // G
    EXPECT_FLOAT_EQ(img.at(5, 3, 2), 500) << name;  // B
    EXPECT_FALSE(read_image_header(dir / name).band_readable);
  }
  ReadOptions band;
  band.row_begin = 2;
  band.row_end = 4;
  const Image b = read_image(dir / "a.png", band);
  EXPECT_EQ(b.height, 2);
  EXPECT_FLOAT_EQ(b.at(0, 1, 1), 600);  // source row 3
}

TEST(OpenCvFormats, EightBitJpegIsMarkedNonLinear) {
  const fs::path p = test::temp_dir("jpeg") / "a.jpg";
  Image img(16, 8, 3, 128.0f);
  write_image8(p, img);
  const Image back = read_image(p);
  EXPECT_FALSE(back.meta.linear);
  EXPECT_NEAR(back.at(3, 3, 1), 128, 2);
  EXPECT_DOUBLE_EQ(back.meta.white_level_dn, 255);
}

TEST(OpenCvFormats, FloatExrWhenThisOpenCvHasIt) {
  if (!have_exr_reader()) GTEST_SKIP() << "this OpenCV build has no OpenEXR reader";
  const fs::path p = test::temp_dir("exr") / "a.exr";
  cv::Mat m(4, 5, CV_32FC3, cv::Scalar(0.25, 0.5, 1.5e4));
  if (!cv::imwrite(p.string(), m)) GTEST_SKIP() << "this OpenCV build cannot write OpenEXR";
  const Image img = read_image(p);
  EXPECT_TRUE(img.meta.linear);
  EXPECT_FLOAT_EQ(img.at(2, 2, 0), 1.5e4f);
  EXPECT_FLOAT_EQ(img.at(2, 2, 2), 0.25f);
}

TEST(BadImages, MissingEmptyAndGarbageFilesNameTheFile) {
  const fs::path dir = test::temp_dir("bad_images");
  EXPECT_NE(message_of([&] { read_image(dir / "none.tif"); }).find("none.tif"), std::string::npos);
  std::ofstream(dir / "empty.png").close();
  EXPECT_NE(message_of([&] { read_image(dir / "empty.png"); }).find("empty.png"), std::string::npos);
  std::mt19937 rng(3);
  std::string junk(5000, '\0');
  for (char& c : junk) c = static_cast<char>(rng());
  for (const char* name : {"junk.nef", "junk.cr2", "junk.bin", "junk.png", "junk.jpg"}) {
    std::ofstream(dir / name, std::ios::binary) << junk;
    const std::string m = message_of([&] { read_image(dir / name); });
    EXPECT_NE(m.find(name), std::string::npos) << m;
  }
  // A JPEG cut in half.
  write_image8(dir / "half.jpg", Image(64, 64, 3, 90.0f));
  fs::resize_file(dir / "half.jpg", 200);
  EXPECT_NE(message_of([&] { read_image(dir / "half.jpg"); }).find("half.jpg"), std::string::npos);
}

}  // namespace
}  // namespace photogonio::imaging

namespace photogonio::imaging {
namespace {

// Overwrites IFD 0's entry of `tag` of a little-endian TIFF with one LONG `value` (in place).
void patch_tag(const fs::path& p, std::uint16_t tag, std::uint32_t value) {
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
  auto u16 = [&](std::streamoff at) {
    unsigned char b[2];
    f.seekg(at);
    f.read(reinterpret_cast<char*>(b), 2);
    return static_cast<std::uint16_t>(b[0] | b[1] << 8);
  };
  char magic[2];
  f.read(magic, 2);
  ASSERT_EQ(std::string(magic, 2), "II");
  unsigned char off[4];
  f.seekg(4);
  f.read(reinterpret_cast<char*>(off), 4);
  const std::streamoff ifd = off[0] | off[1] << 8 | off[2] << 16 | static_cast<std::streamoff>(off[3]) << 24;
  const int entries = u16(ifd);
  for (int k = 0; k < entries; ++k) {
    const std::streamoff e = ifd + 2 + 12 * k;
    if (u16(e) != tag) continue;
    const unsigned char bytes[10] = {4,
                                     0,
                                     1,
                                     0,
                                     0,
                                     0,
                                     static_cast<unsigned char>(value),
                                     static_cast<unsigned char>(value >> 8),
                                     static_cast<unsigned char>(value >> 16),
                                     static_cast<unsigned char>(value >> 24)};
    f.seekp(e + 2);
    f.write(reinterpret_cast<const char*>(bytes), 10);
    return;
  }
  FAIL() << "no tag " << tag;
}

Image grey(int w, int h, float largest) {
  Image img(w, h, 1);
  for (std::size_t i = 0; i < img.data.size(); ++i)
    img.data[i] = std::round(largest * static_cast<float>(i) / static_cast<float>(img.data.size() - 1));
  img.meta.exposure_s = 0.01;
  img.meta.channel_names = {"y"};
  return img;
}

TEST(TiffTags, TwelveBitsInSixteenBitSamplesAreReadWithTheirOwnWhiteLevel) {
  const fs::path p = test::temp_dir("tiff12") / "a.tif";
  const Image img = grey(16, 8, 4095.0f);
  write_tiff16(p, img);
  patch_tag(p, 258, 12);  // BitsPerSample
  const Image back = read_image(p);
  ASSERT_EQ(back.data.size(), img.data.size());
  for (std::size_t i = 0; i < img.data.size(); ++i) ASSERT_EQ(back.data[i], img.data[i]) << i;
}

TEST(TiffTags, ACodeAboveWhatBitsPerSampleAllowsIsAnInputError) {
  const fs::path p = test::temp_dir("tiff12bad") / "a.tif";
  Image img = grey(16, 8, 4000.0f);
  img.at(3, 5, 0) = 40000.0f;  // one 16-bit code
  write_tiff16(p, img);
  patch_tag(p, 258, 12);  // labelled 12-bit
  const std::string msg = message_of([&] { (void)read_image(p); });
  EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("BitsPerSample"), std::string::npos) << msg;
  EXPECT_NE(msg.find("4095"), std::string::npos) << msg;
  EXPECT_NE(msg.find("row 5 holds the code 40000"), std::string::npos) << msg;
}

TEST(TiffTags, DimensionsBeyondAnIntAreAnInputErrorNotACast) {
  const fs::path dir = test::temp_dir("tiffdim");
  for (const std::uint16_t tag : {std::uint16_t{256}, std::uint16_t{257}}) {
    const fs::path p = dir / ("t" + std::to_string(tag) + ".tif");
    write_tiff16(p, grey(16, 8, 100.0f));
    patch_tag(p, tag, 4000000000u);
    const std::string msg = message_of([&] { (void)read_image_header(p); });
    EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(tag == 256 ? "ImageWidth" : "ImageLength"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace photogonio::imaging
