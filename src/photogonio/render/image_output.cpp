#include "photogonio/render/image_output.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/imaging/codecs.h"

namespace photogonio::render {

namespace {
std::string to_string(const std::vector<uchar>& buf) { return {buf.begin(), buf.end()}; }
}  // namespace

std::string encode_png(int width, int height, int channels, const std::vector<std::uint8_t>& rgb) {
  cv::Mat m(height, width, channels == 1 ? CV_8UC1 : CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat bgr;
  if (channels == 3)
    cv::cvtColor(m, bgr, cv::COLOR_RGB2BGR);
  else
    bgr = m;
  std::vector<uchar> buf;
  if (!imaging::codecs::encode(".png", bgr, buf)) throw ComputeError("PNG encoding failed");
  return to_string(buf);
}

bool have_exr_writer() { return imaging::codecs::have_writer(".exr"); }

std::string encode_linear(int width, int height, int channels, const std::vector<float>& rgb,
                          std::string& extension) {
  cv::Mat m(height, width, channels == 1 ? CV_32FC1 : CV_32FC3, const_cast<float*>(rgb.data()));
  cv::Mat bgr;
  if (channels == 3)
    cv::cvtColor(m, bgr, cv::COLOR_RGB2BGR);
  else
    bgr = m.clone();
  extension = have_exr_writer() ? ".exr" : ".pfm";
  std::vector<uchar> buf;
  std::vector<int> params;
  if (extension == ".exr") params = {cv::IMWRITE_EXR_TYPE, cv::IMWRITE_EXR_TYPE_FLOAT};
  if (!imaging::codecs::encode(extension, bgr, buf, params))
    throw ComputeError("linear image encoding failed (" + extension + ")");
  return to_string(buf);
}

WrittenRender render_output_paths(const std::filesystem::path& out_png) {
  WrittenRender w;
  w.png = out_png;
  w.linear = out_png;
  w.linear.replace_extension(have_exr_writer() ? ".exr" : ".pfm");
  w.json = out_png;
  w.json.replace_extension(".json");
  return w;
}

WrittenRender write_render(const std::filesystem::path& out_png, const RenderImage& img,
                           const ColourTransform& colour, const DisplayOptions& display,
                           nlohmann::json metadata) {
  const int k = colour.output_channels();
  const auto linear = to_output_space(img, colour);
  const auto srgb8 = to_srgb8(linear, k, display.exposure, display.tone_map);
  const std::string png = encode_png(img.width, img.height, k, srgb8);
  std::string ext;
  const std::string lin = encode_linear(img.width, img.height, k, linear, ext);
  WrittenRender w = render_output_paths(out_png);
  metadata["colour"] = colour.to_json();
  metadata["display"] = {{"exposure", display.exposure},
                         {"tone_map", std::string(enum_name(display.tone_map))},
                         {"png", "8-bit sRGB (IEC 61966-2-1 transfer function)"}};
  metadata["files"] = {{"png", w.png.filename().string()},
                       {"linear", w.linear.filename().string()},
                       {"linear_format", ext == ".exr" ? "OpenEXR 32-bit float, linear, output colour space"
                                                       : "PFM 32-bit float, linear, output colour space"}};
  metadata["size"] = {img.width, img.height};
  metadata["samples_per_pixel"] = img.samples_per_pixel;
  metadata["time_s"] = img.time_s;
  write_text_atomic(w.linear, lin);
  write_text_atomic(w.png, png);
  write_json_atomic(w.json, metadata);
  return w;
}

}  // namespace photogonio::render
