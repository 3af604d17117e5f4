#include "photogonio/imaging/image_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/imaging/band_cache.h"
#include "photogonio/imaging/codecs.h"
#include "photogonio/imaging/exr_header.h"
#include "photogonio/imaging/raw_decode.h"
#include "photogonio/imaging/response_curve.h"
#include "photogonio/imaging/tiff_format.h"

namespace photogonio::imaging {

namespace fs = std::filesystem;

namespace {

enum class Kind { kTiff, kOpenCv, kRaw };

std::string lower_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// By extension first (many raw formats are TIFF inside), then by the first bytes.
Kind classify(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path.string(), 0, "", "image file not found");
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string(), 0, "", "is not a regular file");
  if (fs::file_size(path, ec) == 0) throw InputError(path.string(), 0, "", "the image file is empty");
  const std::string ext = lower_extension(path);
  if (ext == ".tif" || ext == ".tiff") return Kind::kTiff;
  static const std::set<std::string> opencv = {".png", ".jpg", ".jpeg", ".exr",
                                               ".hdr", ".pfm", ".pgm",  ".ppm"};
  if (opencv.count(ext)) return Kind::kOpenCv;
  static const std::set<std::string> raw = {
      ".cr2", ".cr3", ".crw", ".nef", ".nrw", ".dng", ".arw", ".srf", ".sr2", ".orf", ".rw2", ".raf", ".pef",
      ".srw", ".raw", ".3fr", ".iiq", ".erf", ".kdc", ".dcr", ".mrw", ".rwl", ".x3f", ".mef", ".mos"};
  if (raw.count(ext)) return Kind::kRaw;
  std::array<unsigned char, 4> b{};
  std::ifstream f(path, std::ios::binary);
  f.read(reinterpret_cast<char*>(b.data()), 4);
  if ((b[0] == 'I' && b[1] == 'I' && b[2] == 42) || (b[0] == 'M' && b[1] == 'M' && b[3] == 42))
    return Kind::kTiff;
  if ((b[0] == 0x89 && b[1] == 'P') || (b[0] == 0xFF && b[1] == 0xD8) ||
      (b[0] == 0x76 && b[1] == 0x2F && b[2] == 0x31 && b[3] == 0x01))
    return Kind::kOpenCv;
  return Kind::kRaw;
}

void check_band(const fs::path& path, const ReadOptions& o, int height, int* row_end) {
  *row_end = o.row_end < 0 ? height : o.row_end;
  if (o.row_begin < 0 || *row_end > height || o.row_begin >= *row_end)
    throw InputError(path.string(), 0, "rows",
                     "rows [" + std::to_string(o.row_begin) + ", " + std::to_string(*row_end) +
                         ") are outside the image's " + std::to_string(height) + " rows");
}

// The format's name for messages and bracket checks: the extension's, or the magic bytes'.
std::string format_name(const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".jpg" || ext == ".jpeg") return "jpeg";
  if (ext == ".tif" || ext == ".tiff") return "tiff";
  if (!ext.empty()) return ext.substr(1);
  std::array<unsigned char, 4> b{};
  std::ifstream f(path, std::ios::binary);
  f.read(reinterpret_cast<char*>(b.data()), 4);
  if (b[0] == 0x89 && b[1] == 'P') return "png";
  if (b[0] == 0xFF && b[1] == 0xD8) return "jpeg";
  if (b[0] == 0x76 && b[1] == 0x2F) return "exr";
  return "image";
}

// The metadata of an image that OpenCV decodes with samples of `depth` (CV_8U, CV_16U, CV_32F;
// any other is an InputError), `ch` channels and `rows` rows, rows from o.row_begin kept; `tiff`
// the layout of a TIFF our own reader declined (its tags are kept), else null.
ImageMeta opencv_meta(const fs::path& path, int depth, int ch, int rows, const ReadOptions& o,
                      const detail::TiffLayout* tiff) {
  ImageMeta meta;
  meta.source = path.string();
  meta.row_offset = o.row_begin;
  meta.source_height = rows;
  double full_scale = std::numeric_limits<double>::quiet_NaN();
  bool stated_white = false;
  switch (depth) {
    case CV_8U:
      full_scale = 255;
      meta.linear = false;
      meta.nonlinear_reason = "8-bit";
      meta.bit_depth = 8;
      break;
    case CV_16U:
      full_scale = 65535;
      meta.linear = true;
      meta.bit_depth = 16;
      break;
    case CV_32F:
      meta.linear = true;
      meta.bit_depth = 32;
      break;
    default:
      throw InputError(path.string(), 0, "",
                       "unsupported sample type (need 8/16-bit integer or 32-bit float)");
  }
  meta.format = format_name(path);
  if (tiff) {  // a TIFF our own reader declined (compressed, ...): keep its tags
    const ImageMeta tm = detail::tiff_meta(path, *tiff, o);
    meta.exposure_s = tm.exposure_s;
    meta.iso = tm.iso;
    meta.format = "tiff";
    if (tiff->has_photogonio_description) {
      meta.linear = true;
      meta.nonlinear_reason.clear();
    }
    if (!tiff->nonlinear_tag.empty()) {
      meta.linear = false;
      meta.nonlinear_reason = tiff->nonlinear_tag;
    }
    if (std::isfinite(tiff->white_level_dn)) {
      full_scale = tiff->white_level_dn;
      stated_white = true;
    }
    if (std::isfinite(tiff->black_level_dn)) meta.black_level_dn = tiff->black_level_dn;
    if (!tiff->channel_names.empty()) meta.channel_names = tiff->channel_names;
  }
  if (std::isfinite(o.exposure_s)) meta.exposure_s = o.exposure_s;
  if (std::isfinite(o.black_level_dn)) meta.black_level_dn = o.black_level_dn;
  meta.white_level_dn = std::isfinite(o.white_level_dn) ? o.white_level_dn : full_scale;
  meta.white_level_stated = stated_white || std::isfinite(o.white_level_dn) || depth != CV_16U;
  if (meta.channel_names.size() != static_cast<std::size_t>(ch)) {
    meta.channel_names.clear();
    if (ch == 3)
      meta.channel_names = {"r", "g", "b"};
    else if (ch == 4)
      meta.channel_names = {"r", "g", "b", "a"};
    else if (ch == 1)
      meta.channel_names = {"y"};
    else
      for (int c = 0; c < ch; ++c) meta.channel_names.push_back("c" + std::to_string(c));
  }
  return meta;
}

// The header of a file OpenCV decodes, from the file's own header where photogonio can tell
// what OpenCV will decode (a TIFF our reader declines: 8/16-bit integer or 32-bit float grey,
// RGB or RGBA, chunky; an OpenEXR file of float R, G, B or Y channels), without decoding it;
// nullopt otherwise (the caller decodes).
std::optional<ImageHeader> opencv_header(const fs::path& path, const ReadOptions& o,
                                         const detail::TiffLayout* tiff) {
  int depth = -1, ch = 0, width = 0, height = 0;
  if (tiff) {
    const bool grey = tiff->photometric == 1 && tiff->channels == 1;
    const bool rgb = tiff->photometric == 2 && (tiff->channels == 3 || tiff->channels == 4);
    if (!(grey || rgb) || tiff->planar != 1) return std::nullopt;
    if ((tiff->bits == 8 || tiff->bits == 16) && tiff->sample_format == 1)
      depth = tiff->bits == 8 ? CV_8U : CV_16U;
    else if (tiff->bits == 32 && tiff->sample_format == 3)
      depth = CV_32F;
    else
      return std::nullopt;
    ch = tiff->channels, width = tiff->width, height = tiff->height;
  } else {
    if (format_name(path) != "exr") return std::nullopt;
    const auto exr = detail::read_exr_header(path);
    if (!exr || !exr->all_float || exr->subsampled || !exr->single_part) return std::nullopt;
    bool colour = false, luminance = false, other = false;
    for (const std::string& c : exr->channels) {
      if (c == "R" || c == "G" || c == "B")
        colour = true;
      else if (c == "Y")
        luminance = true;
      else
        other = true;  // alpha, chroma, layers: left to the decoder
    }
    if (other || colour == luminance) return std::nullopt;
    depth = CV_32F, ch = colour ? 3 : 1, width = exr->width, height = exr->height;
  }
  if (width <= 0 || height <= 0) return std::nullopt;
  ReadOptions all = o;
  all.row_begin = 0;
  ImageHeader h;
  h.width = width;
  h.height = height;
  h.channels = ch;
  h.meta = opencv_meta(path, depth, ch, height, all, tiff);
  h.band_readable = false;
  return h;
}

Image read_opencv(const fs::path& path, const ReadOptions& o, const detail::TiffLayout* tiff) {
  cv::Mat m;
  try {
    m = codecs::read(path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(path.string(), 0, "", std::string("cannot decode the image (OpenCV: ") + e.what() + ")");
  }
  if (m.empty())
    throw InputError(path.string(), 0, "",
                     "cannot decode the image (truncated, corrupt or an unsupported format)");
  const int ch = m.channels();
  int row_end = 0;
  check_band(path, o, m.rows, &row_end);
  Image img(m.cols, row_end - o.row_begin, ch);
  img.meta = opencv_meta(path, m.depth(), ch, m.rows, o, tiff);
  cv::Mat f;
  m.rowRange(o.row_begin, row_end).convertTo(f, CV_MAKETYPE(CV_32F, ch));
  // OpenCV gives BGR(A); photogonio keeps the file's RGB order.
  const float black = static_cast<float>(img.meta.black_level_dn);
  for (int y = 0; y < f.rows; ++y) {
    const float* src = f.ptr<float>(y);
    float* dst = img.row(y);
    for (int x = 0; x < f.cols; ++x)
      for (int c = 0; c < ch; ++c) {
        const int sc = (ch >= 3 && c < 3) ? 2 - c : c;
        dst[x * ch + c] = src[x * ch + sc] - black;
      }
  }
  return img;
}

}  // namespace

bool have_exr_reader() {
  // cv::haveImageReader wants an existing file; round-trip a 1×1 image through memory instead.
  try {
    if (!codecs::have_writer(".exr")) return false;
    std::vector<unsigned char> bytes;
    const cv::Mat one(1, 1, CV_32FC1, cv::Scalar(0.5));
    if (!codecs::encode(".exr", one, bytes)) return false;
    const cv::Mat back = codecs::decode(bytes, cv::IMREAD_UNCHANGED);
    return !back.empty() && back.depth() == CV_32F;
  } catch (const cv::Exception&) {
    return false;
  }
}

namespace {

// The metadata an image has once linearised through options.response (response_curve.h).
void apply_response_meta(ImageMeta& meta, const ReadOptions& options) {
  if (meta.linear || !options.response) return;
  meta.linear = true;
  meta.black_level_dn = 0.0;
  meta.white_level_dn = kLinearisedFullScaleDn;
  meta.white_level_stated = true;
}

ImageHeader read_header_as_stored(const fs::path& path, const ReadOptions& options);
Image read_as_stored(const fs::path& path, const ReadOptions& options);

}  // namespace

bool is_band_readable(const fs::path& path) {
  return classify(path) == Kind::kTiff && detail::parse_tiff(path).own_readable;
}

ImageHeader read_image_header(const fs::path& path, const ReadOptions& options) {
  ImageHeader h = options.cache && !is_band_readable(path) ? options.cache->header(path, options)
                                                           : read_header_as_stored(path, options);
  if (!h.meta.linear && options.response) {
    // the curve's checks (channels, codes) need the samples: they come with the read
    apply_response_meta(h.meta, options);
  }
  return h;
}

Image read_image(const fs::path& path, const ReadOptions& options) {
  Image img;
  if (!(options.cache && !is_band_readable(path) && options.cache->read(path, options, &img)))
    img = read_as_stored(path, options);
  if (!img.meta.linear && options.response) linearise(img, *options.response);
  return img;
}

namespace {

ImageHeader read_header_as_stored(const fs::path& path, const ReadOptions& options) {
  const Kind kind = classify(path);
  if (kind == Kind::kRaw) return detail::read_raw_header(path, options);
  if (kind == Kind::kTiff) {
    const detail::TiffLayout t = detail::parse_tiff(path);
    if (t.own_readable) {
      ImageHeader h;
      h.width = t.width;
      h.height = t.height;
      h.channels = t.channels;
      h.meta = detail::tiff_meta(path, t, options);
      h.band_readable = true;
      return h;
    }
    if (auto h = opencv_header(path, options, &t)) return *h;
  } else if (kind == Kind::kOpenCv) {
    if (auto h = opencv_header(path, options, nullptr)) return *h;
  }
  ReadOptions all = options;
  all.row_begin = 0;
  all.row_end = -1;
  Image img = read_as_stored(path, all);
  ImageHeader h;
  h.width = img.width;
  h.height = img.height;
  h.channels = img.channels;
  h.meta = img.meta;
  return h;
}

Image read_as_stored(const fs::path& path, const ReadOptions& options) {
  switch (classify(path)) {
    case Kind::kTiff: {
      const detail::TiffLayout t = detail::parse_tiff(path);
      if (t.own_readable) return detail::read_tiff_band(path, t, options);
      return read_opencv(path, options, &t);
    }
    case Kind::kOpenCv:
      return read_opencv(path, options, nullptr);
    case Kind::kRaw:
      return detail::read_raw(path, options);
  }
  throw InputError(path.string(), 0, "", "unknown image type");
}

}  // namespace

void write_image8(const fs::path& path, const Image& image) {
  if (image.empty() || (image.channels != 1 && image.channels != 3 && image.channels != 4))
    throw InputError(path.string(), 0, "", "write_image8 needs a non-empty 1, 3 or 4 channel image");
  const int ch = image.channels;
  cv::Mat m(image.height, image.width, CV_MAKETYPE(CV_8U, ch));
  for (int y = 0; y < image.height; ++y) {
    const float* src = image.row(y);
    unsigned char* dst = m.ptr<unsigned char>(y);
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < ch; ++c) {
        const int sc = (ch >= 3 && c < 3) ? 2 - c : c;
        dst[x * ch + c] =
            static_cast<unsigned char>(std::clamp(std::nearbyint(src[x * ch + sc]), 0.0f, 255.0f));
      }
  }
  std::vector<unsigned char> bytes;
  const std::string ext = path.extension().string().empty() ? ".png" : path.extension().string();
  std::vector<int> params;
  if (ext == ".jpg" || ext == ".jpeg") params = {cv::IMWRITE_JPEG_QUALITY, 98};
  if (!codecs::encode(ext, m, bytes, params))
    throw InputError(path.string(), 0, "", "OpenCV cannot encode this format");
  write_text_atomic(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace photogonio::imaging
