#pragma once
// An image in memory: float samples, row-major, channels interleaved. For linear data the
// samples are digital numbers (DN) with the black level already subtracted (so 0 = no light;
// noise can make them slightly negative). An Image may hold only a band of the source's rows
// (see ReadOptions::row_begin): meta.row_offset says which source row is row 0 here, so that
// row numbers given by a user (a strip's rows) always mean rows of the full source image.
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace photogonio::imaging {

struct ImageMeta {
  // Exposure time in seconds; NaN when the file does not say and no one told us.
  double exposure_s = std::numeric_limits<double>::quiet_NaN();
  double iso = std::numeric_limits<double>::quiet_NaN();  // NaN when unknown
  // The black level (DN, file units) that was subtracted from every sample (0 if none).
  double black_level_dn = 0.0;
  // The white level (DN, file units): the raw value at which the sensor/ADC saturates.
  // NaN when unknown (8-bit / float files); 65535 for a 16-bit TIFF without metadata.
  double white_level_dn = std::numeric_limits<double>::quiet_NaN();
  // false when the file states no white level and white_level_dn is only its bit depth's full
  // scale (a plain 16-bit TIFF or PNG): the level is then found from its histogram
  // (white_level.h) where it matters.
  bool white_level_stated = true;
  // The file (or a description) the data came from; used in every error message.
  std::string source;
  // true: samples are proportional to radiance × exposure (raw, linear TIFF, EXR).
  // false: a tone curve was applied (JPEG, processed 8-bit) -> use Debevec HDR (hdr.h).
  bool linear = true;
  // Why the data are taken as non-linear ("8-bit", "an sRGB ICC profile", ...); "" if linear.
  std::string nonlinear_reason;
  // The file's format ("tiff", "png", "jpeg", "exr", "raw", ...; "" unknown) and the bits of
  // one stored sample (8, 16 — also for 12-bit data in 16-bit samples —, 32 for float; 0
  // unknown): a bracket must not mix them.
  std::string format;
  int bit_depth = 0;
  // One name per channel ("r","g","b" for camera raw / RGB files, "y" for grey).
  std::vector<std::string> channel_names;
  // Source row of this Image's row 0 (non-zero after a band read).
  int row_offset = 0;
  // Source image height in rows (the full file, even after a band read); 0 if unknown.
  int source_height = 0;

  // Saturation threshold in this Image's units (after black subtraction); NaN if unknown.
  double saturation_dn() const { return white_level_dn - black_level_dn; }
};

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> data;  // size width*height*channels
  ImageMeta meta;

  Image() = default;
  // Large buffers are allocated with transparent huge pages where the OS offers them (a
  // 6000×4000×3 float image is 288 MB: 70 000 page faults with 4 KB pages).
  Image(int w, int h, int c, float fill = 0.0f) : width(w), height(h), channels(c) {
    allocate_samples(data, static_cast<std::size_t>(w) * h * c, fill);
  }
  // data = n samples of `fill`, asking the OS for huge pages first when n is large (Linux).
  static void allocate_samples(std::vector<float>& data, std::size_t n, float fill);

  std::size_t index(int x, int y, int c) const {
    return (static_cast<std::size_t>(y) * width + x) * channels + c;
  }
  float at(int x, int y, int c) const { return data[index(x, y, c)]; }
  float& at(int x, int y, int c) { return data[index(x, y, c)]; }
  const float* row(int y) const { return data.data() + static_cast<std::size_t>(y) * width * channels; }
  float* row(int y) { return data.data() + static_cast<std::size_t>(y) * width * channels; }
  std::size_t sample_count() const { return data.size(); }
  bool empty() const { return data.empty(); }
  bool same_shape(const Image& o) const {
    return width == o.width && height == o.height && channels == o.channels;
  }
};

}  // namespace photogonio::imaging
