#include "photogonio/measure/manifest_writer.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "photogonio/core/csv.h"

namespace photogonio::measure {

namespace fs = std::filesystem;

namespace {

std::string relative_to(const fs::path& file, const fs::path& dir) {
  const fs::path a = fs::weakly_canonical(fs::absolute(file));
  const fs::path d = fs::weakly_canonical(fs::absolute(dir.empty() ? fs::path(".") : dir));
  const fs::path r = a.lexically_relative(d);
  return (r.empty() ? a : r).generic_string();
}

std::string rows(const RowBand& b) {
  return "[" + std::to_string(b.begin) + ", " + std::to_string(b.end) + "]";
}

}  // namespace

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string manifest_text(const ManifestDraft& d, const fs::path& dir) {
  std::ostringstream o;
  for (const auto& line : d.comment) o << (line.empty() ? "#" : "# " + line) << "\n";
  o << "\n";
  o << "format = \"photogonio-capture-1\"\n";
  o << "setup = " << toml_string(relative_to(d.setup, dir)) << "\n";
  o << "camera = " << toml_string(d.camera) << (d.camera_note.empty() ? "" : "  # " + d.camera_note) << "\n";
  o << "light_spd = " << toml_string(d.light_spd) << "\n";
  o << "\n[regions]\n";
  o << "sample_rows = " << rows(d.sample_rows) << "\n";
  o << "reference_rows = " << rows(d.reference_rows) << "\n";
  o << "columns = [" << d.column_begin << ", " << d.column_end << "]\n";
  o << "\n[reference]\n";
  o << "type = \"white-on-cylinder\"\n";
  o << "radiance_factor = "
    << (d.radiance_factor_file.empty() ? format_number(d.radiance_factor)
                                       : toml_string(relative_to(d.radiance_factor_file, dir)))
    << (d.radiance_factor_note.empty() ? "" : "  # " + d.radiance_factor_note) << "\n";
  if (std::isfinite(d.saturation_dn)) {
    o << "\n[sensor]\n";
    o << "saturation_dn = " << format_number(d.saturation_dn)
      << (d.saturation_note.empty() ? "" : "  # " + d.saturation_note) << "\n";
  }
  for (const auto& l : d.lights) {
    o << "\n[[lights]]\n";
    o << "id = " << toml_string(l.id) << "\n";
    for (const auto& im : l.images) {
      o << "  [[lights.images]]\n";
      o << "  file = " << toml_string(relative_to(im.file, dir)) << "\n";
      o << "  exposure_s = " << format_number(im.exposure_s) << "\n";
      o << "  dark = [";
      for (std::size_t i = 0; i < im.dark.size(); ++i)
        o << (i ? ", " : "") << toml_string(relative_to(im.dark[i], dir));
      o << "]\n";
    }
  }
  return o.str();
}

}  // namespace photogonio::measure
