#include "photogonio/measure/strip_rows.h"

#include "photogonio/imaging/band_cache.h"
#include "photogonio/imaging/white_level.h"

#include <cmath>
#include <limits>

namespace photogonio::measure {

std::vector<double> band_column_mean(const imaging::HdrResult& hdr) {
  const imaging::Image& im = hdr.radiance;
  std::vector<double> out(static_cast<std::size_t>(std::max(im.width, 0)), 0.0);
  const double n = static_cast<double>(im.height) * im.channels;
  for (int x = 0; x < im.width; ++x) {
    double sum = 0.0;
    bool saturated = false;
    for (int y = 0; y < im.height; ++y)
      for (int c = 0; c < im.channels; ++c) {
        const std::size_t i = im.index(x, y, c);
        if (!hdr.flags.empty() && (hdr.flags[i] & imaging::kHdrSaturated)) saturated = true;
        sum += im.data[i];
      }
    out[static_cast<std::size_t>(x)] =
        saturated || !(n > 0.0) ? std::numeric_limits<double>::quiet_NaN() : sum / n;
  }
  return out;
}

imaging::HdrOptions hdr_options(const Manifest& m) {
  imaging::HdrOptions h;
  h.noise.gain_e_per_dn = m.sensor.gain_e_per_dn;
  h.noise.read_noise_dn = m.sensor.read_noise_dn;
  h.saturation_fraction = m.sensor.saturation_fraction;
  h.saturation_dn = m.sensor.saturation_dn;
  h.underexposed_dn = m.sensor.underexposed_dn;
  return h;
}

void add_unstated_white_level(const std::filesystem::path& file, const imaging::ImageHeader& header,
                              const Manifest& m, const imaging::ReadOptions& read, WhiteLevels* levels) {
  if (levels->count(file)) return;
  const double level = imaging::unstated_white_level(file, header, m.sensor.saturation_dn, read);
  if (std::isfinite(level)) (*levels)[file] = level;
}

std::vector<imaging::BracketFile> bracket_files(const LightCapture& cap, const Manifest& m,
                                                const WhiteLevels* white_levels) {
  std::vector<imaging::BracketFile> files;
  for (std::size_t k = 0; k < cap.images.size(); ++k) {
    const auto& im = cap.images[k];
    double white = std::numeric_limits<double>::quiet_NaN();
    if (white_levels)
      if (const auto w = white_levels->find(im.file); w != white_levels->end()) white = w->second;
    files.push_back({im.file, im.exposure_s, im.dark, m.path.string(), im.line,
                     "lights[" + cap.id + "].images[" + std::to_string(k) + "].dark", white});
  }
  return files;
}

std::vector<LightStripRows> read_strip_rows(const Manifest& m, int chunk_rows, imaging::BandCache* cache) {
  const imaging::HdrOptions h = hdr_options(m);
  std::vector<LightStripRows> out;
  // Files OpenCV or LibRaw decode are decoded once for both bands (imaging/band_cache.h).
  imaging::BandCache own(
      {{m.sample_rows.begin, m.sample_rows.end}, {m.reference_rows.begin, m.reference_rows.end}});
  if (!cache) cache = &own;
  for (const LightCapture& cap : m.lights) {
    imaging::ReadOptions read;
    if (m.response) read.response = &*m.response;
    read.cache = cache;
    // Each file's white level once, for both bands.
    WhiteLevels white_levels;
    for (const auto& im : cap.images)
      add_unstated_white_level(im.file, imaging::read_image_header(im.file, read), m, read, &white_levels);
    const std::vector<imaging::BracketFile> files = bracket_files(cap, m, &white_levels);
    LightStripRows r;
    r.light_id = cap.id;
    for (const auto* band : {&m.sample_rows, &m.reference_rows}) {
      read.row_begin = band->begin;
      read.row_end = band->end;
      const auto mean = band_column_mean(imaging::merge_linear_files(files, h, read, chunk_rows));
      (band == &m.sample_rows ? r.sample : r.reference) = mean;
    }
    out.push_back(std::move(r));
    for (const auto& im : cap.images) cache->drop(im.file);  // its dark frames serve other lights
  }
  return out;
}

}  // namespace photogonio::measure
