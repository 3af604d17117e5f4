#include "photogonio/measure/manifest.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "photogonio/colour/illuminant.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/input_file.h"

namespace photogonio::measure {
namespace fs = std::filesystem;
namespace {

// Reading fields of a TOML table with messages that name the file, line and field.
class Fields {
 public:
  Fields(const toml::table& t, std::string source, std::string prefix)
      : t_(t), source_(std::move(source)), prefix_(std::move(prefix)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    const toml::node* n = t_.get(key);
    const long line =
        n ? static_cast<long>(n->source().begin.line) : static_cast<long>(t_.source().begin.line);
    throw InputError(source_, line, prefix_ + key, msg);
  }
  bool has(const std::string& key) const { return t_.contains(key); }
  const toml::node* node(const std::string& key) const { return t_.get(key); }

  void allow_only(const std::set<std::string>& keys) const {
    for (const auto& [k, v] : t_) {
      if (!keys.count(std::string(k.str()))) {
        std::string known;
        for (const auto& s : keys) known += (known.empty() ? "" : ", ") + s;
        throw InputError(source_, static_cast<long>(v.source().begin.line), prefix_ + std::string(k.str()),
                         "unknown field (known: " + known + ")");
      }
    }
  }
  double number(const std::string& key, std::optional<double> fallback = std::nullopt) const {
    const toml::node* n = t_.get(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "missing (a number)");
    }
    std::optional<double> v;
    if (auto i = n->value_exact<int64_t>())
      v = static_cast<double>(*i);
    else if (auto d = n->value_exact<double>())
      v = *d;
    if (!v || !std::isfinite(*v)) fail(key, "must be a finite number");
    return *v;
  }
  double positive(const std::string& key, std::optional<double> fallback = std::nullopt) const {
    const double v = number(key, fallback);
    if (!(v > 0.0)) fail(key, "must be positive");
    return v;
  }
  double non_negative(const std::string& key, std::optional<double> fallback = std::nullopt) const {
    const double v = number(key, fallback);
    if (v < 0.0) fail(key, "must not be negative");
    return v;
  }
  int integer(const std::string& key, std::optional<int> fallback = std::nullopt) const {
    const toml::node* n = t_.get(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "missing (an integer)");
    }
    auto i = n->value_exact<int64_t>();
    if (!i) fail(key, "must be an integer");
    if (*i < std::numeric_limits<int>::min() || *i > std::numeric_limits<int>::max())
      fail(key, std::to_string(*i) + " is out of range (at most " +
                    std::to_string(std::numeric_limits<int>::max()) + ")");
    return static_cast<int>(*i);
  }
  std::string string(const std::string& key, std::optional<std::string> fallback = std::nullopt) const {
    const toml::node* n = t_.get(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "missing (a string)");
    }
    auto s = n->value_exact<std::string>();
    if (!s || s->empty()) fail(key, "must be a non-empty string");
    return *s;
  }
  bool boolean(const std::string& key, bool fallback) const {
    const toml::node* n = t_.get(key);
    if (!n) return fallback;
    auto b = n->value_exact<bool>();
    if (!b) fail(key, "must be true or false");
    return *b;
  }
  std::vector<double> numbers(const std::string& key) const {
    const toml::array* a = t_.get_as<toml::array>(key);
    if (!a) fail(key, "must be a list of numbers");
    std::vector<double> out;
    for (const auto& e : *a) {
      std::optional<double> v;
      if (auto i = e.value_exact<int64_t>())
        v = static_cast<double>(*i);
      else if (auto d = e.value_exact<double>())
        v = *d;
      if (!v || !std::isfinite(*v)) fail(key, "must be a list of finite numbers");
      out.push_back(*v);
    }
    return out;
  }
  const toml::table* table(const std::string& key, bool required) const {
    const toml::node* n = t_.get(key);
    if (!n) {
      if (required) fail(key, "missing (a table)");
      return nullptr;
    }
    if (!n->is_table()) fail(key, "must be a table");
    return n->as_table();
  }
  const std::string& source() const { return source_; }
  const std::string& prefix() const { return prefix_; }

 private:
  const toml::table& t_;
  std::string source_;
  std::string prefix_;
};

fs::path resolve(const fs::path& dir, const std::string& p) {
  fs::path path(p);
  return path.is_absolute() ? path : dir / path;
}

// Two names of one file give the same key (the canonical path: links and "./" resolved).
std::string same_file_key(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? fs::absolute(p).lexically_normal().string() : c.string();
}

fs::path existing_file(const Fields& f, const std::string& key, const fs::path& dir,
                       const std::string& value) {
  const fs::path p = resolve(dir, value);
  if (!fs::is_regular_file(p)) f.fail(key, "no such file: " + p.string());
  return p;
}

RowBand row_band(const Fields& f, const std::string& key, int height) {
  const auto v = f.numbers(key);
  if (v.size() != 2 || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]))
    f.fail(key, "must be [first_row, end_row) as two integers");
  if (v[0] < 0 || v[1] <= v[0]) f.fail(key, "must be [first, end) with 0 <= first < end");
  if (v[1] > height)
    f.fail(key, "rows [" + format_number(v[0]) + ", " + format_number(v[1]) +
                    ") are outside the image (height " + std::to_string(height) + " rows)");
  RowBand b{static_cast<int>(v[0]), static_cast<int>(v[1])};
  if (b.end > height)
    f.fail(key, "rows [" + std::to_string(b.begin) + ", " + std::to_string(b.end) +
                    ") are outside the image (height " + std::to_string(height) + " rows)");
  return b;
}

std::vector<fs::path> dark_list(const Fields& f, const std::string& key, const fs::path& dir) {
  const toml::node* n = f.node(key);
  std::vector<fs::path> out;
  auto add = [&](const toml::node& e) {
    auto s = e.value_exact<std::string>();
    if (!s || s->empty()) f.fail(key, "must be a file name or a list of file names");
    out.push_back(existing_file(f, key, dir, *s));
  };
  if (n->is_array()) {
    for (const auto& e : *n->as_array()) add(e);
  } else {
    add(*n);
  }
  return out;
}

void parse_reference(const Fields& m, Manifest& out) {
  const toml::table* t = m.table("reference", true);
  Fields f(*t, m.source(), "reference.");
  f.allow_only({"type", "radiance_factor", "centre_mm", "normal", "columns"});
  const std::string type = f.string("type");
  Reference& r = out.reference;
  if (const auto kind = find_enum<ReferenceKind>(type))
    r.kind = *kind;
  else
    f.fail("type", "must be \"" + enum_names_list<ReferenceKind>("\" or \"") + "\", not \"" + type + "\"");
  // The radiance factor: a number (every channel), a list (one per channel) or a spectrum file.
  const std::size_t nch = out.camera ? out.camera->channel_count() : 3;
  const toml::node* rf = f.node("radiance_factor");
  if (!rf) {
    r.radiance_factor.assign(out.camera ? nch : 1, 1.0);
    r.radiance_factor_source = "1";
  } else if (rf->is_array()) {
    r.radiance_factor = f.numbers("radiance_factor");
    if (out.camera && r.radiance_factor.size() != nch)
      f.fail("radiance_factor", "has " + std::to_string(r.radiance_factor.size()) +
                                    " values but the camera has " + std::to_string(nch) + " channels");
    r.radiance_factor_source = "list";
  } else if (rf->is_string()) {
    if (!out.camera)
      f.fail("radiance_factor", "a spectrum needs a spectral camera (camera = \"rgb\" has none)");
    const fs::path p = existing_file(f, "radiance_factor", out.dir, f.string("radiance_factor"));
    const colour::Spectrum s = colour::read_spectrum_csv(p);
    // [PaperVI, Eq 4–5] with white_value = 1.
    r.radiance_factor = colour::camera_radiance_factor(*out.camera, s, out.light_spd, 1.0);
    r.radiance_factor_source = p.string();
  } else {
    // One value for every channel (camera "rgb": expanded to the images' channels by extract).
    r.radiance_factor.assign(out.camera ? nch : 1, f.positive("radiance_factor"));
    r.radiance_factor_source = "1";
  }
  for (double v : r.radiance_factor)
    if (!(v > 0.0) || !std::isfinite(v)) f.fail("radiance_factor", "must be positive");
  // A radiance factor is a fraction; a diffuse white above 1.5 is a percentage written as one.
  for (double v : r.radiance_factor)
    if (v > kMaxReferenceRadianceFactor)
      f.fail("radiance_factor", format_number(v) + " is above " + format_number(kMaxReferenceRadianceFactor) +
                                    ": a radiance factor is a fraction, not a percentage (for " +
                                    format_number(v) + " % write " + format_number(v / 100.0) + ")");
  if (r.kind == ReferenceKind::kFlatTile) {
    const auto c = f.numbers("centre_mm");
    if (c.size() != 3) f.fail("centre_mm", "must be [x, y, z] in mm (world frame)");
    r.tile_centre_mm = Eigen::Vector3d(c[0], c[1], c[2]);
    const auto n = f.numbers("normal");
    if (n.size() != 3) f.fail("normal", "must be [x, y, z] (world frame)");
    Eigen::Vector3d nv(n[0], n[1], n[2]);
    if (!(nv.norm() > 0.0)) f.fail("normal", "must not be the zero vector");
    r.tile_normal = nv.normalized();
    const auto cols = f.numbers("columns");
    if (cols.size() != 2 || cols[0] < 0 || cols[1] <= cols[0] || cols[1] > out.setup.camera.width_px)
      f.fail("columns", "must be [first, end) columns of the tile inside the image");
    r.tile_column_begin = static_cast<int>(cols[0]);
    r.tile_column_end = static_cast<int>(cols[1]);
  } else {
    for (const char* k : {"centre_mm", "normal", "columns"})
      if (f.has(k)) f.fail(k, "only for type = \"flat-tile\"");
  }
}

// The optional [ruler] table: rows inside the image and clear of both strips, a ticks CSV
// (column theta_s_deg, at least 3 visible ticks), the print's tick width and reflectances.
void parse_ruler(const Fields& m, Manifest& out) {
  const toml::table* t = m.table("ruler", false);
  if (!t) return;
  Fields f(*t, m.source(), "ruler.");
  f.allow_only({"rows", "ticks", "tick_width_mm", "paper_reflectance", "ink_reflectance"});
  RulerRegion r;
  r.rows = row_band(f, "rows", out.setup.camera.height_px);
  const auto clash = [&](const RowBand& b, const std::string& name) {
    if (r.rows.begin < b.end && b.begin < r.rows.end)
      f.fail("rows", "rows [" + std::to_string(r.rows.begin) + ", " + std::to_string(r.rows.end) +
                         ") overlap " + name + " [" + std::to_string(b.begin) + ", " + std::to_string(b.end) +
                         ")");
  };
  clash(out.sample_rows, "regions.sample_rows");
  clash(out.reference_rows, "regions.reference_rows");
  r.ticks_file = existing_file(f, "ticks", out.dir, f.string("ticks"));
  const CsvTable ticks = read_csv(r.ticks_file);
  r.spec.tick_theta_s_deg = ticks.numbers("theta_s_deg");
  if (r.spec.tick_theta_s_deg.size() < 3)
    f.fail("ticks", r.ticks_file.string() + ": at least 3 ticks are needed (column theta_s_deg)");
  for (double v : r.spec.tick_theta_s_deg)
    if (std::abs(v) >= 90.0)
      f.fail("ticks", r.ticks_file.string() + ": a tick at " + format_number(v) +
                          " deg cannot be seen (|theta_S| < 90)");
  const geometry::RulerSpec defaults;
  r.spec.tick_width_mm = f.positive("tick_width_mm", defaults.tick_width_mm);
  r.spec.paper_reflectance = f.positive("paper_reflectance", defaults.paper_reflectance);
  if (r.spec.paper_reflectance > 1.0) f.fail("paper_reflectance", "must be at most 1");
  r.spec.ink_reflectance = f.non_negative("ink_reflectance", defaults.ink_reflectance);
  if (r.spec.ink_reflectance >= r.spec.paper_reflectance)
    f.fail("ink_reflectance", "must be below paper_reflectance (dark ticks on white paper)");
  out.ruler = std::move(r);
}

}  // namespace

std::vector<fs::path> Manifest::input_files() const {
  std::vector<fs::path> out{path};
  if (fs::is_regular_file(setup_source)) out.push_back(setup_source);
  if (fs::is_regular_file(camera_spec)) out.push_back(camera_spec);
  if (fs::is_regular_file(light_spd_spec)) out.push_back(light_spd_spec);
  if (uncertainty.stated && fs::is_regular_file(uncertainty.source)) out.push_back(uncertainty.source);
  if (ruler) out.push_back(ruler->ticks_file);
  if (response) out.push_back(response_file);
  for (const auto& l : lights)
    for (const auto& im : l.images) {
      out.push_back(im.file);
      for (const auto& d : im.dark) out.push_back(d);
    }
  return out;
}

Manifest load_manifest(const fs::path& path) {
  return parse_manifest(read_input_file(path, "a capture manifest (TOML)"), path);
}

Manifest parse_manifest(const std::string& text, const fs::path& path) {
  const std::string src = path.string();
  toml::table root;
  try {
    root = toml::parse(text, src);
  } catch (const toml::parse_error& e) {
    throw InputError(src, static_cast<long>(e.source().begin.line), "", std::string(e.description()));
  }
  Manifest m;
  m.path = path;
  m.dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  Fields f(root, src, "");
  f.allow_only({"format", "setup", "camera", "light_spd", "column_stride", "row_average", "clip_sigma",
                "angle_rows", "max_angle_deg", "irradiance_correction", "regions", "reference", "sensor",
                "uncertainty", "ruler", "lights", "response", "min_usable_samples"});
  if (f.has("format") && f.string("format") != "photogonio-capture-1")
    f.fail("format", "unknown format (this version reads \"photogonio-capture-1\")");

  // Setup: a path or an inline table.
  const toml::node* sn = f.node("setup");
  if (!sn) f.fail("setup", "missing (a setup file name or an inline [setup] table)");
  if (sn->is_table()) {
    m.setup_source = src + " [setup]";
    m.setup = geometry::parse_setup(*sn->as_table(), m.setup_source);
  } else {
    const fs::path p = existing_file(f, "setup", m.dir, f.string("setup"));
    m.setup_source = p.string();
    m.setup = geometry::load_setup(p);
  }

  // Camera and light.
  const std::string cam = f.string("camera", "generic");
  if (cam == "rgb") {
    m.camera_spec = "rgb";
  } else if (cam == "generic") {
    m.camera_spec = "generic";
    m.camera = colour::generic_camera();
  } else {
    m.camera_spec = existing_file(f, "camera", m.dir, cam).string();
    m.camera = colour::read_camera_csv(m.camera_spec);
  }
  const std::string spd = f.string("light_spd", "A");
  if (colour::parse_standard_illuminant(spd)) {
    m.light_spd_spec = spd;
  } else {
    m.light_spd_spec = existing_file(f, "light_spd", m.dir, spd).string();
  }
  m.light_spd = colour::illuminant_from_spec(m.light_spd_spec);

  m.column_stride = f.integer("column_stride", 1);
  if (m.column_stride < 1) f.fail("column_stride", "must be a positive integer");
  if (f.has("row_average"))
    m.row_average = imaging::row_average_from_string(f.string("row_average"), src + ": row_average");
  m.clip_sigma = f.positive("clip_sigma", 3.0);
  const std::string ar = f.string("angle_rows", "strip-mean");
  if (const auto rows = find_enum<AngleRows>(ar))
    m.angle_rows = *rows;
  else
    f.fail("angle_rows", "must be \"" + enum_names_list<AngleRows>("\" or \"") + "\"");
  m.max_angle_deg = f.positive("max_angle_deg", 80.0);
  if (m.max_angle_deg > 90.0) f.fail("max_angle_deg", "must be at most 90");
  m.irradiance_correction = f.boolean("irradiance_correction", true);
  if (f.has("response")) {
    m.response_file = existing_file(f, "response", m.dir, f.string("response"));
    m.response = imaging::read_response_curve(m.response_file);
  }
  m.min_usable_samples = f.integer("min_usable_samples", kDefaultMinUsableSamples);
  if (m.min_usable_samples < 1) f.fail("min_usable_samples", "must be a positive integer");

  // Regions.
  {
    Fields r(*f.table("regions", true), src, "regions.");
    r.allow_only({"sample_rows", "reference_rows", "columns"});
    const int h = m.setup.camera.height_px;
    m.sample_rows = row_band(r, "sample_rows", h);
    m.reference_rows = row_band(r, "reference_rows", h);
    if (r.has("columns")) {
      const auto c = r.numbers("columns");
      if (c.size() != 2 || c[0] < 0 || c[1] <= c[0] || c[1] > m.setup.camera.width_px)
        r.fail("columns",
               "must be [first, end) inside the image width " + std::to_string(m.setup.camera.width_px));
      m.column_begin = static_cast<int>(c[0]);
      m.column_end = static_cast<int>(c[1]);
    } else {
      m.column_end = m.setup.camera.width_px;
    }
  }
  parse_reference(f, m);
  if (m.reference.kind == ReferenceKind::kWhiteOnCylinder && m.sample_rows.begin < m.reference_rows.end &&
      m.reference_rows.begin < m.sample_rows.end)
    throw InputError(src, 0, "regions.reference_rows", "overlaps regions.sample_rows");
  parse_ruler(f, m);

  if (const toml::table* t = f.table("sensor", false)) {
    Fields s(*t, src, "sensor.");
    s.allow_only(
        {"gain_e_per_dn", "read_noise_dn", "saturation_fraction", "saturation_dn", "underexposed_dn"});
    m.sensor.gain_e_per_dn = s.positive("gain_e_per_dn", 1.0);
    m.sensor.read_noise_dn = s.non_negative("read_noise_dn", 2.0);
    m.sensor.saturation_fraction = s.positive("saturation_fraction", 0.98);
    if (m.sensor.saturation_fraction > 1.0) s.fail("saturation_fraction", "must be at most 1");
    if (s.has("saturation_dn")) m.sensor.saturation_dn = s.positive("saturation_dn");
    m.sensor.underexposed_dn = s.non_negative("underexposed_dn", 16.0);
  }
  if (const toml::node* un = f.node("uncertainty")) {
    m.uncertainty.stated = true;
    if (un->is_table()) {
      m.uncertainty.source = src + " [uncertainty]";
      m.uncertainty.sigmas = geometry::parse_sigmas(*un->as_table(), m.uncertainty.source, m.setup);
    } else {
      const fs::path p = existing_file(f, "uncertainty", m.dir, f.string("uncertainty"));
      m.uncertainty.source = p.string();
      m.uncertainty.sigmas = geometry::load_sigmas(p, m.setup);
    }
  }

  // Lights.
  const toml::array* lights = root.get_as<toml::array>("lights");
  if (!lights || lights->empty()) f.fail("lights", "missing: one [[lights]] table per light");
  std::set<std::string> seen;
  std::map<std::string, std::string> images_seen;  // same_file_key -> where it was listed
  for (std::size_t li = 0; li < lights->size(); ++li) {
    const toml::table* lt = lights->get(li)->as_table();
    const std::string prefix = "lights[" + std::to_string(li) + "].";
    if (!lt) throw InputError(src, 0, prefix, "must be a table");
    Fields l(*lt, src, prefix);
    l.allow_only({"id", "images", "dark"});
    LightCapture cap;
    cap.id = l.string("id");
    if (!seen.insert(cap.id).second) l.fail("id", "light '" + cap.id + "' appears twice");
    try {
      (void)m.setup.light(cap.id);
    } catch (const InputError&) {
      l.fail("id", "light '" + cap.id + "' is not in the setup (" + m.setup_source + ")");
    }
    std::optional<std::vector<fs::path>> light_dark;
    if (l.has("dark")) light_dark = dark_list(l, "dark", m.dir);
    const toml::array* imgs = lt->get_as<toml::array>("images");
    if (!imgs || imgs->empty()) l.fail("images", "missing: one [[lights.images]] table per exposure");
    for (std::size_t k = 0; k < imgs->size(); ++k) {
      const toml::table* it = imgs->get(k)->as_table();
      const std::string ip = prefix + "images[" + std::to_string(k) + "].";
      if (!it) throw InputError(src, 0, ip, "must be a table");
      Fields e(*it, src, ip);
      e.allow_only({"file", "exposure_s", "exposure_override", "dark"});
      ExposureImage im;
      im.file = existing_file(e, "file", m.dir, e.string("file"));
      im.line = static_cast<long>(e.node(e.has("exposure_s") ? "exposure_s" : "file")->source().begin.line);
      const std::string key = same_file_key(im.file);
      if (const auto it = images_seen.find(key); it != images_seen.end())
        e.fail("file", "the image " + im.file.string() + " is listed twice (also " + it->second +
                           "): one picture cannot be two exposures");
      images_seen.emplace(key,
                          "line " + std::to_string(e.node("file")->source().begin.line) + ", " + ip + "file");
      if (e.has("exposure_s")) im.exposure_s = e.positive("exposure_s");
      im.exposure_override = e.boolean("exposure_override", false);
      if (im.exposure_override && !e.has("exposure_s"))
        e.fail("exposure_override", "needs exposure_s (the exposure that replaces the file's)");
      if (e.has("dark")) {
        im.dark = dark_list(e, "dark", m.dir);
      } else if (light_dark) {
        im.dark = *light_dark;
      } else {
        e.fail("dark", "missing: the image's dark frames (a file or list; [] when none were taken)");
      }
      for (const auto& d : im.dark)
        if (same_file_key(d) == key) {
          if (e.has("dark"))
            e.fail("dark", "the image " + im.file.string() + " is given as its own dark frame");
          l.fail("dark",
                 "the image " + im.file.string() + " (" + ip + "file) is given as its own dark frame");
        }
      cap.images.push_back(std::move(im));
    }
    m.lights.push_back(std::move(cap));
  }
  return m;
}

}  // namespace photogonio::measure
