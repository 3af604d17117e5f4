#include "photogonio/geometry/angles_table.h"

#include <algorithm>
#include <cmath>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/geometry/closed_form.h"

namespace photogonio::geometry {

AnglesTable angles_table(const Setup& setup, const std::vector<double>& rows, const AnglesTableOptions& o) {
  CsvWriter csv({"light_id",
                 "column",
                 "row",
                 "theta_s_deg",
                 "theta_i_deg",
                 "phi_i_deg",
                 "theta_r_deg",
                 "phi_r_deg",
                 "inplane_i_deg",
                 "inplane_r_deg",
                 "lx",
                 "ly",
                 "lz",
                 "vx",
                 "vy",
                 "vz",
                 "dist_light_mm",
                 "dist_camera_mm",
                 "irradiance_rel",
                 "usable"});
  csv.comment(std::string("photogonio geometry: ") +
              (o.closed_form ? "closed forms [PaperIV, Eq 1-2], [PaperIII, Eq 7 and 9], in plane"
                             : "exact 3D model (docs/geometry.md)"));
  csv.comment(
      "angles in degrees; l, v unit vectors in the local frame x = Y x n, y = +Y, z = n; "
      "distances in mm; irradiance_rel = cos(theta_i)/|PL|^2 in 1/mm^2");
  csv.comment("provenance: " + o.provenance);
  AnglesTable t;
  for (double r : rows) {
    t.geometry.push_back(o.closed_form ? closed_form_row(setup, r, o.columns)
                                       : row_geometry(setup, r, o.columns));
    t.usable.push_back(usable_region(t.geometry.back(), o.usable));
  }
  const auto deg = [](double rad) { return format_number(rad_to_deg(rad)); };
  for (std::size_t j = 0; j < setup.lights.size(); ++j)
    for (std::size_t ir = 0; ir < rows.size(); ++ir) {
      const RowGeometry& g = t.geometry[ir];
      const auto& l = g.light[j];
      for (std::size_t k = 0; k < g.size(); ++k) {
        if (!g.hit[k]) continue;
        csv.row({setup.lights[j].id,
                 std::to_string(g.column[k]),
                 format_number(g.row_px),
                 deg(g.theta_s_rad[k]),
                 deg(std::acos(std::clamp(l.lz[k], -1.0, 1.0))),
                 deg(std::atan2(l.ly[k], l.lx[k])),
                 deg(std::acos(std::clamp(g.vz[k], -1.0, 1.0))),
                 deg(std::atan2(g.vy[k], g.vx[k])),
                 deg(std::atan2(l.lx[k], l.lz[k])),
                 deg(std::atan2(g.vx[k], g.vz[k])),
                 format_number(l.lx[k]),
                 format_number(l.ly[k]),
                 format_number(l.lz[k]),
                 format_number(g.vx[k]),
                 format_number(g.vy[k]),
                 format_number(g.vz[k]),
                 format_number(l.dist_light_mm[k]),
                 format_number(g.dist_camera_mm[k]),
                 format_number(l.irradiance_rel[k]),
                 t.usable[ir].usable[k] ? "1" : "0"});
        ++t.rows_written;
      }
    }
  if (t.rows_written == 0) throw ComputeError("no pixel of the chosen rows sees the cylinder");
  t.csv = csv.str();
  return t;
}

}  // namespace photogonio::geometry
