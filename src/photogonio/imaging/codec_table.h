#pragma once
// The interface of the image-codec plugin (libphotogonio_codecs.so, core/plugin.h): OpenCV's
// imgcodecs behind a table of functions, so that only a command that reads or writes a PNG,
// JPEG, EXR, HDR, PFM or PNM file loads it. The plugin and the library are built together;
// kCodecTableVersion guards against a plugin from another build.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace photogonio::imaging::detail {

inline constexpr int kCodecTableVersion = 1;
inline constexpr const char* kCodecTableSymbol = "photogonio_codec_table";

struct CodecTable {
  int version;
  // cv::imread(path, flags).
  cv::Mat (*read)(const std::string& path, int flags);
  // cv::imdecode(bytes, flags).
  cv::Mat (*decode)(const std::vector<unsigned char>& bytes, int flags);
  // cv::imencode(extension, image, out, params).
  bool (*encode)(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& out,
                 const std::vector<int>& params);
  // cv::haveImageWriter(extension).
  bool (*have_writer)(const std::string& extension);
};

}  // namespace photogonio::imaging::detail
