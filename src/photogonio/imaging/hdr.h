#pragma once
// High-dynamic-range merging of an exposure bracket.
//
// Linear data (raw, linear TIFF): a weighted mean of value/exposure over the bracket.
// Samples at or above saturation and near-black samples are left out; the weights are the
// inverse variances of each exposure's estimate under a sensor noise model (photon shot noise
// with gain g e-/DN, read noise σ_r DN): for exposure t_k and radiance X (DN/s),
//   Var(v_k / t_k) = (X t_k / g + σ_r² + Var(d_k)) / t_k²,     w_k = 1 / Var(v_k / t_k)
// (the minimum-variance weighting of [Granados2010, Eq 8–10], without their fixed-pattern
// term). X in the weights
// comes from a first, weight-free pass X0 = Σ v_k / Σ t_k over the usable exposures (the
// maximum-likelihood estimate for pure shot noise), so the weights do not correlate with the
// noise of the sample they weight; Var(d_k) is the noise of a subtracted dark frame (see
// BracketFrame). The per-pixel variance out is 1 / Σ w_k.
//
// Non-linear data (JPEG, processed TIFF): response recovery and merge [Debevec1997] through OpenCV
// photo (cv::createCalibrateDebevec, cv::createMergeDebevec), as [Sole2019] did for its Gold
// and Blue-Green samples. Its radiance has an arbitrary scale per channel.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "photogonio/imaging/image.h"
#include "photogonio/imaging/image_io.h"

namespace photogonio::imaging {

// Sensor noise in DN (after black subtraction).
struct NoiseModel {
  double gain_e_per_dn = 1.0;  // electrons per DN (conversion gain)
  double read_noise_dn = 2.0;  // standard deviation of the read noise, DN
  // Variance (DN²) of one sample whose expected value is `signal_dn`.
  double variance_dn2(double signal_dn) const {
    return (signal_dn > 0.0 ? signal_dn / gain_e_per_dn : 0.0) + read_noise_dn * read_noise_dn;
  }
};

// Per-sample flags of a merged image (one byte per sample, Image::data layout).
enum HdrFlag : std::uint8_t {
  kHdrSaturated = 1u << 0,     // saturated in every exposure: value is only a lower bound
  kHdrUnderexposed = 1u << 1,  // near black in every exposure: value from all of them, noisy
};

struct HdrOptions {
  NoiseModel noise;
  // Saturated at or above saturation_fraction × saturation threshold; the threshold is
  // saturation_dn if given, else each frame's meta.saturation_dn() (InputError if unknown).
  double saturation_fraction = 0.98;
  double saturation_dn = std::numeric_limits<double>::quiet_NaN();
  // Near black: below this many DN (black-subtracted, before dark subtraction) the sample is
  // left out unless every exposure is this dark.
  double underexposed_dn = 16.0;
};

struct HdrResult {
  Image radiance;                      // DN per second; saturated-everywhere samples: saturation / shortest t
  Image variance;                      // (DN/s)²: 1/Σw; +inf where kHdrSaturated
  std::vector<std::uint8_t> flags;     // HdrFlag bits per sample
  std::vector<std::uint8_t> used;      // how many exposures each sample's value came from
  std::size_t saturated_count = 0;     // samples flagged kHdrSaturated
  std::size_t underexposed_count = 0;  // samples flagged kHdrUnderexposed
};

// One exposure of a bracket: the image (black-subtracted DN, meta.exposure_s set) and an
// optional dark frame of the same shape and exposure (subtracted here, after saturation has
// been judged on the raw values). The dark frame's own noise adds to the sample's variance:
// variance_dn2(max(d, 0)) / dark_frame_count for a dark value d that is the mean of
// dark_frame_count frames.
struct BracketFrame {
  const Image* image = nullptr;
  const Image* dark = nullptr;
  int dark_frame_count = 1;
};

// Merges frames of the same shape and row band (InputError naming both files when they
// differ, or naming the file whose exposure is missing/non-positive). Parallel over rows (TBB).
HdrResult merge_linear(const std::vector<BracketFrame>& frames, const HdrOptions& options = {});

// The same from files, streamed in bands of `chunk_rows` rows so that only the output and
// one band of each exposure are in memory. exposure_s NaN: taken from the file's metadata.
//
// A dark frame brighter than its image on average (over the rows read) is an InputError: the
// two were swapped or the dark frame is not of this camera. "Brighter" means by more than
// three standard errors of the mean of image − dark, so an image that holds only the dark
// signal (no light reached those rows) passes. The error names where the image was listed
// (origin_*: e.g. the manifest, its line and field), or the dark file when origin_file is empty.
struct BracketFile {
  std::filesystem::path path;
  double exposure_s = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::filesystem::path> dark;  // averaged; empty = no dark frame
  std::string origin_file;
  long origin_line = 0;
  std::string origin_field;
  // The white level in file codes; NaN: the file's, or, when it states none (a plain 16-bit
  // TIFF), the pile-up at the top of its histogram (white_level.h), else its full scale.
  double white_level_dn = std::numeric_limits<double>::quiet_NaN();
};
HdrResult merge_linear_files(const std::vector<BracketFile>& files, const HdrOptions& options = {},
                             const ReadOptions& read = {}, int chunk_rows = 256);

// Debevec–Malik for non-linear 8-bit images (values 0..255, 1 or 3 channels, meta.exposure_s
// set). Returns radiance in the response curve's arbitrary units and the recovered response
// (256 rows × channels: radiance of each pixel value, response[v*channels + c]).
struct DebevecOptions {
  int samples = 70;      // pixels sampled for response recovery (OpenCV default)
  float lambda = 10.0f;  // smoothness (OpenCV default)
  bool random = false;   // random vs grid sample positions
};
struct DebevecResult {
  Image radiance;
  std::vector<float> response;
};
DebevecResult merge_debevec(const std::vector<const Image*>& images, const DebevecOptions& options = {});

}  // namespace photogonio::imaging
