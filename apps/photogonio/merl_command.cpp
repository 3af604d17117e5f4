// `photogonio merl export | eval`: tabulate a model into a MERL .binary file, and
// read a MERL table on a list of directions.
#include <iostream>
#include <memory>

#include "command.h"
#include "commands.h"
#include "photogonio/brdf/directions_csv.h"
#include "photogonio/brdf/merl.h"
#include "photogonio/brdf/registry.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"

namespace {

namespace fs = std::filesystem;
using namespace photogonio;
namespace cli = photogonio::cli;

struct MerlExportArgs {
  cli::CommonOptions common;
  std::string model, camera, spd;
};

const photogonio::cli::CommandSpec merl_export_command{
    "merl export", "tabulate a 3-channel model into a MERL .binary table", [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<MerlExportArgs>();
      cmd.add_option("model", a->model, "MODEL.json with three channels (r, g, b)").required();
      cmd.add_option("--camera", a->camera,
                     "a model defined per wavelength (thin-film): its camera, SSF.csv or generic");
      cmd.add_option("--spd", a->spd, "a model defined per wavelength: its light, A|D50|D65|E or SPD.csv");
      cli::add_out_option(cmd, a->common,
                          "X.binary (a provenance sidecar X.binary.json is written beside it)");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        const fs::path out(a->common.out), sidecar(a->common.out + ".json");
        check_output_path(out, {a->common.force, {a->model}});
        check_output_path(sidecar, {a->common.force, {a->model}});
        const auto model = brdf::load_model(a->model, a->camera, a->spd);
        const auto table = brdf::MerlTable::tabulate(*model);
        Provenance p;
        p.command = cli::invocation();
        p.inputs = {a->model};
        table.write(out);
        write_json_atomic(sidecar, {{"provenance", provenance_json(p)},
                                    {"model", model->to_json()},
                                    {"format",
                                     "MERL .binary: int32 90 90 180, 3 x 1458000 float64 (r, g, b), scales "
                                     "1/1500, 1.15/1500, 1.66/1500; negative = no data"},
                                    {"no_data_entries", table.no_data_count()}});
        if (!a->common.quiet)
          std::cout << "wrote " << out.string() << " (" << table.no_data_count()
                    << " entries below the horizon marked no data)\n";
      });
    }};

struct MerlEvalArgs {
  cli::CommonOptions common;
  std::string table, directions;
  bool interpolate = false;
};

const photogonio::cli::CommandSpec merl_eval_command{
    "merl eval", "values of a MERL table (1/sr) on a list of directions", [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<MerlEvalArgs>();
      cmd.add_option("table", a->table, "X.binary").required();
      cmd.add_option("--directions", a->directions, "DIRS.csv: theta_i_deg,phi_i_deg,theta_r_deg,phi_r_deg")
          .required();
      cmd.add_flag("--interpolate", a->interpolate,
                   "trilinear interpolation between bins (default: nearest bin)");
      cli::add_out_option(cmd, a->common,
                          "VALUES.csv: the four angles and f_r, f_g, f_b in 1/sr (nan = no data)");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        const fs::path out(a->common.out);
        check_output_path(out, {a->common.force, {a->table, a->directions}});
        const auto table = brdf::MerlTable::read(a->table);
        const auto dirs = brdf::read_directions_csv(a->directions);
        Eigen::ArrayXXd f(static_cast<Eigen::Index>(dirs.batch.size()), 3);
        table.eval(dirs.batch, a->interpolate, f);
        Provenance p;
        p.command = cli::invocation();
        p.inputs = {a->table, a->directions};
        p.options = {{"interpolate", a->interpolate}};
        write_text_atomic(out, brdf::format_values_csv(
                                   dirs, f, {"r", "g", "b"},
                                   {"provenance: " + provenance_json(p).dump(),
                                    std::string("lookup: ") + (a->interpolate ? "trilinear" : "nearest bin"),
                                    "f_<channel>: BRDF in 1/sr; nan where the table has no data"}));
        if (!a->common.quiet) {
          const auto missing = f.isNaN().count();
          std::cout << "wrote " << dirs.batch.size() << " values to " << out.string();
          if (missing) std::cout << " (" << missing << " without data: nan)";
          std::cout << "\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_merl(Registry& r) {
  r.add(merl_export_command);
  r.add(merl_eval_command);
}
