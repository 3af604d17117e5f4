// The floor of scripts/bench-capture: reads each image file named on the command line fully
// once (imaging::read_image, every row decoded and converted to float) and drops it; prints the
// number of samples read. With --convert FOLDER EXT it writes each file again through OpenCV in
// another format instead (float EXR: black-subtracted DN; .tiff: deflate-compressed 16-bit), so
// that the bench can time the formats OpenCV decodes.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "photogonio/core/error.h"
#include "photogonio/imaging/image_io.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  try {
    int first = 1;
    std::string folder, ext;
    if (argc > 3 && std::strcmp(argv[1], "--convert") == 0) {
      folder = argv[2];
      ext = argv[3];
      first = 4;
    }
    std::size_t samples = 0;
    for (int i = first; i < argc; ++i) {
      const photogonio::imaging::Image im = photogonio::imaging::read_image(argv[i]);
      samples += im.sample_count();
      if (folder.empty()) continue;
      const int ch = im.channels;
      cv::Mat m(im.height, im.width, CV_MAKETYPE(ext == ".exr" ? CV_32F : CV_16U, ch));
      for (int y = 0; y < im.height; ++y) {
        const float* src = im.row(y);
        for (int x = 0; x < im.width; ++x)
          for (int c = 0; c < ch; ++c) {
            const int sc = ch >= 3 && c < 3 ? 2 - c : c;  // OpenCV wants BGR
            const float v = src[x * ch + sc];
            if (ext == ".exr")
              m.ptr<float>(y)[x * ch + c] = v;
            else
              m.ptr<std::uint16_t>(y)[x * ch + c] = static_cast<std::uint16_t>(
                  std::clamp(v + static_cast<float>(im.meta.black_level_dn), 0.0f, 65535.0f));
          }
      }
      fs::path out = fs::path(folder) / fs::path(argv[i]).filename();
      out.replace_extension(ext);
      const std::vector<int> params =
          ext == ".exr" ? std::vector<int>{} : std::vector<int>{cv::IMWRITE_TIFF_COMPRESSION, 8};
      if (!cv::imwrite(out.string(), m, params))
        throw photogonio::InputError(out.string() + ": cannot write");
    }
    std::printf("%zu samples\n", samples);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_read_images: %s\n", e.what());
    return 2;
  }
}
