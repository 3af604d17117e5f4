#include "photogonio/measure/capture_scan.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/measure/manifest.h"

namespace photogonio::measure {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The files a path stands for: itself, or a folder's image files (not recursive), sorted.
std::vector<fs::path> expand(const fs::path& p, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(p)) {
      if (!entry.is_regular_file()) continue;
      const std::string name = entry.path().filename().string();
      if (name.empty() || name[0] == '.') continue;
      if (is_image_extension(lower(entry.path().extension().string()))) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(p.string(), 0, "", "the folder holds no image files (" + what + ")");
    return files;
  }
  if (!fs::is_regular_file(p, ec))
    throw InputError(p.string(), 0, "", "no such file or folder (" + what + ")");
  return {p};
}

std::string canonical_key(const fs::path& p) { return fs::weakly_canonical(fs::absolute(p)).string(); }

bool same_exposure(double a, double b) { return std::abs(a - b) <= kExposureTolerance * std::max(a, b); }

ScannedImage read_scanned(const fs::path& file, const ScanOptions& options, const geometry::Setup& setup) {
  imaging::ReadOptions ro;
  ro.raw = options.raw;
  ScannedImage s;
  s.file = file;
  s.header = imaging::read_image_header(file, ro);
  const auto& cam = setup.camera;
  if (s.header.width != cam.width_px || s.header.height != cam.height_px)
    throw InputError(file.string(), 0, "",
                     "the image is " + std::to_string(s.header.width) + " x " +
                         std::to_string(s.header.height) + " pixels; the setup's camera is " +
                         std::to_string(cam.width_px) + " x " + std::to_string(cam.height_px));
  s.exposure_s = s.header.meta.exposure_s;
  return s;
}

// Grouping CSV: file → (light id, exposure_s or NaN), keyed by canonical path. The light id
// "dark" marks a dark frame (its exposure_s for a file that records none).
constexpr const char* kDarkLightId = "dark";
struct CsvEntry {
  std::string light;
  double exposure_s = std::numeric_limits<double>::quiet_NaN();
  long line = 0;
  bool used = false;
};

std::map<std::string, CsvEntry> read_grouping(const fs::path& csv_path, const geometry::Setup& setup) {
  const CsvTable t = read_csv(csv_path);
  const std::size_t file_col = t.column_index("file");
  const std::size_t light_col = t.column_index("light_id");
  const bool has_exposure = t.has_column("exposure_s");
  std::map<std::string, CsvEntry> out;
  for (std::size_t i = 0; i < t.row_count(); ++i) {
    const long line = t.row_line[i];
    const std::string& file = t.text(i, file_col);
    if (file.empty()) throw InputError(csv_path.string(), line, "file", "empty");
    CsvEntry e;
    e.light = t.text(i, light_col);
    e.line = line;
    bool known = e.light == kDarkLightId;  // a dark frame (unless a light of the setup has that id)
    for (const auto& l : setup.lights) known = known || l.id == e.light;
    if (!known)
      throw InputError(csv_path.string(), line, "light_id",
                       "'" + e.light + "' is not a light of the setup (nor \"" + kDarkLightId +
                           "\", which marks a dark frame)");
    if (has_exposure && !t.text(i, t.column_index("exposure_s")).empty()) {
      e.exposure_s = t.number(i, "exposure_s");
      if (!(e.exposure_s > 0.0)) throw InputError(csv_path.string(), line, "exposure_s", "must be positive");
    }
    fs::path p(file);
    if (p.is_relative()) p = csv_path.parent_path() / p;
    if (!out.emplace(canonical_key(p), e).second)
      throw InputError(csv_path.string(), line, "file", "'" + file + "' is listed twice");
  }
  if (out.empty()) throw InputError(csv_path.string(), 0, "", "no rows: one row per photograph");
  return out;
}

}  // namespace

bool is_image_extension(const std::string& e) {
  static const std::set<std::string> known{".tif", ".tiff", ".exr", ".png", ".jpg", ".jpeg",
                                           // camera raw formats LibRaw reads
                                           ".3fr", ".ari", ".arw", ".bay", ".cr2", ".cr3", ".crw", ".dcr",
                                           ".dng", ".erf", ".fff", ".iiq", ".k25", ".kdc", ".mef", ".mos",
                                           ".mrw", ".nef", ".nrw", ".orf", ".pef", ".raf", ".raw", ".rw2",
                                           ".rwl", ".sr2", ".srf", ".srw", ".x3f"};
  return known.count(e) > 0;
}

bool is_dark_name(const fs::path& file) { return lower(file.filename().string()).rfind("dark", 0) == 0; }

std::string light_in_name(const std::string& stem, const geometry::Setup& setup, const fs::path& file) {
  std::vector<std::string> found;
  for (const auto& light : setup.lights) {
    const std::string& id = light.id;
    if (id.empty()) continue;
    for (std::size_t pos = stem.find(id); pos != std::string::npos; pos = stem.find(id, pos + 1)) {
      const std::size_t end = pos + id.size();
      const bool before_ok = pos == 0 || !is_alnum(stem[pos - 1]) || !is_alnum(id.front());
      bool after_ok = end == stem.size() || !is_alnum(stem[end]) || !is_alnum(id.back());
      if (after_ok && end < stem.size() && stem[end] == '.' && end + 1 < stem.size() &&
          is_digit(stem[end + 1]) && is_digit(id.back()))
        after_ok = false;
      if (before_ok && after_ok) {
        found.push_back(id);
        break;
      }
    }
  }
  if (found.size() > 1)
    throw InputError(file.string(), 0, "",
                     "the file name names two lights of the setup ('" + found[0] + "' and '" + found[1] +
                         "'): group the images with --lights-from CSV");
  return found.empty() ? std::string() : found[0];
}

CaptureScan scan_capture(const ScanOptions& options, const geometry::Setup& setup) {
  if (options.photos.empty()) throw InputError("PHOTO", 0, "", "no photographs given");
  const bool by_name = options.lights_from.empty() || options.lights_from == "name";
  std::map<std::string, CsvEntry> csv;
  if (!by_name) csv = read_grouping(options.lights_from, setup);

  // Every file once, photographs and dark frames apart.
  std::vector<fs::path> photo_files, dark_files;
  std::set<std::string> seen;
  for (const auto& e : options.exclude) seen.insert(canonical_key(e));
  auto add = [&](const fs::path& f, bool dark) {
    if (!seen.insert(canonical_key(f)).second) return;
    (dark ? dark_files : photo_files).push_back(f);
  };
  const auto csv_dark = [&](const fs::path& f) {
    const auto it = csv.find(canonical_key(f));
    if (it == csv.end() || it->second.light != kDarkLightId) return false;
    for (const auto& l : setup.lights)
      if (l.id == kDarkLightId) return false;
    return true;
  };
  for (const auto& p : options.photos)
    for (const auto& f : expand(p, "PHOTO"))
      add(f, csv_dark(f) || (is_dark_name(f) && !csv.count(canonical_key(f))));
  for (const auto& p : options.darks)
    for (const auto& f : expand(p, "--dark")) add(f, true);

  CaptureScan scan;
  scan.grouping = by_name ? "name" : options.lights_from;
  for (const auto& f : dark_files) {
    ScannedImage d = read_scanned(f, options, setup);
    if (const auto it = csv.find(canonical_key(f)); it != csv.end() && csv_dark(f)) {
      it->second.used = true;
      const double stated = it->second.exposure_s;
      if (std::isfinite(stated)) {
        if (!(d.exposure_s > 0.0)) {
          d.exposure_s = stated;
          d.exposure_from_csv = true;
        } else if (!same_exposure(stated, d.exposure_s)) {
          throw InputError(options.lights_from, it->second.line, "exposure_s",
                           "states " + format_number(stated) + " s for the dark frame " + f.string() +
                               ", whose file records " + format_number(d.exposure_s) + " s");
        }
      }
    }
    if (!(d.exposure_s > 0.0))
      throw InputError(f.string(), 0, "exposure_s",
                       "the dark frame records no exposure time (dark frames are matched to images by it; "
                       "give it in a --lights-from CSV row: file,dark,exposure_s)");
    scan.darks.push_back(std::move(d));
  }
  std::sort(scan.darks.begin(), scan.darks.end(),
            [](const ScannedImage& a, const ScannedImage& b) { return a.exposure_s < b.exposure_s; });

  std::map<std::string, std::vector<ScannedImage>> by_light;
  for (const auto& f : photo_files) {
    ScannedImage s = read_scanned(f, options, setup);
    std::string light;
    if (by_name) {
      light = light_in_name(f.stem().string(), setup, f);
      if (light.empty()) {
        std::string ids;
        for (const auto& l : setup.lights) ids += (ids.empty() ? "" : ", ") + l.id;
        throw InputError(f.string(), 0, "",
                         "the file name names no light of the setup (" + ids +
                             "): rename it, or group the images with --lights-from CSV");
      }
    } else {
      auto it = csv.find(canonical_key(f));
      if (it == csv.end())
        throw InputError(f.string(), 0, "",
                         "the image is not listed in " + options.lights_from + " (no light)");
      it->second.used = true;
      light = it->second.light;
      const double stated = it->second.exposure_s;
      if (std::isfinite(stated)) {
        if (!(s.exposure_s > 0.0)) {
          s.exposure_s = stated;
          s.exposure_from_csv = true;
        } else if (!same_exposure(stated, s.exposure_s)) {
          throw InputError(options.lights_from, it->second.line, "exposure_s",
                           "states " + format_number(stated) + " s for " + f.string() +
                               ", whose file records " + format_number(s.exposure_s) + " s");
        }
      }
    }
    if (!(s.exposure_s > 0.0))
      throw InputError(f.string(), 0, "exposure_s",
                       "the image records no exposure time" +
                           std::string(by_name ? " (give it in a --lights-from CSV: file,light_id,exposure_s)"
                                               : " and the CSV gives none"));
    by_light[light].push_back(std::move(s));
  }
  for (const auto& [key, e] : csv)
    if (!e.used)
      throw InputError(options.lights_from, e.line, "file", "'" + key + "' is not among the photographs");

  std::set<double> missing_dark;
  for (const auto& light : setup.lights) {
    auto it = by_light.find(light.id);
    if (it == by_light.end() || it->second.empty())
      throw InputError(
          "light '" + light.id +
          "' of the setup has no images among the photographs (photograph it, or remove it from the "
          "setup)");
    ScannedLight sl;
    sl.id = light.id;
    sl.images = std::move(it->second);
    std::sort(sl.images.begin(), sl.images.end(),
              [](const ScannedImage& a, const ScannedImage& b) { return a.exposure_s < b.exposure_s; });
    for (std::size_t i = 1; i < sl.images.size(); ++i)
      if (same_exposure(sl.images[i - 1].exposure_s, sl.images[i].exposure_s))
        throw InputError(sl.images[i].file.string(), 0, "exposure_s",
                         "light '" + sl.id + "' has two images of " + format_number(sl.images[i].exposure_s) +
                             " s (this and " + sl.images[i - 1].file.string() + ")");
    for (auto& im : sl.images) {
      for (const auto& d : scan.darks)
        if (same_exposure(d.exposure_s, im.exposure_s)) im.dark.push_back(d.file);
      if (im.dark.empty() && !scan.darks.empty()) missing_dark.insert(im.exposure_s);
    }
    scan.lights.push_back(std::move(sl));
  }
  scan.exposures_without_dark.assign(missing_dark.begin(), missing_dark.end());
  return scan;
}

}  // namespace photogonio::measure
