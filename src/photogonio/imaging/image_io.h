#pragma once
// Reading and writing images.
//
// read_image dispatches on the file's content (magic bytes), not only its extension:
//  - uncompressed 16-bit (or 8-bit) TIFF (what write_tiff16 and `photogonio simulate`
//    write): read by photogonio's own TIFF reader, which reads only the requested rows
//    from disk (a band read of a 6000×4000 image touches only those rows) and takes
//    exposure, ISO, black and white level from the file's tags (see write_tiff16);
//  - any other TIFF, 16-bit PNG, float EXR (if this OpenCV build has an EXR reader):
//    OpenCV imgcodecs (IMREAD_UNCHANGED), linear; OpenCV's BGR order is turned into RGB;
//  - 8-bit JPEG / PNG: OpenCV, meta.linear = false (values 0..255, a tone curve applied);
//  - anything else is tried as a camera raw file through LibRaw (linear, see RawDecode).
// Every failure (missing, truncated, unsupported, a band outside the image) throws
// InputError naming the file.
#include <filesystem>
#include <limits>
#include <string>

#include "photogonio/imaging/image.h"

namespace photogonio::imaging {

struct ResponseCurve;  // response_curve.h
class BandCache;       // band_cache.h

// How a camera raw file becomes linear data (LibRaw; docs/imaging.md lists the exact params).
struct RawDecode {
  // true: half-size "superpixel" decoding: each 2×2 Bayer cell becomes one pixel with
  // R, G = mean of the two greens, B; no interpolation. false is not offered: full-size
  // demosaicing would interpolate.
  bool half_size = true;
};

struct ReadOptions {
  // Band of rows to keep, in rows of the (decoded, for raw: half-size) source image:
  // [row_begin, row_end). row_end < 0 means to the last row. A band outside the image is an
  // InputError. Only the band is converted to float (and, for our TIFFs, read from disk).
  int row_begin = 0;
  int row_end = -1;
  // Overrides (NaN = take from the file, else the defaults in ImageMeta):
  double exposure_s = std::numeric_limits<double>::quiet_NaN();
  double black_level_dn = std::numeric_limits<double>::quiet_NaN();  // subtracted from samples
  double white_level_dn = std::numeric_limits<double>::quiet_NaN();
  RawDecode raw;
  // A camera response curve: non-linear images (meta.linear == false) are linearised through
  // it as they are read (response_curve.h); linear images are left as they are. Not owned.
  const ResponseCurve* response = nullptr;
  // Files that cannot be read band by band are decoded once into it and their bands served
  // from it (band_cache.h). Not owned.
  BandCache* cache = nullptr;
};

// The size and metadata of an image file without decoding its pixels (cheap for TIFF and raw;
// other formats are decoded). meta.row_offset = 0.
struct ImageHeader {
  int width = 0, height = 0, channels = 0;
  ImageMeta meta;
  // true when a band read touches only the band's bytes (photogonio's TIFF reader); false
  // when the whole file is decoded for any band (OpenCV formats, raw).
  bool band_readable = false;
};
ImageHeader read_image_header(const std::filesystem::path& path, const ReadOptions& options = {});

Image read_image(const std::filesystem::path& path, const ReadOptions& options = {});

// Whether a band read of the file touches only the band's bytes (photogonio's TIFF reader),
// from its first bytes and TIFF tags only (no decoding).
bool is_band_readable(const std::filesystem::path& path);

// Writes `image` as an uncompressed 16-bit TIFF (1 channel: grey; 3: RGB; other counts: grey
// plus extra samples), atomically (core StagedFile: a failure leaves no file). Each sample is
// written as round(value + meta.black_level_dn) clamped to [0, 65535], so read_image gives the
// values back (to the nearest DN). Recorded in the file: ExposureTime (tag 33434, RATIONAL,
// from meta.exposure_s), ISOSpeedRatings (34855) and, in ImageDescription (270), a JSON
// object {"photogonio":{"exposure_s","iso","black_level_dn","white_level_dn","channels"}},
// which read_image uses. Throws InputError for an empty image or NaN samples.
void write_tiff16(const std::filesystem::path& path, const Image& image);

// Writes an 8-bit image (values clamped to [0,255], rounded) through OpenCV, format from the
// extension (.png, .jpg, .tif); used for non-linear test stacks and previews. Atomic.
void write_image8(const std::filesystem::path& path, const Image& image);

// Whether this build can read OpenEXR files (OpenCV's cv::haveImageReader).
bool have_exr_reader();

}  // namespace photogonio::imaging
