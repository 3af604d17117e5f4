#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "imaging/synthetic_bracket.h"
#include "photogonio/core/error.h"
#include "photogonio/imaging/hdr.h"
#include "photogonio/imaging/image_io.h"
#include "support/test_support.h"

namespace photogonio::imaging {
namespace {

using bracket_fixture::BracketSpec;

std::vector<BracketFrame> frames_of(const std::vector<Image>& images) {
  std::vector<BracketFrame> f;
  for (const auto& im : images) f.push_back({&im, nullptr});
  return f;
}

HdrOptions options_for(const BracketSpec& s) {
  HdrOptions o;
  o.noise.gain_e_per_dn = s.gain_e_per_dn;
  o.noise.read_noise_dn = s.read_noise_dn;
  return o;
}

bool is_hot(const BracketSpec& s, int x) { return x >= s.hot_begin && x < s.hot_end; }

TEST(HdrLinear, NoiseFreeBracketGivesTheRadianceExactly) {
  BracketSpec s;
  s.noise = false;
  s.quantise = false;
  const auto bracket = bracket_fixture::make_bracket(s);
  const HdrResult r = merge_linear(frames_of(bracket), options_for(s));
  double worst = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < 3; ++c) {
        if (is_hot(s, x)) continue;
        const double truth = bracket_fixture::true_radiance(s, x, y, c);
        worst = std::max(worst, std::abs(r.radiance.at(x, y, c) - truth) / truth);
      }
  EXPECT_LT(worst, 1e-5);
}

TEST(HdrLinear, SaturatedInEveryExposureIsFlaggedNotMerged) {
  BracketSpec s;
  const auto bracket = bracket_fixture::make_bracket(s);
  const HdrResult r = merge_linear(frames_of(bracket), options_for(s));
  const std::size_t expected = std::size_t(s.hot_end - s.hot_begin) * s.height * 3;
  EXPECT_EQ(r.saturated_count, expected);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = r.radiance.index(x, y, c);
        EXPECT_EQ((r.flags[i] & kHdrSaturated) != 0, is_hot(s, x)) << x;
        if (is_hot(s, x)) {
          EXPECT_TRUE(std::isinf(r.variance.data[i]));
          // A lower bound: the shortest exposure's saturation level over its time.
          EXPECT_NEAR(r.radiance.data[i], 0.98 * (s.white_dn - s.black_dn) / 0.001, 1.0);
          EXPECT_LT(r.radiance.data[i], s.hot_dn_per_s);
        }
      }
}

TEST(HdrLinear, MatchesGroundTruthWithinItsOwnVarianceAndBeatsEqualWeights) {
  BracketSpec s;
  const auto bracket = bracket_fixture::make_bracket(s);
  const HdrOptions o = options_for(s);
  const HdrResult r = merge_linear(frames_of(bracket), o);
  // Second estimator: equal weights over the same usable exposures.
  double z2 = 0, z_sum = 0, rel2_opt = 0, rel2_equal = 0;
  long n = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < 3; ++c) {
        if (is_hot(s, x)) continue;
        const std::size_t i = r.radiance.index(x, y, c);
        const double truth = bracket_fixture::true_radiance(s, x, y, c);
        const double z = (r.radiance.data[i] - truth) / std::sqrt(r.variance.data[i]);
        z2 += z * z;
        z_sum += z;
        double eq = 0;
        int m = 0;
        for (const Image& im : bracket) {
          const double v = im.data[i];
          if (v >= 0.98 * (s.white_dn - s.black_dn) || v < o.underexposed_dn) continue;
          eq += v / im.meta.exposure_s;
          ++m;
        }
        ASSERT_GT(m, 0);
        eq /= m;
        rel2_opt += std::pow((r.radiance.data[i] - truth) / truth, 2);
        rel2_equal += std::pow((eq - truth) / truth, 2);
        ++n;
      }
  const double z_rms = std::sqrt(z2 / n);
  const double rel_rms_opt = std::sqrt(rel2_opt / n), rel_rms_equal = std::sqrt(rel2_equal / n);
  // The stated variance describes the actual error: the normalised residuals have unit RMS
  // (n ≈ 36000: the RMS of N(0,1) samples is 1 ± 0.004) and no bias.
  EXPECT_NEAR(z_rms, 1.0, 0.05);
  EXPECT_NEAR(z_sum / n, 0.0, 0.03);
  EXPECT_LT(rel_rms_opt, rel_rms_equal);
  EXPECT_EQ(r.underexposed_count, 0u);  // the longest exposure lifts every diffuse pixel above 16 DN
}

TEST(HdrLinear, DarkFrameIsSubtractedAfterSaturationIsJudged) {
  BracketSpec s;
  s.noise = false;
  s.quantise = false;
  auto bracket = bracket_fixture::make_bracket(s);
  std::vector<Image> darks;
  for (auto& im : bracket) {
    Image d(im.width, im.height, 3, 0.0f);
    d.meta = im.meta;
    for (int x = 0; x < im.width; ++x)
      for (int y = 0; y < im.height; ++y)
        for (int c = 0; c < 3; ++c) d.at(x, y, c) = static_cast<float>(5.0 + 1000.0 * im.meta.exposure_s);
    darks.push_back(d);
  }
  for (std::size_t k = 0; k < bracket.size(); ++k)
    for (std::size_t i = 0; i < bracket[k].data.size(); ++i)
      if (bracket[k].data[i] < bracket[k].meta.saturation_dn()) bracket[k].data[i] += darks[k].data[i];
  std::vector<BracketFrame> frames;
  for (std::size_t k = 0; k < bracket.size(); ++k) frames.push_back({&bracket[k], &darks[k]});
  const HdrResult r = merge_linear(frames, options_for(s));
  for (int x = 0; x < s.width; x += 7) {
    if (is_hot(s, x)) continue;
    const double truth = bracket_fixture::true_radiance(s, x, 3, 1);
    EXPECT_NEAR(r.radiance.at(x, 3, 1), truth, 2e-3 * truth) << x;
  }
}

// Dark current (shot noise and all) in the images, and dark frames that are themselves noisy
// (mean of two): after subtraction the stated variance must still describe the error.
TEST(HdrLinear, NoisyDarkFramesAreCountedInTheVariance) {
  BracketSpec s;
  s.hot_begin = s.hot_end = 0;
  auto bracket = bracket_fixture::make_bracket(s);
  const double dark_rate_dn_per_s = 2000;  // 128 DN in the longest exposure: more than the signal
  std::mt19937_64 rng(99);
  std::normal_distribution<double> read(0.0, s.read_noise_dn);
  auto dark_dn = [&](double t) {
    return double(std::poisson_distribution<long long>(dark_rate_dn_per_s * t * s.gain_e_per_dn)(rng)) /
           s.gain_e_per_dn;
  };
  std::vector<Image> darks;
  for (auto& im : bracket) {
    const double t = im.meta.exposure_s;
    for (float& v : im.data)
      if (v < im.meta.saturation_dn()) v = static_cast<float>(v + dark_dn(t));
    Image d(im.width, im.height, 3);
    d.meta = im.meta;
    for (float& v : d.data) v = static_cast<float>(0.5 * (dark_dn(t) + read(rng) + dark_dn(t) + read(rng)));
    darks.push_back(d);
  }
  std::vector<BracketFrame> frames;
  for (std::size_t k = 0; k < bracket.size(); ++k) frames.push_back({&bracket[k], &darks[k], 2});
  const HdrResult r = merge_linear(frames, options_for(s));
  double z2 = 0;
  long n = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double truth = bracket_fixture::true_radiance(s, x, y, c);
        const double z = (r.radiance.at(x, y, c) - truth) / std::sqrt(r.variance.at(x, y, c));
        z2 += z * z;
        ++n;
      }
  EXPECT_NEAR(std::sqrt(z2 / n), 1.0, 0.05);
}

TEST(HdrLinear, MissingExposureOrWhiteLevelIsAnInputErrorNamingTheFile) {
  BracketSpec s;
  s.width = 16;
  s.height = 4;
  auto bracket = bracket_fixture::make_bracket(s);
  bracket[2].meta.exposure_s = std::numeric_limits<double>::quiet_NaN();
  try {
    merge_linear(frames_of(bracket), options_for(s));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("synthetic-2.tif"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("exposure_s"), std::string::npos) << e.what();
  }
  bracket[2].meta.exposure_s = 0.016;
  bracket[1].meta.white_level_dn = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(merge_linear(frames_of(bracket), options_for(s)), InputError);
}

TEST(HdrLinear, MismatchedSizesNameBothImages) {
  BracketSpec s;
  s.width = 16;
  s.height = 4;
  auto bracket = bracket_fixture::make_bracket(s);
  bracket[3] = Image(17, 4, 3);
  bracket[3].meta = bracket[0].meta;
  bracket[3].meta.source = "odd-one.tif";
  try {
    merge_linear(frames_of(bracket), options_for(s));
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("odd-one.tif"), std::string::npos) << m;
    EXPECT_NE(m.find("synthetic-0.tif"), std::string::npos) << m;
  }
}

class HdrFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = photogonio::test::temp_dir("hdr_files");
    spec_.width = 200;
    spec_.height = 40;
    spec_.hot_begin = spec_.hot_end = 0;
    bracket_ = bracket_fixture::make_bracket(spec_);
    for (std::size_t k = 0; k < bracket_.size(); ++k) {
      files_.push_back(
          {dir_ / ("e" + std::to_string(k) + ".tif"), std::numeric_limits<double>::quiet_NaN(), {}, {}, 0, {}});
      write_tiff16(files_.back().path, bracket_[k]);
    }
  }
  std::filesystem::path dir_;
  BracketSpec spec_;
  std::vector<Image> bracket_;
  std::vector<BracketFile> files_;
};

TEST_F(HdrFiles, StreamingFromFilesEqualsMergingInMemory) {
  const HdrOptions o = options_for(spec_);
  const HdrResult mem = merge_linear(frames_of(bracket_), o);
  // Band of rows 5..37 in chunks of 8 rows: exposures taken from the files' tags.
  ReadOptions band;
  band.row_begin = 5;
  band.row_end = 37;
  const HdrResult streamed = merge_linear_files(files_, o, band, 8);
  ASSERT_EQ(streamed.radiance.height, 32);
  EXPECT_EQ(streamed.radiance.meta.row_offset, 5);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < spec_.width; ++x)
      for (int c = 0; c < 3; ++c) {
        ASSERT_FLOAT_EQ(streamed.radiance.at(x, y, c), mem.radiance.at(x, y + 5, c)) << x << "," << y;
        ASSERT_FLOAT_EQ(streamed.variance.at(x, y, c), mem.variance.at(x, y + 5, c));
      }
}

TEST_F(HdrFiles, MismatchedSizesInABracketNameBothFiles) {
  Image small(100, 40, 3, 10.0f);
  small.meta = bracket_[0].meta;
  write_tiff16(files_[2].path, small);
  try {
    merge_linear_files(files_, options_for(spec_));
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("e2.tif"), std::string::npos) << m;
    EXPECT_NE(m.find("e0.tif"), std::string::npos) << m;
    EXPECT_NE(m.find("100x40x3"), std::string::npos) << m;
  }
}

TEST_F(HdrFiles, MissingDarkFrameIsAnInputErrorNamingIt) {
  files_[1].dark = {dir_ / "lens-cap.tif"};
  try {
    merge_linear_files(files_, options_for(spec_));
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("lens-cap.tif"), std::string::npos) << m;
    EXPECT_NE(m.find("dark"), std::string::npos) << m;
  }
}

TEST_F(HdrFiles, TruncatedImageInABracketNamesTheFile) {
  std::filesystem::resize_file(files_[3].path, std::filesystem::file_size(files_[3].path) / 2);
  try {
    merge_linear_files(files_, options_for(spec_));
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("e3.tif"), std::string::npos) << m;
    EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  }
}

// The same stack as a camera's JPEGs would hold it: 8 bits after a 1/2.2 tone curve.
std::vector<Image> to_8bit_nonlinear(const std::vector<Image>& linear) {
  std::vector<Image> out;
  for (const Image& im : linear) {
    Image o(im.width, im.height, im.channels);
    o.meta = im.meta;
    o.meta.linear = false;
    const double sat = im.meta.saturation_dn();
    for (std::size_t i = 0; i < im.data.size(); ++i)
      o.data[i] =
          static_cast<float>(std::round(255.0 * std::pow(std::clamp(im.data[i] / sat, 0.0, 1.0), 1 / 2.2)));
    out.push_back(o);
  }
  return out;
}

struct Accuracy {
  double linear_all, debevec_all, linear_highlight, debevec_highlight;
};

// Relative RMS errors against the ground truth, over all pixels and over the highlight alone
// (truth above ten times the diffuse base), for both merges of the same stack.
Accuracy compare_merges(const BracketSpec& s) {
  const auto bracket = bracket_fixture::make_bracket(s);
  const auto ldr = to_8bit_nonlinear(bracket);
  std::vector<const Image*> ptrs;
  for (const auto& im : ldr) ptrs.push_back(&im);
  const DebevecResult d = merge_debevec(ptrs);
  EXPECT_EQ(d.response.size(), 256u * 3);
  // The recovered response rises with the pixel value (the tone curve is monotonic).
  for (int c = 0; c < 3; ++c) EXPECT_LT(d.response[20 * 3 + c], d.response[200 * 3 + c]);
  const HdrResult lin = merge_linear(frames_of(bracket), options_for(s));
  double e[4] = {0, 0, 0, 0};
  long n_all = 0, n_hi = 0;
  for (int c = 0; c < 3; ++c) {
    // Debevec's radiance has an arbitrary scale per channel: fix it by least squares in log.
    double log_ratio = 0;
    int m = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        log_ratio += std::log(bracket_fixture::true_radiance(s, x, y, c) / d.radiance.at(x, y, c));
        ++m;
      }
    const double scale = std::exp(log_ratio / m);
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const double truth = bracket_fixture::true_radiance(s, x, y, c);
        const double rl = std::pow((lin.radiance.at(x, y, c) - truth) / truth, 2);
        const double rd = std::pow((scale * d.radiance.at(x, y, c) - truth) / truth, 2);
        e[0] += rl;
        e[1] += rd;
        ++n_all;
        if (truth > 10 * s.diffuse_dn_per_s[c]) {
          e[2] += rl;
          e[3] += rd;
          ++n_hi;
        }
      }
  }
  return {std::sqrt(e[0] / n_all), std::sqrt(e[1] / n_all), std::sqrt(e[2] / n_hi), std::sqrt(e[3] / n_hi)};
}

TEST(HdrDebevec, RecoversTheRadianceUpToScaleButLessAccuratelyThanTheLinearMerge) {
  BracketSpec s;
  s.hot_begin = s.hot_end = 0;  // Debevec has no notion of "saturated everywhere"
  const Accuracy noisy = compare_merges(s);
  s.noise = false;
  s.quantise = false;
  const Accuracy clean = compare_merges(s);
  EXPECT_LT(noisy.debevec_all, 0.5);  // Debevec does recover the field (a wrong response is far off)
  EXPECT_LT(noisy.linear_all, noisy.debevec_all);
  EXPECT_LT(noisy.linear_highlight, noisy.debevec_highlight);
  EXPECT_LT(clean.linear_all, 1e-5);  // exact, while 8 bits and a recovered response are not
  EXPECT_GT(clean.debevec_all, 1e-3);
}

}  // namespace
}  // namespace photogonio::imaging
