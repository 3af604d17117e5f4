// Linear HDR merge (hdr.h): inverse-variance weighted mean of value/exposure.
#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "photogonio/core/error.h"
#include "photogonio/imaging/dark.h"
#include "photogonio/imaging/hdr.h"
#include "photogonio/imaging/large_buffer.h"
#include "photogonio/imaging/response_curve.h"
#include "photogonio/imaging/white_level.h"

namespace photogonio::imaging {

namespace {

constexpr int kMaxFrames = 32;

std::string size_text(int w, int h, int c) {
  return std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(c);
}

struct Bracket {
  std::vector<double> t, sat;
  int shortest = 0;
};

// Checks shapes, exposures and saturation levels; returns exposure times and thresholds.
Bracket validate(const std::vector<BracketFrame>& frames, const HdrOptions& options) {
  if (frames.empty()) throw InputError("", 0, "images", "an exposure bracket needs at least one image");
  if (frames.size() > kMaxFrames) throw InputError("", 0, "images", "more than 32 exposures in a bracket");
  const int n_frames = static_cast<int>(frames.size());
  const Image& first = *frames[0].image;
  Bracket b;
  std::vector<double>& t = b.t;
  std::vector<double>& sat = b.sat;
  t.resize(n_frames);
  sat.resize(n_frames);
  for (int k = 0; k < n_frames; ++k) {
    const Image& im = *frames[k].image;
    if (!im.same_shape(first) || im.meta.row_offset != first.meta.row_offset)
      throw InputError(im.meta.source, 0, "",
                       "is " + size_text(im.width, im.height, im.channels) + " but '" + first.meta.source +
                           "' is " + size_text(first.width, first.height, first.channels) +
                           ": every exposure of a bracket must have the same size");
    if (frames[k].dark) {
      const Image& d = *frames[k].dark;
      if (!d.same_shape(im) || d.meta.row_offset != im.meta.row_offset)
        throw InputError(d.meta.source, 0, "dark",
                         "is " + size_text(d.width, d.height, d.channels) + " but its image '" +
                             im.meta.source + "' is " + size_text(im.width, im.height, im.channels));
    }
    t[k] = im.meta.exposure_s;
    if (!std::isfinite(t[k]) || t[k] <= 0)
      throw InputError(im.meta.source, 0, "exposure_s", "the exposure time is missing or not positive");
    const double s = std::isfinite(options.saturation_dn) ? options.saturation_dn : im.meta.saturation_dn();
    if (!std::isfinite(s) || s <= 0)
      throw InputError(im.meta.source, 0, "sensor.saturation_dn",
                       "the saturation (white) level is unknown (the file records none, as float images "
                       "do): state it in the manifest as [sensor] saturation_dn (DN at which the sensor "
                       "clips, after the black level)");
    sat[k] = options.saturation_fraction * s;
  }
  b.shortest = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
  return b;
}

// An empty result of the given shape, its metadata taken from the first frame.
HdrResult allocate_result(const Image& first, int height, int n_frames) {
  HdrResult r;
  r.radiance = Image(first.width, height, first.channels);
  r.variance = Image(first.width, height, first.channels);
  r.radiance.meta.source = first.meta.source + " (HDR merge of " + std::to_string(n_frames) + " exposures)";
  r.radiance.meta.exposure_s = 1.0;
  r.radiance.meta.channel_names = first.meta.channel_names;
  r.radiance.meta.row_offset = first.meta.row_offset;
  r.radiance.meta.source_height = first.meta.source_height;
  r.radiance.meta.linear = true;
  r.radiance.meta.white_level_dn = std::numeric_limits<double>::quiet_NaN();
  r.variance.meta = r.radiance.meta;
  detail::assign_large<std::uint8_t>(r.flags, r.radiance.data.size(), 0);
  detail::assign_large<std::uint8_t>(r.used, r.radiance.data.size(), 0);
  return r;
}

// Merges the frames' rows into r's rows out_row0.. (frames validated by `validate`).
void merge_rows(const std::vector<BracketFrame>& frames, const Bracket& b, const HdrOptions& options,
                HdrResult& r, int out_row0) {
  const Image& first = *frames[0].image;
  const int n_frames = static_cast<int>(frames.size());
  const std::vector<double>& t = b.t;
  const std::vector<double>& sat = b.sat;
  const int shortest = b.shortest;
  const double floor = options.underexposed_dn;
  // Var(v) = max(X t, 0)/g + σ_r²  (NoiseModel::variance_dn2, inlined with constants hoisted).
  const double inv_gain = 1.0 / options.noise.gain_e_per_dn;
  const double read_var = options.noise.read_noise_dn * options.noise.read_noise_dn;
  std::vector<double> inv_t(t.size()), t2(t.size()), inv_dark_count(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    inv_dark_count[k] = 1.0 / std::max(1, frames[k].dark_frame_count);
    inv_t[k] = 1.0 / t[k];
    t2[k] = t[k] * t[k];
  }
  const std::size_t row_samples = std::size_t(first.width) * first.channels;

  tbb::parallel_for(tbb::blocked_range<int>(0, first.height, 16), [&](const tbb::blocked_range<int>& rows) {
    const float* img[kMaxFrames];
    const float* drk[kMaxFrames];
    double dark_var[kMaxFrames], dark_dn[kMaxFrames];
    for (int y = rows.begin(); y != rows.end(); ++y) {
      for (int k = 0; k < n_frames; ++k) {
        img[k] = frames[k].image->row(y);
        drk[k] = frames[k].dark ? frames[k].dark->row(y) : nullptr;
      }
      const std::size_t base = std::size_t(y + out_row0) * row_samples;
      float* out = r.radiance.row(y + out_row0);
      float* var = r.variance.row(y + out_row0);
      for (std::size_t i = 0; i < row_samples; ++i) {
        double signal[kMaxFrames];
        bool usable[kMaxFrames];
        int n_usable = 0, n_sat = 0;
        double sum_v = 0, sum_t = 0;
        for (int k = 0; k < n_frames; ++k) {
          const double v = img[k][i];
          signal[k] = v;
          dark_var[k] = dark_dn[k] = 0.0;
          if (drk[k]) {
            const double d = drk[k][i];
            signal[k] = v - d;
            dark_dn[k] = d > 0 ? d : 0.0;
            dark_var[k] = ((d > 0 ? d * inv_gain : 0.0) + read_var) * inv_dark_count[k];
          }
          const bool saturated = v >= sat[k];  // judged on the raw value, before the dark frame
          usable[k] = !saturated && v >= floor;
          n_sat += saturated;
          if (usable[k]) {
            ++n_usable;
            sum_v += signal[k];
            sum_t += t[k];
          }
        }
        std::uint8_t flag = 0;
        if (n_usable == 0) {
          if (n_sat == n_frames) {
            // Saturated everywhere: a lower bound only, never a silent value.
            r.flags[base + i] = kHdrSaturated;
            out[i] = static_cast<float>(sat[shortest] / t[shortest]);
            var[i] = std::numeric_limits<float>::infinity();
            continue;
          }
          flag = kHdrUnderexposed;  // dark in every exposure that is not saturated: use them all
          for (int k = 0; k < n_frames; ++k) {
            usable[k] = img[k][i] < sat[k];
            if (usable[k]) {
              ++n_usable;
              sum_v += signal[k];
              sum_t += t[k];
            }
          }
        }
        // First pass: X0 = Σv/Σt (Poisson ML); second: inverse-variance weights from X0
        // [Granados2010, Eq 8-10].
        const double x0 = sum_v / sum_t;
        double sum_w = 0, sum_wx = 0;
        for (int k = 0; k < n_frames; ++k) {
          if (!usable[k]) continue;
          // Expected raw value: the light's signal plus the dark signal (its shot noise too).
          const double signal_dn = x0 * t[k] + dark_dn[k];
          const double w =
              t2[k] / std::max((signal_dn > 0 ? signal_dn * inv_gain : 0.0) + read_var + dark_var[k], 1e-12);
          sum_w += w;
          sum_wx += w * signal[k] * inv_t[k];
        }
        const double inv_sum_w = 1.0 / sum_w;
        out[i] = static_cast<float>(sum_wx * inv_sum_w);
        var[i] = static_cast<float>(inv_sum_w);
        r.flags[base + i] = flag;
        r.used[base + i] = static_cast<std::uint8_t>(n_usable);
      }
    }
  });
}

// Sums of image, dark and (image − dark)² over the samples of one exposure.
struct DarkCheck {
  double n = 0, sum_image = 0, sum_dark = 0, sum_diff2 = 0;
  void add(const Image& image, const Image& dark) {
    for (std::size_t i = 0; i < image.data.size(); ++i) {
      const double v = image.data[i], d = dark.data[i];
      sum_image += v;
      sum_dark += d;
      sum_diff2 += (v - d) * (v - d);
    }
    n += static_cast<double>(image.data.size());
  }
};

void check_dark_not_brighter(const BracketFile& f, const DarkCheck& c) {
  if (f.dark.empty() || c.n < 2) return;
  const double mean_image = c.sum_image / c.n, mean_dark = c.sum_dark / c.n;
  const double mean_diff = mean_image - mean_dark;
  const double var_diff = std::max(0.0, (c.sum_diff2 - c.n * mean_diff * mean_diff) / (c.n - 1.0));
  const double std_error = std::sqrt(var_diff / c.n);
  if (!(mean_dark - mean_image > 3.0 * std_error)) return;
  const std::string what =
      "the dark frame " + f.dark.front().string() +
      (f.dark.size() > 1 ? " (mean of " + std::to_string(f.dark.size()) + " frames)" : "") +
      " is brighter on average (" + std::to_string(mean_dark) + " DN) than its image " + f.path.string() +
      " (" + std::to_string(mean_image) + " DN): were the image and its dark frame swapped?";
  if (f.origin_file.empty()) throw InputError(f.dark.front().string(), 0, "dark", what);
  throw InputError(f.origin_file, f.origin_line, f.origin_field, what);
}

void count_flags(HdrResult& r) {
  r.saturated_count = r.underexposed_count = 0;
  for (std::uint8_t f : r.flags) {
    r.saturated_count += (f & kHdrSaturated) != 0;
    r.underexposed_count += (f & kHdrUnderexposed) != 0;
  }
}

}  // namespace

HdrResult merge_linear(const std::vector<BracketFrame>& frames, const HdrOptions& options) {
  const Bracket b = validate(frames, options);
  HdrResult r = allocate_result(*frames[0].image, frames[0].image->height, static_cast<int>(frames.size()));
  merge_rows(frames, b, options, r, 0);
  count_flags(r);
  return r;
}

HdrResult merge_linear_files(const std::vector<BracketFile>& files, const HdrOptions& options,
                             const ReadOptions& read, int chunk_rows) {
  if (files.empty()) throw InputError("", 0, "images", "an exposure bracket needs at least one image");
  // Check everything cheap first: files and dark frames exist, sizes agree.
  for (const auto& f : files)
    for (const auto& d : f.dark) {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(d, ec))
        throw InputError(d.string(), 0, "dark",
                         "dark frame file not found (dark frame of '" + f.path.string() + "')");
    }
  std::vector<ImageHeader> headers;
  std::vector<double> white(files.size(), std::numeric_limits<double>::quiet_NaN());
  bool band_readable = true;
  for (const auto& f : files) {
    ReadOptions ro = read;
    if (std::isfinite(f.exposure_s)) ro.exposure_s = f.exposure_s;
    if (std::isfinite(f.white_level_dn)) ro.white_level_dn = f.white_level_dn;
    headers.push_back(read_image_header(f.path, ro));
    white[headers.size() - 1] = std::isfinite(f.white_level_dn)
                                    ? f.white_level_dn
                                    : unstated_white_level(f.path, headers.back(), options.saturation_dn, ro);
    const ImageHeader& h = headers.back();
    const ImageHeader& h0 = headers.front();
    if (h.width != h0.width || h.height != h0.height || h.channels != h0.channels)
      throw InputError(f.path.string(), 0, "",
                       "is " + size_text(h.width, h.height, h.channels) + " but '" + files[0].path.string() +
                           "' is " + size_text(h0.width, h0.height, h0.channels) +
                           ": every exposure of a bracket must have the same size");
    if (!std::isfinite(h.meta.exposure_s) || h.meta.exposure_s <= 0)
      throw InputError(f.path.string(), 0, "exposure_s",
                       "the exposure time is missing (not in the file, not given)");
    if (!h.meta.linear)
      throw InputError(f.path.string(), 0, "response",
                       "is a non-linear image (" + h.meta.nonlinear_reason +
                           "): its values are not proportional to exposure; give a response curve "
                           "(photogonio calibrate response) to linearise it");
    if (h.meta.format != h0.meta.format || h.meta.bit_depth != h0.meta.bit_depth)
      throw InputError(f.path.string(), 0, "",
                       "is a " + describe_format(h.meta) + " but '" + files[0].path.string() + "' is a " +
                           describe_format(h0.meta) + ": a bracket must not mix formats or bit depths");
    band_readable = band_readable && h.band_readable;
  }
  const int height = headers[0].height;
  const int row_end = read.row_end < 0 ? height : read.row_end;
  if (read.row_begin < 0 || row_end > height || read.row_begin >= row_end)
    throw InputError(files[0].path.string(), 0, "rows",
                     "rows [" + std::to_string(read.row_begin) + ", " + std::to_string(row_end) +
                         ") are outside the image's " + std::to_string(height) + " rows");
  const int band = row_end - read.row_begin;
  const int chunk = band_readable ? std::max(1, chunk_rows) : band;

  HdrResult result;
  std::vector<DarkCheck> dark_checks(files.size());
  for (int y0 = read.row_begin; y0 < row_end; y0 += chunk) {
    const int y1 = std::min(y0 + chunk, row_end);
    std::vector<Image> images(files.size()), darks(files.size());
    std::vector<BracketFrame> frames(files.size());
    for (std::size_t k = 0; k < files.size(); ++k) {
      ReadOptions ro = read;
      ro.row_begin = y0;
      ro.row_end = y1;
      if (std::isfinite(files[k].exposure_s)) ro.exposure_s = files[k].exposure_s;
      if (std::isfinite(white[k])) ro.white_level_dn = white[k];
      images[k] = read_image(files[k].path, ro);
      frames[k].image = &images[k];
      if (!files[k].dark.empty()) {
        darks[k] = read_dark_frames(files[k].dark, ro);
        frames[k].dark = &darks[k];
        frames[k].dark_frame_count = static_cast<int>(files[k].dark.size());
        if (darks[k].same_shape(images[k])) dark_checks[k].add(images[k], darks[k]);
      }
    }
    const Bracket b = validate(frames, options);
    if (y0 == read.row_begin) {
      result = allocate_result(images[0], band, static_cast<int>(files.size()));
    }
    merge_rows(frames, b, options, result, y0 - read.row_begin);
  }
  for (std::size_t k = 0; k < files.size(); ++k) check_dark_not_brighter(files[k], dark_checks[k]);
  count_flags(result);
  return result;
}

}  // namespace photogonio::imaging
