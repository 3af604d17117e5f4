// `photogonio uncertainty SETUP.toml --sigmas SIGMAS.toml --method gum|mc --out U.csv`: the
// standard uncertainty of θ_S and the signed in-plane angles per light and column, by
// first-order propagation [JCGM100:2008] or Monte Carlo [JCGM101:2008]; docs/geometry.md.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.h"
#include "commands.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/core/units.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/geometry/uncertainty.h"
#include "photogonio/geometry/uncertainty_table.h"

namespace {

using namespace photogonio;
namespace fs = std::filesystem;

struct UncertaintyArgs {
  cli::CommonOptions common;
  std::string setup, sigmas, method = "gum";
  int draws = 10000;
  int stride = 1;
  double row = std::nan("");
};

const photogonio::cli::CommandSpec uncertainty_command{
    "uncertainty", "uncertainty of theta_S and the in-plane angles per column (GUM or Monte Carlo)",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<UncertaintyArgs>();
      cmd.add_option("SETUP", a->setup, "setup TOML").required();
      cmd.add_option("--sigmas", a->sigmas, "standard uncertainties, TOML with the setup's field names")
          .required();
      cmd.add_option("--method", a->method, "gum (first order, JCGM 100) | mc (Monte Carlo, JCGM 101)")
          .capture_default_str();
      cmd.add_option("--draws", a->draws, "mc: number of draws").capture_default_str().at_least(2);
      cmd.add_option("--row", a->row, "image row (default: the principal point's row)");
      cmd.add_option("--stride", a->stride, "every N-th column").capture_default_str().at_least(1);
      cli::add_seed_option(cmd, a->common);
      cli::add_out_option(cmd, a->common, "U.csv");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        if (a->method != "gum" && a->method != "mc")
          throw InputError("option --method: '" + a->method + "' is not a method (gum or mc)");
        if (a->stride < 1) throw InputError("option --stride: must be >= 1");
        if (a->method == "mc" && (a->draws < 2 || a->draws > 10000000))
          throw InputError("option --draws: must be in [2, 10000000]");
        const fs::path out(a->common.out);
        check_output_path(out, {a->common.force, {a->setup, a->sigmas}});
        const geometry::Setup setup = geometry::load_setup(a->setup);
        if (setup.lights.empty()) throw InputError(a->setup + ": field 'light': the setup has no [[light]]");
        const geometry::SetupSigmas sigmas = geometry::load_sigmas(a->sigmas, setup);
        const double row = std::isnan(a->row) ? setup.camera.principal_y_px : a->row;
        if (row < -0.5 || row > setup.camera.height_px - 0.5)
          throw InputError("option --row: outside the image's rows");
        const bool mc = a->method == "mc";

        Provenance p;
        p.command = cli::invocation();
        p.inputs = {a->setup, a->sigmas};
        p.options = {{"method", a->method}, {"row", row}, {"stride", a->stride}};
        if (mc) {
          p.options["draws"] = a->draws;
          p.seed = a->common.seed;
        }
        geometry::UncertaintyTableOptions o;
        o.row_px = row;
        o.stride = a->stride;
        o.monte_carlo = mc;
        o.draws = a->draws;
        o.seed = a->common.seed;
        o.provenance = provenance_json(p).dump();
        const geometry::UncertaintyTable t = geometry::uncertainty_table(setup, sigmas, o);
        const std::size_t written = t.rows_written, left_out = t.left_out;
        write_text_atomic(out, t.csv);
        if (!a->common.quiet) {
          std::cout << "wrote " << written << " rows to " << out.string();
          if (left_out)
            std::cout << " (" << left_out << " light-columns left out: a perturbation misses the cylinder)";
          std::cout << "\n" << t.summary;
        }
      });
    }};

}  // namespace

void photogonio::cli::register_uncertainty(Registry& r) { r.add(uncertainty_command); }
