// One decode per file, its strip bands kept (band_cache.h).
#include "photogonio/imaging/band_cache.h"

#include <algorithm>
#include <cmath>

#include <limits>

#include "photogonio/imaging/white_level.h"

namespace photogonio::imaging {

namespace fs = std::filesystem;

namespace {

// The per-read overrides that do not change the samples: exposure and white level.
void apply_overrides(ImageMeta& meta, const ReadOptions& o) {
  if (std::isfinite(o.exposure_s)) meta.exposure_s = o.exposure_s;
  if (std::isfinite(o.white_level_dn)) {
    meta.white_level_dn = o.white_level_dn;
    meta.white_level_stated = true;
  }
}

}  // namespace

BandCache::Entry& BandCache::fill(const fs::path& path, const ReadOptions& options) {
  const std::string key = path.string();
  if (auto it = entries_.find(key); it != entries_.end()) {
    const double b = it->second.black_override;
    if ((std::isnan(b) && std::isnan(options.black_level_dn)) || b == options.black_level_dn)
      return it->second;
  }
  ReadOptions all = options;
  all.row_begin = 0;
  all.row_end = -1;
  all.cache = nullptr;
  all.response = nullptr;
  all.exposure_s = std::numeric_limits<double>::quiet_NaN();
  all.white_level_dn = std::numeric_limits<double>::quiet_NaN();
  Image full = read_image(path, all);
  ++decodes_;
  if (!full.meta.white_level_stated && !std::isfinite(options.white_level_dn)) {
    // The level from this one decode's histogram (white_level.h), as white_level_of_file would.
    const double full_scale = full.meta.white_level_dn;
    std::vector<std::uint64_t> counts(static_cast<std::size_t>(std::max(0.0, full_scale)) + 1, 0);
    const double black = full.meta.black_level_dn;
    for (float v : full.data) {
      const double code = std::nearbyint(v + black);
      if (code >= 0 && code < static_cast<double>(counts.size())) ++counts[static_cast<std::size_t>(code)];
    }
    const double level = white_level_from_histogram(counts);
    if (std::isfinite(level)) full.meta.white_level_dn = level;
    full.meta.white_level_stated = true;
  }
  Entry e;
  e.black_override = options.black_level_dn;
  e.header.width = full.width;
  e.header.height = full.height;
  e.header.channels = full.channels;
  e.header.meta = full.meta;
  e.header.band_readable = false;
  for (const auto& [b0, b1] : bands_) {
    const int begin = std::clamp(b0, 0, full.height), end = std::clamp(b1, 0, full.height);
    if (begin >= end) continue;
    Image band(full.width, end - begin, full.channels);
    band.meta = full.meta;
    band.meta.row_offset = begin;
    std::copy(full.row(begin), full.row(begin) + std::size_t(end - begin) * full.width * full.channels,
              band.data.begin());
    e.bands.push_back(std::move(band));
  }
  return entries_[key] = std::move(e);
}

ImageHeader BandCache::header(const fs::path& path, const ReadOptions& options) {
  ImageHeader h = fill(path, options).header;
  apply_overrides(h.meta, options);
  return h;
}

bool BandCache::read(const fs::path& path, const ReadOptions& options, Image* out) {
  const Entry& e = fill(path, options);
  const int begin = options.row_begin, end = options.row_end < 0 ? e.header.height : options.row_end;
  for (const Image& band : e.bands) {
    const int b0 = band.meta.row_offset, b1 = b0 + band.height;
    if (begin < b0 || end > b1 || begin >= end) continue;
    Image im(band.width, end - begin, band.channels);
    im.meta = band.meta;
    im.meta.row_offset = begin;
    std::copy(band.row(begin - b0),
              band.row(begin - b0) + std::size_t(end - begin) * band.width * band.channels, im.data.begin());
    apply_overrides(im.meta, options);
    *out = std::move(im);
    return true;
  }
  return false;
}

}  // namespace photogonio::imaging
