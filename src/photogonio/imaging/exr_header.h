#pragma once
// The header of an OpenEXR file, read without decoding its pixels (internal): the data window's
// size and the channels, as far as read_image_header needs them to describe the image OpenCV
// will decode (OpenEXR file layout: magic, version, attributes until an empty name; the
// "channels" attribute a chlist, "dataWindow" a box2i).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace photogonio::imaging::detail {

struct ExrHeader {
  int width = 0, height = 0;
  std::vector<std::string> channels;  // channel names, as stored (sorted by the file)
  bool all_float = true;              // every channel HALF or FLOAT (none UINT)
  bool subsampled = false;            // a channel with x or y sampling other than 1
  bool single_part = true;            // neither multi-part nor deep data
};

// The header, or nullopt when the file is not an OpenEXR file photogonio can describe without
// decoding (then the caller decodes it).
std::optional<ExrHeader> read_exr_header(const std::filesystem::path& path);

}  // namespace photogonio::imaging::detail
