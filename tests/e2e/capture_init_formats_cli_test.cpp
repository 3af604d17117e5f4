// `photogonio capture init` on files that cannot be read band by band (float EXR, deflate TIFF,
// written from a simulated capture): every file is decoded once (the band search's whole
// pictures feed the strips' reads); and a 16-bit TIFF tagged sRGB (EXIF ColorSpace = 1) is
// refused as non-linear by capture init and by extract, naming the file, with exit code 2 and
// nothing written.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/test_support.h"

namespace photogonio::test {
namespace {

namespace fs = std::filesystem;

// photogonio simulate's default sensor: black level 512 DN.
constexpr double kBlackDn = 512.0;

// Three lights, three exposures, three dark frames; 24 rows about the optical centre.
fs::path simulate_capture(const std::string& tag) {
  const fs::path dir = temp_dir(tag);
  const auto r = run_cli(
      "simulate --material gold --rows 24 --lights 0,-20,-40 --exposures 0.01,0.04,0.16 --seed 3 --quiet "
      "--out " +
      q(dir / "cap"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir;
}

// "dark_0.04s" / "L-20_0.04s": the exposure between the last '_' and the final 's'.
std::string exposure_of(const std::string& stem) {
  return stem.substr(stem.rfind('_') + 1, stem.size() - stem.rfind('_') - 2);
}

// Every TIFF of the capture converted by `convert` and written as `ext` into `out`, with the
// grouping CSV file,light_id,exposure_s (the converted files record no exposure time). Returns
// the number of files.
int convert_capture(const fs::path& cap, const fs::path& out, const std::string& ext,
                    const std::function<cv::Mat(const cv::Mat&)>& convert, const std::vector<int>& params) {
  fs::create_directories(out);
  std::string csv = "file,light_id,exposure_s\n";
  int n = 0;
  for (const auto& e : fs::directory_iterator(cap)) {
    if (e.path().extension() != ".tif") continue;
    const std::string stem = e.path().stem().string();
    const cv::Mat m = cv::imread(e.path().string(), cv::IMREAD_UNCHANGED);
    EXPECT_FALSE(m.empty()) << e.path();
    const fs::path file = out / (stem + ext);
    EXPECT_TRUE(cv::imwrite(file.string(), convert(m), params)) << file;
    const bool dark = stem.rfind("dark", 0) == 0;
    csv += file.filename().string() + "," + (dark ? "dark" : stem.substr(0, stem.find('_'))) + "," +
           exposure_of(stem) + "\n";
    ++n;
  }
  write_text(out / "lights.csv", csv);
  return n;
}

TEST(CaptureInitFormats, EveryFileThatCannotBeReadByBandIsDecodedOnce) {
  const fs::path dir = simulate_capture("capinit_decode_once");
  const fs::path cap = dir / "cap";
  auto r = run_cli("capture init " + q(cap) + " --setup " + q(cap / "setup.toml") +
                   " --reference-factor 0.9 --out " + q(dir / "tif.toml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ours = nlohmann::json::parse(r.out);
  EXPECT_EQ(ours["decodes"], 0);  // photogonio's TIFFs are read band by band

  const auto to_float = [](const cv::Mat& m) {
    cv::Mat f;
    m.convertTo(f, CV_32F, 1.0, -kBlackDn);
    return f;
  };
  const auto same = [](const cv::Mat& m) { return m; };
  struct Case {
    std::string name, ext;
    std::function<cv::Mat(const cv::Mat&)> convert;
    std::vector<int> params;
  };
  const std::vector<Case> cases{{"exr", ".exr", to_float, {}},
                                {"deflate", ".tiff", same, {cv::IMWRITE_TIFF_COMPRESSION, 8}}};
  for (const Case& c : cases) {
    const fs::path out = dir / c.name;
    int files = 0;
    try {
      files = convert_capture(cap, out, c.ext, c.convert, c.params);
    } catch (const cv::Exception& e) {
      GTEST_SKIP() << "this OpenCV writes no " << c.ext << ": " << e.what();
    }
    ASSERT_EQ(files, 12);  // 9 images, 3 dark frames
    r = run_cli("capture init " + q(out) + " --setup " + q(cap / "setup.toml") + " --lights-from " +
                q(out / "lights.csv") + " --reference-factor 0.9 --out " + q(dir / (c.name + ".toml")) +
                " --json");
    ASSERT_EQ(r.exit_code, 0) << c.name << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["decodes"], files) << c.name;
    // The strips found lie in the simulator's sample rows (above its boundary row 12) and
    // reference rows (below it).
    EXPECT_LE(j["sample_rows"][1].get<int>(), 12) << c.name;
    EXPECT_GE(j["reference_rows"][0].get<int>(), 12) << c.name;
    if (c.name == "exr") {  // the same samples as ours, black-subtracted: the same strips
      EXPECT_EQ(j["sample_rows"], ours["sample_rows"]);
      EXPECT_EQ(j["reference_rows"], ours["reference_rows"]);
    }
  }
}

// A 16-bit RGB TIFF written tag by tag (little-endian, one strip) whose Exif IFD holds the
// exposure time and ColorSpace = 1, sRGB (TIFF 6.0 baseline tags; Exif tags 33434, 34665, 40961).
void write_srgb_tiff16(const fs::path& path, int width, int height, double exposure_s, std::uint16_t value) {
  std::string b;
  const auto u16 = [&](std::uint32_t v) {
    b.push_back(static_cast<char>(v & 0xFF));
    b.push_back(static_cast<char>((v >> 8) & 0xFF));
  };
  const auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  };
  const auto entry = [&](std::uint32_t tag, std::uint32_t type, std::uint32_t count, std::uint32_t value) {
    u16(tag), u16(type), u32(count), u32(value);
  };
  constexpr std::uint32_t kShort = 3, kLong = 4, kRational = 5;
  const std::uint32_t n0 = 11, n1 = 2;
  const std::uint32_t ifd0 = 8, exif = ifd0 + 2 + 12 * n0 + 4, bits = exif + 2 + 12 * n1 + 4;
  const std::uint32_t rational = bits + 6, data = rational + 8;
  const std::uint32_t bytes = static_cast<std::uint32_t>(width) * static_cast<std::uint32_t>(height) * 6;
  b += "II";
  u16(42);
  u32(ifd0);
  u16(n0);
  entry(256, kLong, 1, static_cast<std::uint32_t>(width));
  entry(257, kLong, 1, static_cast<std::uint32_t>(height));
  entry(258, kShort, 3, bits);
  entry(259, kShort, 1, 1);  // no compression
  entry(262, kShort, 1, 2);  // RGB
  entry(273, kLong, 1, data);
  entry(277, kShort, 1, 3);
  entry(278, kLong, 1, static_cast<std::uint32_t>(height));
  entry(279, kLong, 1, bytes);
  entry(284, kShort, 1, 1);  // chunky
  entry(34665, kLong, 1, exif);
  u32(0);
  u16(n1);
  entry(33434, kRational, 1, rational);
  entry(40961, kShort, 1, 1);  // ColorSpace: sRGB
  u32(0);
  u16(16), u16(16), u16(16);
  u32(static_cast<std::uint32_t>(std::lround(exposure_s * 1e6)));
  u32(1000000);
  for (std::uint32_t i = 0; i < bytes / 2; ++i) u16(value);
  std::ofstream(path, std::ios::binary) << b;
}

std::vector<fs::path> listing(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(CaptureInitFormats, ASixteenBitTiffTaggedSrgbIsRefusedAsNonLinear) {
  const fs::path dir = simulate_capture("capinit_srgb");
  const fs::path cap = dir / "cap";
  // One image of the capture replaced by a 16-bit TIFF of the same size and exposure whose
  // Exif says sRGB.
  write_srgb_tiff16(cap / "L-20_0.04s.tif", 3872, 24, 0.04, 20000);
  const auto before = listing(dir);
  auto r =
      run_cli("capture init " + q(cap) + " --setup " + q(cap / "setup.toml") + " --out " + q(dir / "m.toml"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::string part :
       {"L-20_0.04s.tif", "non-linear 16-bit TIFF", "EXIF ColorSpace sRGB", "response curve"})
    EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' not in: " << r.err;
  EXPECT_EQ(listing(dir), before) << "capture init wrote something";

  r = run_cli("extract " + q(cap / "manifest.toml") + " --out " + q(dir / "s.csv") + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::string part : {"L-20_0.04s.tif", "lights[L-20].images[1].file", "non-linear 16-bit TIFF",
                                 "EXIF ColorSpace sRGB", "response = \"crf.csv\""})
    EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' not in: " << r.err;
  EXPECT_EQ(listing(dir), before) << "extract wrote something";
}

}  // namespace
}  // namespace photogonio::test
