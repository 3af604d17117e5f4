// OpenEXR header without the pixels (exr_header.h).
#include "photogonio/imaging/exr_header.h"

#include <cstdint>
#include <cstring>
#include <fstream>

namespace photogonio::imaging::detail {

namespace {

std::int32_t le32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return static_cast<std::int32_t>(v);
}

// A null-terminated string of at most `max` characters; false at the end of the file.
bool read_name(std::istream& in, std::string* s, std::size_t max) {
  s->clear();
  for (char c; in.get(c);) {
    if (c == '\0') return true;
    if (s->size() >= max) return false;
    s->push_back(c);
  }
  return false;
}

}  // namespace

std::optional<ExrHeader> read_exr_header(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8];
  if (!in.read(head, 8)) return std::nullopt;
  if (static_cast<unsigned char>(head[0]) != 0x76 || static_cast<unsigned char>(head[1]) != 0x2F ||
      static_cast<unsigned char>(head[2]) != 0x31 || static_cast<unsigned char>(head[3]) != 0x01)
    return std::nullopt;
  const std::uint32_t version = static_cast<std::uint32_t>(le32(head + 4));
  if ((version & 0xFF) != 2) return std::nullopt;
  ExrHeader h;
  h.single_part = (version & 0x1800) == 0;  // bit 11: deep data, bit 12: multi-part
  const std::size_t max_name = (version & 0x400) ? 255 : 31;
  bool have_window = false, have_channels = false;
  for (;;) {
    std::string name, type;
    if (!read_name(in, &name, max_name)) return std::nullopt;
    if (name.empty()) break;  // the end of the header
    if (!read_name(in, &type, max_name)) return std::nullopt;
    char size_bytes[4];
    if (!in.read(size_bytes, 4)) return std::nullopt;
    const std::int32_t size = le32(size_bytes);
    if (size < 0 || size > (1 << 24)) return std::nullopt;
    std::string value(static_cast<std::size_t>(size), '\0');
    if (!in.read(value.data(), size)) return std::nullopt;
    if (name == "dataWindow" && type == "box2i" && size == 16) {
      const std::int32_t x0 = le32(value.data()), y0 = le32(value.data() + 4);
      const std::int32_t x1 = le32(value.data() + 8), y1 = le32(value.data() + 12);
      if (x1 < x0 || y1 < y0) return std::nullopt;
      h.width = x1 - x0 + 1;
      h.height = y1 - y0 + 1;
      have_window = true;
    } else if (name == "channels" && type == "chlist") {
      std::size_t at = 0;
      while (at < value.size() && value[at] != '\0') {
        const std::size_t end = value.find('\0', at);
        if (end == std::string::npos || end + 17 > value.size()) return std::nullopt;
        h.channels.push_back(value.substr(at, end - at));
        const std::int32_t pixel_type = le32(value.data() + end + 1);  // 0 UINT, 1 HALF, 2 FLOAT
        const std::int32_t xs = le32(value.data() + end + 9), ys = le32(value.data() + end + 13);
        h.all_float = h.all_float && (pixel_type == 1 || pixel_type == 2);
        h.subsampled = h.subsampled || xs != 1 || ys != 1;
        at = end + 17;
      }
      have_channels = true;
    }
  }
  if (!have_window || !have_channels) return std::nullopt;
  return h;
}

}  // namespace photogonio::imaging::detail
