#include "photogonio/imaging/codecs.h"

#include <stdexcept>

#include "photogonio/core/plugin.h"
#include "photogonio/imaging/codec_table.h"

namespace photogonio::imaging::codecs {

namespace {

const detail::CodecTable& table() {
  static const detail::CodecTable* const t = [] {
    using Entry = const detail::CodecTable* (*)();
    const auto entry = reinterpret_cast<Entry>(plugin_symbol(
        "codecs", "reading and writing PNG, JPEG, EXR and other images", detail::kCodecTableSymbol));
    const detail::CodecTable* loaded = entry();
    if (loaded == nullptr || loaded->version != detail::kCodecTableVersion)
      throw std::runtime_error("the plugin libphotogonio_codecs.so belongs to another version of photogonio");
    return loaded;
  }();
  return *t;
}

}  // namespace

cv::Mat read(const std::string& path, int flags) { return table().read(path, flags); }

cv::Mat decode(const std::vector<unsigned char>& bytes, int flags) { return table().decode(bytes, flags); }

bool encode(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& out,
            const std::vector<int>& params) {
  return table().encode(extension, image, out, params);
}

bool have_writer(const std::string& extension) { return table().have_writer(extension); }

}  // namespace photogonio::imaging::codecs
