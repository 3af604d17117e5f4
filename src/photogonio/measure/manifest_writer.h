#pragma once
// A capture manifest as text (the format of docs/measure.md, read by load_manifest), written
// for a person to read and edit: a comment block at the top, then the fields, every path
// relative to the manifest's folder.
#include <filesystem>
#include <string>
#include <vector>

#include "photogonio/measure/manifest.h"

namespace photogonio::measure {

struct ManifestImageEntry {
  std::filesystem::path file;
  double exposure_s = 0.0;
  std::vector<std::filesystem::path> dark;
};

struct ManifestLightEntry {
  std::string id;
  std::vector<ManifestImageEntry> images;
};

struct ManifestDraft {
  std::vector<std::string> comment;  // lines of the comment block (without "# ")
  std::filesystem::path setup;
  std::string camera = "rgb";  // "rgb" | "generic" | an SSF CSV
  std::string camera_note;     // a comment after the camera field ("" for none)
  std::string light_spd = "A";
  RowBand sample_rows, reference_rows;
  int column_begin = 0, column_end = 0;
  // [reference] radiance_factor: a number, or a spectrum file (radiance_factor_file non-empty).
  double radiance_factor = 1.0;
  std::filesystem::path radiance_factor_file;
  std::string radiance_factor_note;
  double saturation_dn = std::numeric_limits<double>::quiet_NaN();  // [sensor] when finite
  std::string saturation_note;
  std::vector<ManifestLightEntry> lights;
};

// The manifest's text; paths are written relative to `manifest_dir` (forward slashes).
std::string manifest_text(const ManifestDraft& draft, const std::filesystem::path& manifest_dir);

// A TOML basic string literal ("…" with \\, \" and control characters escaped).
std::string toml_string(const std::string& s);

}  // namespace photogonio::measure
