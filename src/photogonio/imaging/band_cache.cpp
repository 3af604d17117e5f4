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

std::string BandCache::key(const fs::path& path) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? path.string() : c.string();
}

Image BandCache::decode_whole(const fs::path& path, const ReadOptions& options) {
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
    const double level = white_level_of_image(full);
    if (std::isfinite(level)) full.meta.white_level_dn = level;
    full.meta.white_level_stated = true;
  }
  return full;
}

void BandCache::copy_bands(Entry& e, const Image& full, const std::vector<std::pair<int, int>>& bands) {
  for (const auto& [b0, b1] : bands) {
    const int begin = std::clamp(b0, 0, full.height), end = std::clamp(b1, 0, full.height);
    if (begin >= end) continue;
    Image band(full.width, end - begin, full.channels);
    band.meta = full.meta;
    band.meta.row_offset = begin;
    std::copy(full.row(begin), full.row(begin) + std::size_t(end - begin) * full.width * full.channels,
              band.data.begin());
    e.bands.push_back(std::move(band));
  }
}

BandCache::Entry& BandCache::store(const fs::path& path, const ReadOptions& options, const Image& full) {
  Entry e;
  e.black_override = options.black_level_dn;
  e.header.width = full.width;
  e.header.height = full.height;
  e.header.channels = full.channels;
  e.header.meta = full.meta;
  e.header.band_readable = false;
  copy_bands(e, full, bands_);
  return entries_[key(path)] = std::move(e);
}

BandCache::Entry& BandCache::fill(const fs::path& path, const ReadOptions& options) {
  if (auto it = entries_.find(key(path)); it != entries_.end()) {
    const double b = it->second.black_override;
    if ((std::isnan(b) && std::isnan(options.black_level_dn)) || b == options.black_level_dn)
      return it->second;
  }
  return store(path, options, decode_whole(path, options));
}

Image BandCache::decode(const fs::path& path, const ReadOptions& options) {
  Image full = decode_whole(path, options);
  store(path, options, full);
  apply_overrides(full.meta, options);
  return full;
}

void BandCache::keep(const fs::path& path, const Image& image,
                     const std::vector<std::pair<int, int>>& bands) {
  const auto it = entries_.find(key(path));
  if (it != entries_.end()) copy_bands(it->second, image, bands);
}

ImageHeader BandCache::header(const fs::path& path, const ReadOptions& options) {
  ImageHeader h = fill(path, options).header;
  apply_overrides(h.meta, options);
  return h;
}

bool BandCache::read(const fs::path& path, const ReadOptions& options, Image* out) {
  const Entry* found = &fill(path, options);
  const int begin = options.row_begin, end = options.row_end < 0 ? found->header.height : options.row_end;
  const auto inside = [&](const std::vector<std::pair<int, int>>& bands) {
    for (const auto& [b0, b1] : bands)
      if (begin >= b0 && end <= b1 && begin < end) return true;
    return false;
  };
  std::vector<std::pair<int, int>> held;
  for (const Image& band : found->bands)
    held.emplace_back(band.meta.row_offset, band.meta.row_offset + band.height);
  // A file decoded before its bands were set (decode()) that holds not these rows: decoded again,
  // keeping the bands now set.
  if (!inside(held) && inside(bands_)) found = &store(path, options, decode_whole(path, options));
  const Entry& e = *found;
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
