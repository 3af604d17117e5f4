#include "photogonio/imaging/tiff_format.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include <fcntl.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/units.h"

namespace photogonio::imaging::detail {

namespace fs = std::filesystem;

namespace {

// TIFF 6.0 tag numbers and field types.
enum Tag : std::uint16_t {
  kImageWidth = 256,
  kImageLength = 257,
  kBitsPerSample = 258,
  kCompression = 259,
  kPhotometric = 262,
  kImageDescription = 270,
  kStripOffsets = 273,
  kSamplesPerPixel = 277,
  kRowsPerStrip = 278,
  kStripByteCounts = 279,
  kXResolution = 282,
  kYResolution = 283,
  kPlanarConfig = 284,
  kResolutionUnit = 296,
  kExtraSamples = 338,
  kSampleFormat = 339,
  kExposureTime = 33434,
  kExifIfd = 34665,
  kIsoSpeed = 34855,
  kIccProfile = 34675,
  kExifColorSpace = 40961,
  kDngWhiteLevel = 50717,
};
enum Type : std::uint16_t {
  kByte = 1,
  kAscii = 2,
  kShort = 3,
  kLong = 4,
  kRational = 5,
  kSByte = 6,
  kUndefined = 7,
  kSShort = 8,
  kSLong = 9,
  kSRational = 10,
  kFloat = 11,
  kDouble = 12,
  kLong8 = 16,
};

int type_size(std::uint16_t type) {
  switch (type) {
    case kByte:
    case kAscii:
    case kSByte:
    case kUndefined:
      return 1;
    case kShort:
    case kSShort:
      return 2;
    case kLong:
    case kSLong:
    case kFloat:
      return 4;
    case kRational:
    case kSRational:
    case kDouble:
    case kLong8:
      return 8;
    default:
      return 0;
  }
}

class Reader {
 public:
  Reader(const fs::path& path) : path_(path), f_(path, std::ios::binary) {
    if (!f_) throw InputError(path.string(), 0, "", "cannot open the image file");
    std::error_code ec;
    size_ = fs::file_size(path, ec);
  }
  std::uint64_t size() const { return size_; }
  // The n bytes from offset are in the file (checked before allocating room for them: a tag's
  // count may claim gigabytes that a short file cannot hold).
  void require(std::uint64_t offset, std::uint64_t n) const {
    if (offset + n > size_)
      fail("the file is cut short (truncated): needs " + std::to_string(offset + n) + " bytes, has " +
           std::to_string(size_));
  }
  void read(std::uint64_t offset, void* dst, std::size_t n) {
    require(offset, n);
    f_.seekg(static_cast<std::streamoff>(offset));
    f_.read(static_cast<char*>(dst), static_cast<std::streamsize>(n));
    if (!f_) fail("read error");
  }
  std::uint16_t u16(std::uint64_t off) {
    unsigned char b[2];
    read(off, b, 2);
    return big_ ? static_cast<std::uint16_t>(b[0] << 8 | b[1]) : static_cast<std::uint16_t>(b[1] << 8 | b[0]);
  }
  std::uint32_t u32(std::uint64_t off) {
    unsigned char b[4];
    read(off, b, 4);
    return big_ ? (std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | b[3])
                : (std::uint32_t(b[3]) << 24 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[1]) << 8 | b[0]);
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_.string(), 0, "", what); }
  bool big_ = false;

 private:
  fs::path path_;
  std::ifstream f_;
  std::uint64_t size_ = 0;
};

struct Entry {
  std::uint16_t tag, type;
  std::uint32_t count;
  std::uint64_t value_offset;  // where the values are (inline: the entry's value field)
};

std::vector<Entry> read_ifd(Reader& r, std::uint64_t offset) {
  const std::uint16_t n = r.u16(offset);
  std::vector<Entry> entries;
  entries.reserve(n);
  for (std::uint16_t i = 0; i < n; ++i) {
    const std::uint64_t e = offset + 2 + 12u * i;
    Entry en{r.u16(e), r.u16(e + 2), r.u32(e + 4), e + 8};
    const std::uint64_t bytes = std::uint64_t(type_size(en.type)) * en.count;
    if (bytes > 4) en.value_offset = r.u32(e + 8);
    entries.push_back(en);
  }
  return entries;
}

// Numeric values of an entry as doubles (RATIONAL as num/den), read in one go.
std::vector<double> values(Reader& r, const Entry& e) {
  std::vector<double> out;
  const int size = type_size(e.type);
  if (size == 0 || e.count == 0) return out;
  if (e.count > (1u << 24)) r.fail("TIFF tag " + std::to_string(e.tag) + " has an implausible count");
  r.require(e.value_offset, std::uint64_t(size) * e.count);
  std::vector<unsigned char> b(std::size_t(size) * e.count);
  r.read(e.value_offset, b.data(), b.size());
  auto u16 = [&](std::size_t o) {
    return r.big_ ? std::uint32_t(b[o] << 8 | b[o + 1]) : std::uint32_t(b[o + 1] << 8 | b[o]);
  };
  auto u32 = [&](std::size_t o) {
    return r.big_ ? (std::uint32_t(b[o]) << 24 | std::uint32_t(b[o + 1]) << 16 |
                     std::uint32_t(b[o + 2]) << 8 | b[o + 3])
                  : (std::uint32_t(b[o + 3]) << 24 | std::uint32_t(b[o + 2]) << 16 |
                     std::uint32_t(b[o + 1]) << 8 | b[o]);
  };
  out.reserve(e.count);
  for (std::uint32_t i = 0; i < e.count; ++i) {
    switch (e.type) {
      case kByte:
      case kUndefined:
        out.push_back(b[i]);
        break;
      case kSByte:
        out.push_back(static_cast<signed char>(b[i]));
        break;
      case kShort:
        out.push_back(u16(2u * i));
        break;
      case kSShort:
        out.push_back(static_cast<std::int16_t>(u16(2u * i)));
        break;
      case kLong:
        out.push_back(u32(4u * i));
        break;
      case kSLong:
        out.push_back(static_cast<std::int32_t>(u32(4u * i)));
        break;
      case kRational: {
        const double den = u32(8u * i + 4);
        out.push_back(den != 0 ? u32(8u * i) / den : kNaN);
        break;
      }
      case kSRational: {
        const double den = static_cast<std::int32_t>(u32(8u * i + 4));
        out.push_back(den != 0 ? static_cast<std::int32_t>(u32(8u * i)) / den : kNaN);
        break;
      }
      default:
        return out;  // FLOAT/DOUBLE/LONG8: not needed for what we read
    }
  }
  return out;
}

double first_value(Reader& r, const Entry& e) {
  const std::vector<double> v = values(r, e);
  if (v.empty()) r.fail("TIFF tag " + std::to_string(e.tag) + " has no usable value");
  return v[0];
}

// A tag's first value as an int in [lo, hi] (the file's value is never cast unchecked).
int int_value(Reader& r, const Entry& e, const char* name, double lo, double hi) {
  const double v = first_value(r, e);
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    r.fail(std::string("TIFF tag ") + name + " (" + std::to_string(e.tag) + ") is " + std::to_string(v) +
           ", outside [" + std::to_string(static_cast<long long>(lo)) + ", " +
           std::to_string(static_cast<long long>(hi)) + "]");
  return static_cast<int>(v);
}

// A value of a tag as a byte offset or count of a classic TIFF (32 bits); anything else (a
// negative value, NaN from a RATIONAL 0/0, a fraction, 2^32 or more) is refused, never cast.
std::uint64_t offset_value(Reader& r, const Entry& e, const char* name, double v) {
  if (!(v >= 0.0 && v <= 4294967295.0) || v != std::floor(v))
    r.fail(std::string("TIFF tag ") + name + " (" + std::to_string(e.tag) + ") holds " + std::to_string(v) +
           ", not a byte offset or count");
  return static_cast<std::uint64_t>(v);
}

constexpr double kMaxDimension = 1 << 20;  // pixels per side
constexpr double kMaxIntTag = std::numeric_limits<int>::max();

std::string ascii(Reader& r, const Entry& e) {
  r.require(e.value_offset, e.count);
  std::string s(e.count, '\0');
  if (e.count) r.read(e.value_offset, s.data(), e.count);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

double json_number(const nlohmann::json& j, const char* key) {
  if (j.contains(key) && j[key].is_number()) return j[key].get<double>();
  return kNaN;
}

// Why an embedded ICC profile makes the data non-linear, or "" when its tone curves are the
// identity (ICC.1:2010 §10.6 'curv', §10.18 'para'; profiles are big-endian).
std::string icc_nonlinear_reason(const std::vector<unsigned char>& icc) {
  auto be32 = [&](std::size_t o) -> std::uint32_t {
    if (o + 4 > icc.size()) return 0;
    return std::uint32_t(icc[o]) << 24 | std::uint32_t(icc[o + 1]) << 16 | std::uint32_t(icc[o + 2]) << 8 |
           icc[o + 3];
  };
  auto be16 = [&](std::size_t o) -> std::uint32_t {
    if (o + 2 > icc.size()) return 0;
    return std::uint32_t(icc[o]) << 8 | icc[o + 1];
  };
  const std::uint32_t n = be32(128);
  int curves = 0;
  for (std::uint32_t i = 0; i < n && 132 + 12 * std::size_t(i) + 12 <= icc.size(); ++i) {
    const std::size_t e = 132 + 12 * std::size_t(i);
    const std::string sig(icc.begin() + static_cast<long>(e), icc.begin() + static_cast<long>(e + 4));
    if (sig != "rTRC" && sig != "gTRC" && sig != "bTRC" && sig != "kTRC") continue;
    ++curves;
    const std::size_t at = be32(e + 4);
    if (at + 12 > icc.size()) return "an ICC profile with a malformed tone curve";
    const std::string type(icc.begin() + static_cast<long>(at), icc.begin() + static_cast<long>(at + 4));
    if (type == "curv") {
      const std::uint32_t count = be32(at + 8);
      if (count == 0) continue;  // identity
      if (count == 1) {
        const double gamma = be16(at + 12) / 256.0;
        if (std::abs(gamma - 1.0) > 0.01) return "an ICC profile with gamma " + std::to_string(gamma);
        continue;
      }
      for (std::uint32_t k = 0; k < count; ++k) {
        const double want = 65535.0 * k / (count - 1.0), got = be16(at + 12 + 2 * std::size_t(k));
        if (std::abs(got - want) > 0.01 * 65535.0) return "an ICC profile with a non-linear tone curve";
      }
    } else if (type == "para") {
      const double gamma = static_cast<std::int32_t>(be32(at + 12)) / 65536.0;
      if (be16(at + 8) != 0 || std::abs(gamma - 1.0) > 0.01)
        return "an ICC profile with a parametric (gamma " + std::to_string(gamma) + ") tone curve";
    } else {
      return "an ICC profile with a tone curve photogonio cannot read";
    }
  }
  if (curves == 0) return "an ICC profile without tone curves photogonio can read";
  return "";
}

}  // namespace

TiffLayout parse_tiff(const fs::path& path) {
  Reader r(path);
  TiffLayout t;
  t.exposure_s = t.iso = t.black_level_dn = t.white_level_dn = kNaN;
  char magic[4];
  r.read(0, magic, 4);
  if (magic[0] == 'I' && magic[1] == 'I')
    r.big_ = false;
  else if (magic[0] == 'M' && magic[1] == 'M')
    r.big_ = true;
  else
    r.fail("not a TIFF file");
  if (r.u16(2) != 42) r.fail("not a classic TIFF file (BigTIFF is not supported)");
  t.big_endian = r.big_;
  const std::vector<Entry> ifd = read_ifd(r, r.u32(4));
  std::vector<double> bits;
  std::uint64_t exif = 0;
  bool has_icc = false;
  std::string icc_reason;
  for (const Entry& e : ifd) {
    switch (e.tag) {
      case kImageWidth:
        t.width = int_value(r, e, "ImageWidth", 1, kMaxDimension);
        break;
      case kImageLength:
        t.height = int_value(r, e, "ImageLength", 1, kMaxDimension);
        break;
      case kBitsPerSample:
        bits = values(r, e);
        break;
      case kCompression:
        t.compression = int_value(r, e, "Compression", 0, kMaxIntTag);
        break;
      case kPhotometric:
        t.photometric = int_value(r, e, "PhotometricInterpretation", 0, kMaxIntTag);
        break;
      case kSamplesPerPixel:
        t.channels = int_value(r, e, "SamplesPerPixel", 1, 1024);
        break;
      case kRowsPerStrip:
        // Any count of rows from 0 up (2^32 − 1, "all of them", as well), clamped to the image later.
        t.rows_per_strip = static_cast<int>(
            std::min(offset_value(r, e, "RowsPerStrip", first_value(r, e)), std::uint64_t{1000000000}));
        break;
      case kPlanarConfig:
        t.planar = int_value(r, e, "PlanarConfiguration", 0, kMaxIntTag);
        break;
      case kSampleFormat:
        t.sample_format = int_value(r, e, "SampleFormat", 0, kMaxIntTag);
        break;
      case kStripOffsets:
        for (double v : values(r, e)) t.strip_offsets.push_back(offset_value(r, e, "StripOffsets", v));
        break;
      case kStripByteCounts:
        for (double v : values(r, e)) t.strip_bytes.push_back(offset_value(r, e, "StripByteCounts", v));
        break;
      case kExposureTime:
        t.exposure_s = first_value(r, e);
        break;
      case kIsoSpeed:
        t.iso = first_value(r, e);
        break;
      case kDngWhiteLevel:
        t.white_level_dn = first_value(r, e);
        break;
      case kIccProfile:
        if (e.count > 0 && e.count < (1u << 24)) {
          r.require(e.value_offset, e.count);
          std::vector<unsigned char> icc(e.count);
          r.read(e.value_offset, icc.data(), icc.size());
          icc_reason = icc_nonlinear_reason(icc);
          has_icc = true;
        }
        break;
      case kExifIfd:
        exif = offset_value(r, e, "ExifIFD", first_value(r, e));
        break;
      case kImageDescription: {
        const auto j = nlohmann::json::parse(ascii(r, e), nullptr, false);
        if (j.is_object() && j.contains("photogonio") && j["photogonio"].is_object()) {
          const auto& p = j["photogonio"];
          t.has_photogonio_description = true;
          if (double v = json_number(p, "exposure_s"); std::isfinite(v)) t.exposure_s = v;
          if (double v = json_number(p, "iso"); std::isfinite(v)) t.iso = v;
          t.black_level_dn = json_number(p, "black_level_dn");
          t.white_level_dn = json_number(p, "white_level_dn");
          if (p.contains("channels") && p["channels"].is_array())
            for (const auto& c : p["channels"])
              if (c.is_string()) t.channel_names.push_back(c.get<std::string>());
        }
        break;
      }
      default:
        break;
    }
  }
  if (exif != 0) {
    for (const Entry& e : read_ifd(r, exif)) {
      if (e.tag == kExposureTime && !std::isfinite(t.exposure_s)) t.exposure_s = first_value(r, e);
      if (e.tag == kIsoSpeed && !std::isfinite(t.iso)) t.iso = first_value(r, e);
      if (e.tag == kExifColorSpace && first_value(r, e) == 1.0 && !has_icc)
        icc_reason = "EXIF ColorSpace sRGB";
    }
  }
  if (!t.has_photogonio_description) t.nonlinear_tag = icc_reason;
  if (t.channels == 0) t.channels = 1;
  if (t.width <= 0 || t.height <= 0) r.fail("TIFF without a valid ImageWidth/ImageLength");
  if (!bits.empty() && std::all_of(bits.begin(), bits.end(), [&](double b) { return b == bits[0]; }) &&
      bits[0] >= 1 && bits[0] <= 64 && bits[0] == std::floor(bits[0]))
    t.bits = static_cast<int>(bits[0]);
  else if (bits.empty())
    t.bits = 1;
  if (t.rows_per_strip <= 0 || t.rows_per_strip > t.height) t.rows_per_strip = t.height;
  if (static_cast<int>(t.channel_names.size()) != t.channels) t.channel_names.clear();
  // Strips (uncompressed or not) must lie inside the file: otherwise it was cut short.
  if (t.strip_offsets.empty()) r.fail("TIFF without StripOffsets (tiled TIFFs are not supported)");
  if (t.strip_bytes.size() != t.strip_offsets.size())
    r.fail("TIFF StripByteCounts do not match StripOffsets");
  for (std::size_t s = 0; s < t.strip_offsets.size(); ++s)
    if (t.strip_offsets[s] + t.strip_bytes[s] > r.size())
      r.fail("the file is cut short (truncated): image data ends at byte " +
             std::to_string(t.strip_offsets[s] + t.strip_bytes[s]) + " but the file has " +
             std::to_string(r.size()) + " bytes");
  // 9..15 significant bits stored in 16-bit samples (strips of 2 bytes per sample, as cameras
  // write 12- and 14-bit data): read as 16-bit, each code checked against 2^bits − 1.
  if (t.bits > 8 && t.bits < 16 && t.compression == 1 && !t.strip_bytes.empty()) {
    std::uint64_t total = 0;
    for (std::uint64_t b : t.strip_bytes) total += b;
    if (total == std::uint64_t(t.width) * t.height * t.channels * 2) {
      t.significant_bits = t.bits;
      t.bits = 16;
    }
  }
  const std::uint64_t row_bytes = std::uint64_t(t.width) * t.channels * (t.bits / 8);
  const std::size_t strips_needed =
      static_cast<std::size_t>((t.height + t.rows_per_strip - 1) / t.rows_per_strip);
  t.own_readable = t.compression == 1 && (t.planar == 1 || t.channels == 1) &&
                   (t.bits == 8 || t.bits == 16) && t.sample_format == 1 &&
                   (t.photometric == 1 || t.photometric == 2) && t.strip_offsets.size() == strips_needed;
  if (t.own_readable)
    for (std::size_t s = 0; s < strips_needed; ++s) {
      const int rows = std::min(t.rows_per_strip, t.height - static_cast<int>(s) * t.rows_per_strip);
      if (t.strip_bytes[s] < row_bytes * rows)
        r.fail("TIFF strip " + std::to_string(s) + " is shorter than its rows");
    }
  return t;
}

ImageMeta tiff_meta(const fs::path& path, const TiffLayout& t, const ReadOptions& o) {
  ImageMeta m;
  m.source = path.string();
  m.exposure_s = std::isfinite(o.exposure_s) ? o.exposure_s : t.exposure_s;
  m.iso = t.iso;
  m.black_level_dn = std::isfinite(o.black_level_dn)   ? o.black_level_dn
                     : std::isfinite(t.black_level_dn) ? t.black_level_dn
                                                       : 0.0;
  const double full_scale = t.bits == 8              ? 255.0
                            : t.significant_bits > 0 ? std::ldexp(1.0, t.significant_bits) - 1.0
                                                     : 65535.0;
  m.white_level_dn = std::isfinite(o.white_level_dn)   ? o.white_level_dn
                     : std::isfinite(t.white_level_dn) ? t.white_level_dn
                                                       : full_scale;
  m.white_level_stated = std::isfinite(o.white_level_dn) || std::isfinite(t.white_level_dn) || t.bits <= 8;
  // An 8-bit file is taken as tone-mapped unless photogonio wrote it; so is a file whose ICC
  // profile or EXIF colour space says it is gamma-encoded.
  m.format = "tiff";
  m.bit_depth = t.bits;  // the stored sample size (12-bit data in 16-bit samples: 16)
  m.linear = (t.bits != 8 || t.has_photogonio_description) && t.nonlinear_tag.empty();
  if (!m.linear) m.nonlinear_reason = t.nonlinear_tag.empty() ? "8-bit" : t.nonlinear_tag;
  if (!t.channel_names.empty())
    m.channel_names = t.channel_names;
  else if (t.channels == 3)
    m.channel_names = {"r", "g", "b"};
  else if (t.channels == 1)
    m.channel_names = {"y"};
  else
    for (int c = 0; c < t.channels; ++c) m.channel_names.push_back("c" + std::to_string(c));
  m.source_height = t.height;
  return m;
}

Image read_tiff_band(const fs::path& path, const TiffLayout& t, const ReadOptions& o) {
  const int row_end = o.row_end < 0 ? t.height : o.row_end;
  if (o.row_begin < 0 || row_end > t.height || o.row_begin >= row_end)
    throw InputError(path.string(), 0, "rows",
                     "rows [" + std::to_string(o.row_begin) + ", " + std::to_string(row_end) +
                         ") are outside the image's " + std::to_string(t.height) + " rows");
  Image img(t.width, row_end - o.row_begin, t.channels);
  img.meta = tiff_meta(path, t, o);
  img.meta.row_offset = o.row_begin;
  const float black = static_cast<float>(img.meta.black_level_dn);
  const std::size_t n = std::size_t(t.width) * t.channels;
  const std::size_t bytes_per = static_cast<std::size_t>(t.bits / 8);
  const std::size_t row_bytes = n * bytes_per;
  const bool swap = t.big_endian != (std::endian::native == std::endian::big);
  auto row_offset = [&](int y) {
    return t.strip_offsets[static_cast<std::size_t>(y / t.rows_per_strip)] +
           std::uint64_t(y % t.rows_per_strip) * row_bytes;
  };
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw InputError(path.string(), 0, "", "cannot open the image file");
  constexpr int kBlockRows = 64;
  const std::uint16_t max_code =
      t.significant_bits > 0 ? static_cast<std::uint16_t>((1u << t.significant_bits) - 1u) : 65535;
  std::atomic<int> bad_row{-1};
  std::vector<unsigned char> buf(row_bytes * kBlockRows);
  try {
    for (int y0 = o.row_begin; y0 < row_end;) {
      // A block of rows that lie back to back in the file: one read.
      int y1 = y0 + 1;
      while (y1 < row_end && y1 - y0 < kBlockRows && row_offset(y1) == row_offset(y1 - 1) + row_bytes) ++y1;
      const std::size_t want = row_bytes * static_cast<std::size_t>(y1 - y0);
      std::size_t got = 0;
      while (got < want) {
        const ssize_t r = ::pread(fd, buf.data() + got, want - got, static_cast<off_t>(row_offset(y0) + got));
        if (r <= 0)
          throw InputError(path.string(), 0, "",
                           "the file is cut short (truncated) at row " + std::to_string(y0));
        got += static_cast<std::size_t>(r);
      }
      tbb::parallel_for(tbb::blocked_range<int>(y0, y1, 8), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y != rows.end(); ++y) {
          const unsigned char* src = buf.data() + row_bytes * static_cast<std::size_t>(y - y0);
          float* dst = img.row(y - o.row_begin);
          if (bytes_per == 1) {
            for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<float>(src[i]) - black;
          } else {
            std::uint16_t largest = 0;
            for (std::size_t i = 0; i < n; ++i) {
              std::uint16_t v;
              std::memcpy(&v, src + 2 * i, 2);
              if (swap) v = static_cast<std::uint16_t>(v << 8 | v >> 8);
              largest = std::max(largest, v);
              dst[i] = static_cast<float>(v) - black;
            }
            if (largest > max_code) {  // keep the first such row
              int seen = bad_row.load();
              while ((seen < 0 || y < seen) && !bad_row.compare_exchange_weak(seen, y)) {
              }
            }
          }
        }
      });
      if (const int y = bad_row.load(); y >= 0) {
        std::uint16_t largest = 0;
        const unsigned char* src = buf.data() + row_bytes * static_cast<std::size_t>(y - y0);
        for (std::size_t i = 0; i < n; ++i) {
          std::uint16_t v;
          std::memcpy(&v, src + 2 * i, 2);
          if (swap) v = static_cast<std::uint16_t>(v << 8 | v >> 8);
          largest = std::max(largest, v);
        }
        throw InputError(path.string(), 0, "BitsPerSample",
                         "the TIFF tags contradict the data: BitsPerSample is " +
                             std::to_string(t.significant_bits) + " (codes up to " +
                             std::to_string(max_code) + ") but row " + std::to_string(y) +
                             " holds the code " + std::to_string(largest));
      }
      y0 = y1;
    }
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  return img;
}

}  // namespace photogonio::imaging::detail
