#include "photogonio/imaging/dark.h"

#include <cmath>

#include "photogonio/core/error.h"

namespace photogonio::imaging {

namespace {

std::string frame_shape(const Image& i) {
  return std::to_string(i.width) + "x" + std::to_string(i.height) + "x" + std::to_string(i.channels) +
         " (rows from " + std::to_string(i.meta.row_offset) + ")";
}

void require_same(const Image& a, const Image& b, const std::string& what) {
  if (!a.same_shape(b) || a.meta.row_offset != b.meta.row_offset)
    throw InputError(
        b.meta.source, 0, what,
        "is " + frame_shape(b) + " but '" + a.meta.source + "' is " + frame_shape(a) + ": sizes differ");
}

}  // namespace

Image average_frames(const std::vector<Image>& frames) {
  if (frames.empty()) throw InputError("", 0, "dark", "no frames to average");
  if (frames.size() == 1) return frames.front();
  Image out = frames.front();
  for (std::size_t k = 1; k < frames.size(); ++k) {
    require_same(frames.front(), frames[k], "dark");
    for (std::size_t i = 0; i < out.data.size(); ++i) out.data[i] += frames[k].data[i];
  }
  const float inv = 1.0f / static_cast<float>(frames.size());
  for (float& v : out.data) v *= inv;
  out.meta.source = frames.front().meta.source + " (mean of " + std::to_string(frames.size()) + " frames)";
  return out;
}

Image read_dark_frames(const std::vector<std::filesystem::path>& paths, const ReadOptions& options) {
  if (paths.empty()) throw InputError("", 0, "dark", "no dark frame given");
  for (const auto& p : paths) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
      throw InputError(p.string(), 0, "dark", "dark frame file not found");
  }
  std::vector<Image> frames;
  frames.reserve(paths.size());
  for (const auto& p : paths) frames.push_back(read_image(p, options));
  return average_frames(frames);
}

void subtract_dark(Image& image, const Image& dark) {
  require_same(image, dark, "dark");
  for (std::size_t i = 0; i < image.data.size(); ++i) image.data[i] -= dark.data[i];
}

std::vector<std::uint8_t> exposure_mask(const Image& image, const MaskOptions& options) {
  const double sat =
      std::isfinite(options.saturation_dn) ? options.saturation_dn : image.meta.saturation_dn();
  if (!std::isfinite(sat))
    throw InputError(image.meta.source, 0, "sensor.saturation_dn",
                     "the saturation level is unknown (the file records none, as float images do); "
                     "state it as [sensor] saturation_dn");
  const float sat_threshold = static_cast<float>(options.saturation_fraction * sat);
  const float floor = static_cast<float>(options.underexposed_dn);
  std::vector<std::uint8_t> mask(image.data.size(), 0);
  for (std::size_t i = 0; i < image.data.size(); ++i) {
    const float v = image.data[i];
    if (v >= sat_threshold) mask[i] |= kMaskSaturated;
    if (v < floor) mask[i] |= kMaskUnderexposed;
  }
  return mask;
}

}  // namespace photogonio::imaging
