// photogonio.Setup: the cylinder setup (docs/geometry.md) and the per-pixel geometry of an image
// row (the library's surface_point and light_geometry at every column).
#include <cmath>
#include <limits>

#include <pybind11/stl.h>

#include "bindings.h"
#include "photogonio/core/units.h"
#include "photogonio/geometry/central_rows.h"
#include "photogonio/geometry/pixel_geometry.h"
#include "photogonio/geometry/setup.h"

namespace photogonio::python {
namespace {

using geometry::Setup;

py::dict row_angles(const Setup& setup, double row_px, int begin, int end, int stride) {
  if (stride < 1) throw py::value_error("stride: must be a positive integer");
  if (end < 0) end = setup.camera.width_px;
  std::vector<int> columns;
  for (int c = std::max(begin, 0); c < std::min(end, setup.camera.width_px); c += stride)
    columns.push_back(c);
  const auto n = static_cast<py::ssize_t>(columns.size());
  const auto lights = static_cast<py::ssize_t>(setup.lights.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  py::array_t<int> column(n);
  py::array_t<bool> hit(n);
  py::array_t<double> theta_s(n), v(std::vector<py::ssize_t>{n, 3}), dist_camera(n), footprint(n);
  const std::vector<py::ssize_t> per_light{lights, n};
  py::array_t<double> theta_i(per_light), phi_i(per_light), theta_r(per_light), phi_r(per_light),
      inplane_i(per_light), inplane_r(per_light), irradiance(per_light), dist_light(per_light),
      l(std::vector<py::ssize_t>{lights, n, 3});
  py::array_t<bool> lit(per_light), seen(per_light);
  {
    auto col = column.mutable_unchecked<1>();
    auto h = hit.mutable_unchecked<1>();
    auto ts = theta_s.mutable_unchecked<1>();
    auto vv = v.mutable_unchecked<2>();
    auto dc = dist_camera.mutable_unchecked<1>();
    auto fp = footprint.mutable_unchecked<1>();
    auto ti = theta_i.mutable_unchecked<2>(), pi = phi_i.mutable_unchecked<2>(),
         tr = theta_r.mutable_unchecked<2>(), pr = phi_r.mutable_unchecked<2>(),
         ii = inplane_i.mutable_unchecked<2>(), ir = inplane_r.mutable_unchecked<2>(),
         ir_rel = irradiance.mutable_unchecked<2>(), dl = dist_light.mutable_unchecked<2>();
    auto ll = l.mutable_unchecked<3>();
    auto li = lit.mutable_unchecked<2>(), se = seen.mutable_unchecked<2>();
    py::gil_scoped_release release;
    for (py::ssize_t k = 0; k < n; ++k) {
      col(k) = columns[static_cast<std::size_t>(k)];
      const auto sp = geometry::surface_point(setup, col(k), row_px);
      h(k) = sp.has_value();
      ts(k) = sp ? rad_to_deg(sp->theta_s_rad) : nan;
      for (int a = 0; a < 3; ++a) vv(k, a) = sp ? sp->v_local[a] : nan;
      dc(k) = sp ? sp->dist_camera_mm : nan;
      fp(k) = sp ? sp->footprint_mm2 : nan;
      for (py::ssize_t j = 0; j < lights; ++j) {
        if (!sp) {
          ti(j, k) = pi(j, k) = tr(j, k) = pr(j, k) = ii(j, k) = ir(j, k) = dl(j, k) = nan;
          ll(j, k, 0) = ll(j, k, 1) = ll(j, k, 2) = nan;
          ir_rel(j, k) = 0.0;
          li(j, k) = se(j, k) = false;
          continue;
        }
        const auto g = geometry::light_geometry(*sp, setup.lights[static_cast<std::size_t>(j)]);
        ti(j, k) = rad_to_deg(g.theta_i_rad);
        pi(j, k) = rad_to_deg(g.phi_i_rad);
        tr(j, k) = rad_to_deg(g.theta_r_rad);
        pr(j, k) = rad_to_deg(g.phi_r_rad);
        ii(j, k) = rad_to_deg(g.inplane_i_rad);
        ir(j, k) = rad_to_deg(g.inplane_r_rad);
        for (int a = 0; a < 3; ++a) ll(j, k, a) = g.l_local[a];
        dl(j, k) = g.dist_light_mm;
        ir_rel(j, k) = g.irradiance_rel;
        li(j, k) = g.lit;
        se(j, k) = g.seen;
      }
    }
  }
  py::dict out;
  out["row"] = row_px;
  out["column"] = column;
  out["hit"] = hit;
  out["theta_s_deg"] = theta_s;
  out["v"] = v;
  out["dist_camera_mm"] = dist_camera;
  out["footprint_mm2"] = footprint;
  py::list ids;
  for (const auto& light : setup.lights) ids.append(light.id);
  out["light_ids"] = ids;
  out["l"] = l;
  out["theta_i_deg"] = theta_i;
  out["phi_i_deg"] = phi_i;
  out["theta_r_deg"] = theta_r;
  out["phi_r_deg"] = phi_r;
  out["inplane_i_deg"] = inplane_i;
  out["inplane_r_deg"] = inplane_r;
  out["dist_light_mm"] = dist_light;
  out["irradiance_rel"] = irradiance;
  out["lit"] = lit;
  out["seen"] = seen;
  return out;
}

}  // namespace

void bind_geometry(py::module_& m) {
  py::class_<Setup>(m, "Setup", R"(The cylinder setup: cylinder, camera and lights (docs/geometry.md).

World frame: origin on the cylinder axis at the height of the camera's optical
centre, +Y up the axis, +Z towards the camera. Setup.read(path) reads a setup
TOML (or a capture manifest, which embeds one); Setup.default(lights) is the
built-in thesis-like setup; row_angles(row) gives the per-pixel geometry of
one image row.)")
      .def_static(
          "read", [](const py::object& path) { return geometry::load_setup(path_argument(path)); },
          py::arg("path"), "Read and validate a setup TOML; InputError naming the file and the bad field.")
      .def_static(
          "from_toml",
          [](const std::string& text, const std::string& source) {
            return geometry::parse_setup_text(text, source);
          },
          py::arg("text"), py::arg("source") = "setup", "Parse setup TOML text; InputError naming SOURCE.")
      .def_static(
          "default",
          [](const std::vector<double>& lights, int rows) {
            return geometry::central_rows(geometry::default_setup(lights), rows);
          },
          py::arg("lights") = std::vector<double>{0.0, -20.0, -30.0, -40.0}, py::arg("rows") = 0,
          R"(The built-in setup ([Sole2019]-like: R = 56 mm, camera at 630 mm, lights at 1922 mm,
a D200-sized sensor) with lights at the given in-plane angles in degrees (ids
'L<theta>'). rows > 0 keeps only that many sensor rows about the optical
centre, each with its full-sensor geometry (as `photogonio simulate --rows`).)")
      .def("to_toml", &geometry::to_toml, "The setup as TOML text (Setup.from_toml reads it back).")
      .def(
          "validate", [](const Setup& s, const std::string& source) { geometry::validate_setup(s, source); },
          py::arg("source") = "setup", "Check every value as Setup.read does; InputError naming SOURCE.")
      .def_property_readonly(
          "cylinder_radius_mm", [](const Setup& s) { return s.cylinder.radius_mm; },
          "The cylinder's radius (mm).")
      .def_property_readonly(
          "camera",
          [](const Setup& s) {
            const auto& c = s.camera;
            py::dict d;
            d["distance_mm"] = c.distance_mm;
            d["focal_px"] = c.focal_px;
            d["width_px"] = c.width_px;
            d["height_px"] = c.height_px;
            d["principal_x_px"] = c.principal_x_px;
            d["principal_y_px"] = c.principal_y_px;
            d["k1"] = c.k1;
            d["k2"] = c.k2;
            d["yaw_deg"] = c.yaw_deg;
            d["pitch_deg"] = c.pitch_deg;
            d["roll_deg"] = c.roll_deg;
            return d;
          },
          "The camera as a dict (distance_mm, focal_px, width_px, height_px, principal point, k1, k2, "
          "yaw/pitch/roll in degrees).")
      .def_property_readonly(
          "lights",
          [](const Setup& s) {
            py::list out;
            for (const auto& light : s.lights) {
              py::dict d;
              d["id"] = light.id;
              d["theta_deg"] = light.theta_deg;
              d["distance_mm"] = light.distance_mm;
              d["elevation_deg"] = light.elevation_deg;
              out.append(d);
            }
            return out;
          },
          "The lights: a list of dicts {id, theta_deg, distance_mm, elevation_deg}.")
      .def("row_angles", &row_angles, py::arg("row"), py::arg("begin") = 0, py::arg("end") = -1,
           py::arg("stride") = 1,
           R"(The per-pixel geometry of image row ROW (may be fractional) at the columns
begin, begin + stride, ... < end (end < 0: the image width), from the exact 3D
model ([PaperIII, Eq 7-9]) as the library computes it for each pixel.

Returns a dict of NumPy arrays: column, hit (the ray meets the cylinder),
theta_s_deg, v (N, 3; to the camera, local frame), dist_camera_mm,
footprint_mm2; light_ids; and per light (first axis, in light_ids order):
l (L, N, 3), theta_i_deg, phi_i_deg, theta_r_deg, phi_r_deg, inplane_i_deg,
inplane_r_deg, dist_light_mm, irradiance_rel (cos theta_i / |PL|^2, 1/mm^2),
lit, seen. Angles: theta = acos d_z, phi = atan2(d_y, d_x), in-plane
atan2(d_x, d_z), in degrees; NaN where the ray misses.)");
}

}  // namespace photogonio::python
