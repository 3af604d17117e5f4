#pragma once
// photogonio's own baseline TIFF reader and writer (internal): uncompressed, chunky, 8- or
// 16-bit unsigned samples, any byte order, any strip layout. It reads only the rows asked
// for, and understands the tags write_tiff16 records. Other TIFFs go to OpenCV.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "photogonio/imaging/image.h"
#include "photogonio/imaging/image_io.h"

namespace photogonio::imaging::detail {

struct TiffLayout {
  int width = 0, height = 0, channels = 0;
  int bits = 0;  // bits per sample (all samples alike), 0 if they differ
  // 9..15 when BitsPerSample says so for data stored in 16-bit samples (then bits = 16);
  // 0 otherwise. A code above 2^significant_bits − 1 is an InputError when read.
  int significant_bits = 0;
  bool big_endian = false;
  int compression = 1, photometric = 1, planar = 1, sample_format = 1;
  int rows_per_strip = 0;
  std::vector<std::uint64_t> strip_offsets, strip_bytes;
  // Metadata found in the file (NaN/empty where absent; defaults not applied). The white level
  // comes from photogonio's ImageDescription or a DNG WhiteLevel tag (50717).
  double exposure_s, iso, black_level_dn, white_level_dn;
  std::vector<std::string> channel_names;
  bool has_photogonio_description = false;
  // Non-empty when the tags say the data are gamma-encoded: an ICC profile whose tone curves
  // are not the identity, or EXIF ColorSpace = sRGB without a profile.
  std::string nonlinear_tag;
  // true when read_tiff_band can read it (else OpenCV must).
  bool own_readable = false;
};

// Parses the first IFD (and an Exif IFD for ExposureTime/ISO). InputError naming the file
// when it is not a TIFF, is cut short (strips past the end of the file) or malformed.
TiffLayout parse_tiff(const std::filesystem::path& path);

// Reads rows [row_begin,row_end) as black-subtracted floats, metadata resolved (options
// overrides > file > defaults). Requires layout.own_readable.
Image read_tiff_band(const std::filesystem::path& path, const TiffLayout& layout, const ReadOptions& options);

// Fills meta from a layout and options (used for headers too).
ImageMeta tiff_meta(const std::filesystem::path& path, const TiffLayout& layout, const ReadOptions& options);

}  // namespace photogonio::imaging::detail
