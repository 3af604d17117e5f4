// Camera raw files through LibRaw: open_file + unpack only (no dcraw_process), then our own
// half-size superpixel from imgdata.rawdata.raw_image (raw_decode.h, docs/imaging.md).
#include <algorithm>
#include <cmath>
#include <memory>

#include <libraw/libraw.h>

#include "photogonio/core/error.h"
#include "photogonio/imaging/raw_decode.h"

namespace photogonio::imaging::detail {

namespace fs = std::filesystem;

Image bayer_superpixel(const BayerMosaic& m, int row_begin, int row_end) {
  const int out_w = m.width / 2;
  Image img(out_w, row_end - row_begin, 3);
  for (int oy = row_begin; oy < row_end; ++oy) {
    float* dst = img.row(oy - row_begin);
    for (int ox = 0; ox < out_w; ++ox) {
      double sum[3] = {0, 0, 0};
      bool clipped[3] = {false, false, false};
      double clip_value[3] = {0, 0, 0};
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int row = 2 * oy + dy, col = 2 * ox + dx;
          const int c = m.cfa[dy][dx];
          double black = m.black[dy][dx];
          if (m.pattern_rows > 0 && m.pattern_cols > 0)
            black += m.pattern[static_cast<std::size_t>((row % m.pattern_rows) * m.pattern_cols +
                                                        col % m.pattern_cols)];
          const double raw =
              m.raw[static_cast<std::size_t>(row + m.top_margin) * m.raw_width + col + m.left_margin];
          sum[c] += raw - black;
          if (m.white > 0 && raw >= m.white) {
            clipped[c] = true;
            clip_value[c] = std::max(clip_value[c], m.white - black);
          }
        }
      sum[1] *= 0.5;
      for (int c = 0; c < 3; ++c)
        if (clipped[c]) sum[c] = std::max(sum[c], clip_value[c]);
      dst[3 * ox + 0] = static_cast<float>(sum[0]);
      dst[3 * ox + 1] = static_cast<float>(sum[1]);
      dst[3 * ox + 2] = static_cast<float>(sum[2]);
    }
  }
  return img;
}

namespace {

void check(int rc, const fs::path& path, const char* step) {
  if (rc != LIBRAW_SUCCESS)
    throw InputError(
        path.string(), 0, "",
        std::string("not a readable camera raw file (LibRaw ") + step + ": " + libraw_strerror(rc) + ")");
}

void open_raw(LibRaw& lr, const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string(), 0, "", "image file not found");
  check(lr.open_file(path.c_str()), path, "open_file");
}

ImageMeta raw_meta(LibRaw& lr, const fs::path& path, const ReadOptions& o, double black_mean) {
  ImageMeta m;
  m.source = path.string();
  const auto& other = lr.imgdata.other;
  m.exposure_s = std::isfinite(o.exposure_s) ? o.exposure_s : (other.shutter > 0 ? other.shutter : NAN);
  m.iso = other.iso_speed > 0 ? other.iso_speed : NAN;
  m.black_level_dn = std::isfinite(o.black_level_dn) ? o.black_level_dn : black_mean;
  m.white_level_dn = std::isfinite(o.white_level_dn) ? o.white_level_dn : double(lr.imgdata.color.maximum);
  m.linear = true;
  m.format = "raw";
  m.bit_depth = 16;
  m.channel_names = {"r", "g", "b"};
  m.source_height = lr.imgdata.sizes.height / 2;
  return m;
}

}  // namespace

ImageHeader read_raw_header(const fs::path& path, const ReadOptions& options) {
  auto lr = std::make_unique<LibRaw>();
  open_raw(*lr, path);
  ImageHeader h;
  h.width = lr->imgdata.sizes.width / 2;
  h.height = lr->imgdata.sizes.height / 2;
  h.channels = 3;
  h.meta = raw_meta(*lr, path, options, lr->imgdata.color.black);
  return h;
}

Image read_raw(const fs::path& path, const ReadOptions& o) {
  auto lr = std::make_unique<LibRaw>();
  open_raw(*lr, path);
  check(lr->unpack(), path, "unpack");
  const auto& idata = lr->imgdata.idata;
  const auto& sizes = lr->imgdata.sizes;
  const auto& color = lr->imgdata.color;
  if (lr->imgdata.rawdata.raw_image == nullptr || idata.filters < 1000 || idata.colors != 3)
    throw InputError(path.string(), 0, "",
                     "camera raw layout not supported: photogonio reads 2x2 Bayer sensors only (not X-Trans, "
                     "Foveon or demosaiced/linear DNG); convert it to a linear 16-bit TIFF");
  BayerMosaic m;
  m.raw = lr->imgdata.rawdata.raw_image;
  m.raw_width = sizes.raw_pitch / 2;
  m.raw_height = sizes.raw_height;
  m.left_margin = sizes.left_margin;
  m.top_margin = sizes.top_margin;
  m.width = sizes.width & ~1;
  m.height = sizes.height & ~1;
  int count[3] = {0, 0, 0};
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const int c = lr->COLOR(dy, dx);
      // The 2×2 cell must repeat down the sensor (dcraw's filters pattern spans 8 rows).
      for (int r = dy; r < 8; r += 2)
        if (lr->COLOR(r, dx) != c)
          throw InputError(path.string(), 0, "", "CFA pattern is not a 2x2 Bayer pattern");
      const char name = idata.cdesc[c];
      m.cfa[dy][dx] = name == 'R' ? 0 : name == 'B' ? 2 : 1;
      ++count[m.cfa[dy][dx]];
    }
  if (count[0] != 1 || count[1] != 2 || count[2] != 1)
    throw InputError(path.string(), 0, "", "CFA pattern is not R, G, G, B");
  double black_sum = 0;
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      // A user black level replaces the camera's (black + per-colour cblack + pattern).
      const double b = std::isfinite(o.black_level_dn)
                           ? o.black_level_dn
                           : double(color.black) + color.cblack[lr->COLOR(dy, dx)];
      m.black[dy][dx] = b;
      black_sum += b;
    }
  if (!std::isfinite(o.black_level_dn) && color.cblack[4] > 0 && color.cblack[5] > 0) {
    m.pattern_rows = static_cast<int>(color.cblack[4]);
    m.pattern_cols = static_cast<int>(color.cblack[5]);
    for (int i = 0; i < m.pattern_rows * m.pattern_cols && 6 + i < LIBRAW_CBLACK_SIZE; ++i)
      m.pattern.push_back(color.cblack[6 + i]);
    m.pattern.resize(static_cast<std::size_t>(m.pattern_rows * m.pattern_cols), 0.0);
  }
  m.white = std::isfinite(o.white_level_dn) ? o.white_level_dn : double(color.maximum);
  const int out_h = m.height / 2;
  const int row_end = o.row_end < 0 ? out_h : o.row_end;
  if (o.row_begin < 0 || row_end > out_h || o.row_begin >= row_end)
    throw InputError(path.string(), 0, "rows",
                     "rows [" + std::to_string(o.row_begin) + ", " + std::to_string(row_end) +
                         ") are outside the half-size image's " + std::to_string(out_h) + " rows");
  Image img = bayer_superpixel(m, o.row_begin, row_end);
  img.meta = raw_meta(*lr, path, o, black_sum / 4.0);
  img.meta.row_offset = o.row_begin;
  return img;
}

}  // namespace photogonio::imaging::detail
