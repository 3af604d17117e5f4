#include "photogonio/geometry/setup.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/input_file.h"
#include "photogonio/geometry/camera_model.h"
#include "photogonio/geometry/toml_fields.h"

namespace photogonio::geometry {

namespace {

using detail::FieldReader;
using detail::line_of;

const toml::table& required_table(const toml::table& root, const std::string& key,
                                  const std::string& source) {
  const toml::node* node = root.get(key);
  if (!node) throw InputError(source, 0, key, "missing table [" + key + "]");
  if (!node->is_table()) throw InputError(source, line_of(*node), key, "must be a table [" + key + "]");
  return *node->as_table();
}

// The line of a field ("camera.principal_px", "light[2].theta_deg") in the TOML it came from, or
// of its table when the field is absent; 0 when there is no TOML.
using FieldLine = std::function<long(const std::string& field)>;

long toml_field_line(const toml::table& root, const std::string& field) {
  const auto dot = field.find('.');
  if (dot == std::string::npos) return 0;
  std::string table = field.substr(0, dot);
  const std::string key = field.substr(dot + 1);
  const toml::node* t = nullptr;
  if (const auto bracket = table.find('['); bracket != std::string::npos) {
    const std::size_t index = std::stoul(table.substr(bracket + 1));
    const toml::array* arr = root.get_as<toml::array>(table.substr(0, bracket));
    if (arr && index < arr->size()) t = arr->get(index);
  } else {
    t = root.get(table);
  }
  if (!t || !t->is_table()) return 0;
  const toml::node* n = t->as_table()->get(key);
  return line_of(n ? *n : *t);
}

void check_setup(const Setup& s, const std::string& source, const FieldLine& line_of_field);

}  // namespace

const Light& Setup::light(const std::string& id) const {
  for (const Light& l : lights)
    if (l.id == id) return l;
  std::string known;
  for (const Light& l : lights) known += (known.empty() ? "" : ", ") + l.id;
  throw InputError("setup: unknown light id '" + id + "' (known: " + known + ")");
}

void validate_setup(const Setup& s, const std::string& source) { check_setup(s, source, nullptr); }

namespace {

void check_setup(const Setup& s, const std::string& source, const FieldLine& line_of_field) {
  const auto bad = [&](const std::string&, const std::string& field, const std::string& message) {
    throw InputError(source, line_of_field ? line_of_field(field) : 0, field, message);
  };

  const auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(s.cylinder.radius_mm) || s.cylinder.radius_mm <= 0)
    bad(source, "cylinder.radius_mm", "must be > 0");
  const Camera& c = s.camera;
  if (!finite(c.distance_mm) || c.distance_mm <= s.cylinder.radius_mm)
    bad(source, "camera.distance_mm",
        "must be > cylinder.radius_mm (" + format_number(s.cylinder.radius_mm) +
            "): the camera is outside the cylinder");
  if (!finite(c.focal_px) || c.focal_px <= 0) bad(source, "camera.focal_px", "must be > 0");
  if (c.width_px < 1 || c.width_px > 1000000) bad(source, "camera.width_px", "must be between 1 and 1000000");
  if (c.height_px < 1 || c.height_px > 1000000)
    bad(source, "camera.height_px", "must be between 1 and 1000000");
  if (!finite(c.principal_x_px) || !finite(c.principal_y_px))
    bad(source, "camera.principal_px", "must be finite");
  if (std::abs(c.principal_x_px - 0.5 * (c.width_px - 1)) > c.width_px ||
      std::abs(c.principal_y_px - 0.5 * (c.height_px - 1)) > c.height_px)
    bad(source, "camera.principal_px", "must lie within one image size of the image centre");
  if (!finite(c.k1) || !finite(c.k2) || std::abs(c.k1) > 10 || std::abs(c.k2) > 10)
    bad(source, "camera.distortion_k", "must be finite with |k| <= 10");
  if (!distortion_invertible(c))
    bad(source, "camera.distortion_k",
        "the radial distortion folds over inside the image (r·(1 + k1 r² + k2 r⁴) must increase up to the "
        "image corners)");
  for (const auto& [v, name] :
       {std::pair{c.yaw_deg, "camera.yaw_deg"}, std::pair{c.pitch_deg, "camera.pitch_deg"},
        std::pair{c.roll_deg, "camera.roll_deg"}})
    if (!finite(v) || std::abs(v) > 45) bad(source, name, "must be a finite angle with |angle| <= 45");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const Light& l = s.lights[i];
    const std::string p = "light[" + std::to_string(i) + "].";
    if (l.id.empty()) bad(source, p + "id", "must not be empty");
    if (l.id.find_first_of(", \t\n\"") != std::string::npos)
      bad(source, p + "id", "must not contain commas, spaces or quotes");
    if (!ids.insert(l.id).second) bad(source, p + "id", "'" + l.id + "' is used by two lights");
    if (!finite(l.theta_deg) || l.theta_deg <= -180 || l.theta_deg > 180)
      bad(source, p + "theta_deg", "must be in (-180, 180]");
    if (!finite(l.distance_mm) || l.distance_mm <= s.cylinder.radius_mm)
      bad(source, p + "distance_mm",
          "must be > cylinder.radius_mm (" + format_number(s.cylinder.radius_mm) + ")");
    if (!finite(l.elevation_deg) || std::abs(l.elevation_deg) >= 90)
      bad(source, p + "elevation_deg", "must be in (-90, 90)");
  }
}

}  // namespace

Setup parse_setup(const toml::table& root, const std::string& source) {
  Setup s;
  {
    FieldReader f(required_table(root, "cylinder", source), source, "cylinder");
    s.cylinder.radius_mm = f.number("radius_mm");
    if (s.cylinder.radius_mm <= 0) f.fail("radius_mm", "must be > 0");
    f.reject_unknown();
  }
  {
    FieldReader f(required_table(root, "camera", source), source, "camera");
    Camera& c = s.camera;
    c.distance_mm = f.number("distance_mm");
    if (c.distance_mm <= s.cylinder.radius_mm)
      f.fail("distance_mm", "must be > cylinder.radius_mm (" + format_number(s.cylinder.radius_mm) +
                                "): the camera is outside the cylinder");
    const bool has_px = f.has("focal_px");
    const bool has_mm = f.has("focal_mm");
    const bool has_pitch = f.has("pixel_pitch_um");
    if (has_px && (has_mm || has_pitch))
      f.fail("focal_px", "give either focal_px or focal_mm + pixel_pitch_um, not both");
    if (has_px) {
      c.focal_px = f.number("focal_px");
      if (c.focal_px <= 0) f.fail("focal_px", "must be > 0");
    } else if (has_mm || has_pitch) {
      if (!has_mm) f.fail("focal_mm", "missing (pixel_pitch_um is given)");
      if (!has_pitch) f.fail("pixel_pitch_um", "missing (focal_mm is given)");
      const double focal_mm = f.number("focal_mm");
      const double pitch_um = f.number("pixel_pitch_um");
      if (focal_mm <= 0) f.fail("focal_mm", "must be > 0");
      if (pitch_um <= 0) f.fail("pixel_pitch_um", "must be > 0");
      c.focal_px = focal_mm * 1000.0 / pitch_um;
    } else {
      f.fail("focal_px", "missing (give focal_px, or focal_mm and pixel_pitch_um)");
    }
    c.width_px = f.integer("width_px");
    c.height_px = f.integer("height_px");
    if (f.has("principal_px")) {
      const auto pp = f.numbers("principal_px", 2, 2);
      c.principal_x_px = pp[0];
      c.principal_y_px = pp[1];
    } else {
      c.principal_x_px = 0.5 * (c.width_px - 1);
      c.principal_y_px = 0.5 * (c.height_px - 1);
    }
    if (f.has("distortion_k")) {
      const auto k = f.numbers("distortion_k", 1, 2);
      c.k1 = k[0];
      c.k2 = k.size() > 1 ? k[1] : 0.0;
    }
    c.yaw_deg = f.number_or("yaw_deg", 0.0);
    c.pitch_deg = f.number_or("pitch_deg", 0.0);
    c.roll_deg = f.number_or("roll_deg", 0.0);
    f.reject_unknown();
  }
  if (const toml::node* lights = root.get("light")) {
    const toml::array* arr = lights->as_array();
    if (!arr || !arr->is_array_of_tables())
      throw InputError(source, line_of(*lights), "light", "must be an array of tables [[light]]");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      FieldReader f(*arr->get(i)->as_table(), source, "light[" + std::to_string(i) + "]");
      Light l;
      l.id = f.text("id");
      l.theta_deg = f.number("theta_deg");
      l.distance_mm = f.number("distance_mm");
      l.elevation_deg = f.number_or("elevation_deg", 0.0);
      f.reject_unknown();
      s.lights.push_back(l);
    }
  }
  check_setup(s, source, [&root](const std::string& field) { return toml_field_line(root, field); });
  return s;
}

Setup parse_setup_text(const std::string& text, const std::string& source) {
  try {
    const toml::table table = toml::parse(text, source);
    return parse_setup(table, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source, static_cast<long>(e.source().begin.line), "",
                     "TOML syntax error: " + std::string(e.description()));
  }
}

Setup load_setup(const std::filesystem::path& path) {
  return parse_setup_text(read_input_file(path, "a setup TOML file"), path.string());
}

std::string to_toml(const Setup& s) {
  const auto n = [](double v) {
    std::string t = format_number(v);
    if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // keep TOML floats floats
    return t;
  };
  std::ostringstream o;
  o << "# photogonio setup (docs/geometry.md): lengths in mm, angles in degrees\n";
  o << "[cylinder]\nradius_mm = " << n(s.cylinder.radius_mm) << "\n\n";
  const Camera& c = s.camera;
  o << "[camera]\n"
    << "distance_mm = " << n(c.distance_mm) << "\n"
    << "focal_px = " << n(c.focal_px) << "\n"
    << "width_px = " << c.width_px << "\n"
    << "height_px = " << c.height_px << "\n"
    << "principal_px = [" << n(c.principal_x_px) << ", " << n(c.principal_y_px) << "]\n"
    << "distortion_k = [" << n(c.k1) << ", " << n(c.k2) << "]\n"
    << "yaw_deg = " << n(c.yaw_deg) << "\n"
    << "pitch_deg = " << n(c.pitch_deg) << "\n"
    << "roll_deg = " << n(c.roll_deg) << "\n";
  for (const Light& l : s.lights) {
    o << "\n[[light]]\n"
      << "id = \"" << l.id << "\"\n"
      << "theta_deg = " << n(l.theta_deg) << "\n"
      << "distance_mm = " << n(l.distance_mm) << "\n"
      << "elevation_deg = " << n(l.elevation_deg) << "\n";
  }
  return o.str();
}

Setup default_setup(const std::vector<double>& theta_deg) {
  Setup s;
  s.cylinder.radius_mm = 56.0;   // [PaperIV]
  s.camera.distance_mm = 630.0;  // [PaperIV]
  s.camera.width_px = 3872;      // Nikon D200
  s.camera.height_px = 2592;
  s.camera.focal_px = 10000.0;  // 60 mm at 6.05 µm pitch: the cylinder spans ≈ 1780 columns
  s.camera.principal_x_px = 0.5 * (s.camera.width_px - 1);
  s.camera.principal_y_px = 0.5 * (s.camera.height_px - 1);
  for (double t : theta_deg) {
    Light l;
    l.id = "L" + format_number(t);
    l.theta_deg = t;
    l.distance_mm = 1922.0;  // [PaperIV]
    s.lights.push_back(l);
  }
  validate_setup(s, "default setup");
  return s;
}

}  // namespace photogonio::geometry
