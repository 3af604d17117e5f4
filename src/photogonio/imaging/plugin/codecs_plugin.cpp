// The image-codec plugin libphotogonio_codecs.so (imaging/codec_table.h): OpenCV's imgcodecs.
#include <opencv2/imgcodecs.hpp>

#include "photogonio/imaging/codec_table.h"

namespace {

cv::Mat read(const std::string& path, int flags) { return cv::imread(path, flags); }

cv::Mat decode(const std::vector<unsigned char>& bytes, int flags) { return cv::imdecode(bytes, flags); }

bool encode(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& out,
            const std::vector<int>& params) {
  return cv::imencode(extension, image, out, params);
}

bool have_writer(const std::string& extension) { return cv::haveImageWriter(extension); }

}  // namespace

extern "C" __attribute__((visibility("default"))) const photogonio::imaging::detail::CodecTable*
photogonio_codec_table() {
  static const photogonio::imaging::detail::CodecTable table{photogonio::imaging::detail::kCodecTableVersion,
                                                             read, decode, encode, have_writer};
  return &table;
}
