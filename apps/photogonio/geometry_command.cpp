// `photogonio geometry SETUP.toml --out ANGLES.csv`: per (light, column) the surface point's
// angles, directions, distances and irradiance from the exact 3D model, or with --closed-form
// from [Sole2019]'s in-plane formulas (docs/geometry.md).
#include <cmath>
#include <iostream>

#include "command.h"
#include "commands.h"
#include "parse_number.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/core/units.h"
#include "photogonio/geometry/angles_table.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/geometry/usable_region.h"

namespace {

using namespace photogonio;
namespace fs = std::filesystem;

struct GeometryArgs {
  cli::CommonOptions common;
  std::string setup;
  std::string row;
  std::string rows;
  int stride = 1;
  bool closed_form = false;
  double min_cos = geometry::UsableOptions{}.min_cos_theta;
  double max_variation = geometry::UsableOptions{}.max_irradiance_variation;
};

using cli::parse_number;

const photogonio::cli::CommandSpec geometry_command{
    "geometry", "per-pixel angles, directions, distances and irradiance of a setup (exact 3D model)",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<GeometryArgs>();
      cmd.add_option("SETUP", a->setup, "setup TOML (docs/geometry.md)").required();
      auto row = cmd.add_option("--row", a->row,
                                "image row (default: the principal point's row; may be fractional)");
      cmd.add_option("--rows", a->rows, "rows R0:R1 (R0 included, R1 not)").excludes(row);
      cmd.add_option("--stride", a->stride, "every N-th column (and row of --rows)")
          .capture_default_str()
          .at_least(1);
      cmd.add_flag("--closed-form", a->closed_form,
                   "use the in-plane closed forms [PaperIV, Eq 1-2], [PaperIII, Eq 7 and 9]");
      cmd.add_option("--min-cos", a->min_cos, "usable: minimum cos θ_i (every light) and cos θ_r")
          .capture_default_str()
          .in_range(0, 1);
      cmd.add_option("--max-variation", a->max_variation,
                     "usable: each light's irradiance stays above (1 - F) times its maximum over the region")
          .capture_default_str()
          .in_range(0, 1);
      cli::add_out_option(cmd, a->common, "ANGLES.csv");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        const fs::path out(a->common.out);
        check_output_path(out, {a->common.force, {a->setup}});
        const geometry::Setup setup = geometry::load_setup(a->setup);
        if (setup.lights.empty()) throw InputError(a->setup + ": field 'light': the setup has no [[light]]");
        if (a->stride < 1) throw InputError("option --stride: must be >= 1");
        std::vector<double> rows;
        const double height = setup.camera.height_px;
        if (!a->rows.empty()) {
          const auto colon = a->rows.find(':');
          if (colon == std::string::npos)
            throw InputError("option --rows: expected R0:R1, got '" + a->rows + "'");
          const double r0 = parse_number(a->rows.substr(0, colon), "--rows");
          const double r1 = parse_number(a->rows.substr(colon + 1), "--rows");
          if (r0 != std::floor(r0) || r1 != std::floor(r1) || r0 < 0 || r1 > height || r0 >= r1)
            throw InputError("option --rows: need whole rows 0 <= R0 < R1 <= " + format_number(height));
          for (double r = r0; r < r1; r += a->stride) rows.push_back(r);
        } else if (!a->row.empty()) {
          const double r = parse_number(a->row, "--row");
          if (r < -0.5 || r > height - 0.5) throw InputError("option --row: outside the image's rows");
          rows.push_back(r);
        } else {
          rows.push_back(setup.camera.principal_y_px);
        }
        const geometry::UsableOptions uo{a->min_cos, a->max_variation};
        const geometry::ColumnRange cols{0, -1, a->stride};

        Provenance p;
        p.command = cli::invocation();
        p.inputs = {a->setup};
        p.options = {{"model", a->closed_form ? "closed-form" : "exact-3d"},
                     {"stride", a->stride},
                     {"min_cos", a->min_cos},
                     {"max_variation", a->max_variation},
                     {"rows", rows}};
        geometry::AnglesTableOptions o;
        o.columns = cols;
        o.usable = uo;
        o.closed_form = a->closed_form;
        o.provenance = provenance_json(p).dump();
        const geometry::AnglesTable table = geometry::angles_table(setup, rows, o);
        const std::size_t written = table.rows_written;
        const auto& geo = table.geometry;
        const auto& usable = table.usable;
        write_text_atomic(out, table.csv);
        if (!a->common.quiet) {
          std::cout << "wrote " << written << " rows (" << setup.lights.size() << " lights x " << rows.size()
                    << " image rows) to " << out.string() << "\n";
          const geometry::RowGeometry& g = geo.front();
          const geometry::UsableRegion& u = usable.front();
          if (u.empty())
            std::cout << "usable region on row " << format_number(g.row_px) << ": empty\n";
          else
            std::cout << "usable region on row " << format_number(g.row_px) << ": columns "
                      << g.column[u.first] << ".." << g.column[u.last] << ", theta_S "
                      << rad_to_deg(g.theta_s_rad[u.first]) << " .. " << rad_to_deg(g.theta_s_rad[u.last])
                      << " deg\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_geometry(Registry& r) { r.add(geometry_command); }
