// White level from a pile-up at the top of the histogram (white_level.h).
#include "photogonio/imaging/white_level.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace photogonio::imaging {

double white_level_from_histogram(const std::vector<std::uint64_t>& counts, const PileUpOptions& o) {
  long top = static_cast<long>(counts.size()) - 1;
  while (top >= 0 && counts[static_cast<std::size_t>(top)] == 0) --top;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (top < o.spread_codes + 1) return nan;
  std::uint64_t pile = 0;
  for (long c = top; c > top - o.spread_codes && c >= 0; --c) pile += counts[static_cast<std::size_t>(c)];
  const long window_end = top - o.spread_codes + 1;  // exclusive
  const long window_begin = std::max(0L, window_end - o.window_codes);
  std::uint64_t below = 0;
  for (long c = window_begin; c < window_end; ++c) below += counts[static_cast<std::size_t>(c)];
  const double per_code_below = static_cast<double>(below) / std::max(1L, window_end - window_begin);
  const double per_code_pile = static_cast<double>(pile) / o.spread_codes;
  if (pile < o.min_count || per_code_pile < o.min_ratio * std::max(per_code_below, 1.0)) return nan;
  return static_cast<double>(top);
}

double white_level_of_image(const Image& whole) {
  const double full_scale = whole.meta.white_level_dn;
  if (!std::isfinite(full_scale)) return std::numeric_limits<double>::quiet_NaN();
  std::vector<std::uint64_t> counts(static_cast<std::size_t>(std::max(0.0, full_scale)) + 1, 0);
  const double black = whole.meta.black_level_dn;
  for (float v : whole.data) {
    const double code = std::nearbyint(v + black);
    if (code >= 0 && code < static_cast<double>(counts.size())) ++counts[static_cast<std::size_t>(code)];
  }
  return white_level_from_histogram(counts);
}

double white_level_of_file(const std::filesystem::path& path, const ReadOptions& options) {
  const ImageHeader h = read_image_header(path, options);
  if (h.meta.white_level_stated) return h.meta.white_level_dn;
  const double full_scale = h.meta.white_level_dn;  // the bit depth's, as the readers default
  const auto codes = static_cast<std::size_t>(std::max(0.0, full_scale)) + 1;
  std::vector<std::uint64_t> counts(codes, 0);
  const int band = h.band_readable ? 256 : h.height;
  for (int y0 = 0; y0 < h.height; y0 += band) {
    ReadOptions ro = options;
    ro.row_begin = y0;
    ro.row_end = std::min(h.height, y0 + band);
    const Image im = read_image(path, ro);
    const double black = im.meta.black_level_dn;
    for (float v : im.data) {
      const double code = std::nearbyint(v + black);
      if (code >= 0 && code < static_cast<double>(codes)) ++counts[static_cast<std::size_t>(code)];
    }
  }
  const double level = white_level_from_histogram(counts);
  return std::isfinite(level) ? level : full_scale;
}

double unstated_white_level(const std::filesystem::path& file, const ImageHeader& header,
                            double saturation_dn, const ReadOptions& options) {
  if (header.meta.white_level_stated || std::isfinite(saturation_dn))
    return std::numeric_limits<double>::quiet_NaN();
  return white_level_of_file(file, options);
}

}  // namespace photogonio::imaging
