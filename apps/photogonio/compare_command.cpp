// `photogonio compare SAMPLES.csv --reference REF.csv [--sensitivities SSF.csv --spd A] --out DIR`:
// our samples against a gonio-spectrophotometer's table (docs/gonio.md).
#include <iomanip>
#include <iostream>

#include "command.h"
#include "commands.h"
#include "photogonio/core/error.h"
#include "photogonio/gonio/compare_run.h"

namespace {

using namespace photogonio;

struct CompareArgs {
  cli::CommonOptions common;
  std::string samples, reference, sensitivities, spd = "A", observer = "1931-2", matrix;
  std::string convention, quantity, interpolation = "spline", coordinate = "specular";
  double omega_sr = 0.0, reference_uncertainty = 0.0, coverage_factor = 2.0;
  bool mirror = false, no_angle_uncertainty = false, include_flagged = false, no_plots = false;
};

const photogonio::cli::CommandSpec compare_command{
    "compare", "compare a SampleTable with a gonio-spectrophotometer's reference table",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<CompareArgs>();
      cmd.add_option("samples", a->samples, "SampleTable CSV (ours)").required();
      cmd.add_option("--reference", a->reference, "reference table CSV (long or wide form, docs/gonio.md)")
          .required();
      cmd.add_option(
          "--sensitivities", a->sensitivities,
          "camera sensitivities (SSF CSV or 'generic') to convert a spectral reference to camera channels");
      cmd.add_option("--spd", a->spd, "the light: A | D50 | D65 | E | SPD.csv").capture_default_str();
      cmd.add_option("--observer", a->observer, "1931-2 | 1964-10 (CIE XYZ, u'v', ΔE00)")
          .capture_default_str();
      cmd.add_option("--matrix", a->matrix,
                     "M.json: our channels → XYZ, for ΔY, u'v' and ΔE00 of camera channels");
      cmd.add_option(
          "--angle-convention", a->convention,
          "ours | specular-positive (overrides the file's comment; default: the file's, else ours)");
      cmd.add_option("--quantity", a->quantity,
                     "radiance_factor | brdf | flux_ratio (overrides the file's comment)");
      cmd.add_option("--detector-solid-angle-sr", a->omega_sr,
                     "ω_r of a flux_ratio table (overrides the file's comment)")
          .at_least(0);
      cmd.add_option("--interpolation", a->interpolation, "spline | pchip | linear").capture_default_str();
      cmd.add_option("--coordinate", a->coordinate,
                     "specular | absolute: the reflection coordinate along a row")
          .capture_default_str();
      cmd.add_flag("--mirror-symmetry", a->mirror,
                   "use f(θi, θr) = f(−θi, −θr) (isotropic) outside the coverage");
      cmd.add_option("--reference-uncertainty", a->reference_uncertainty,
                     "relative standard uncertainty of the reference (added to its u_value)")
          .capture_default_str()
          .at_least(0);
      cmd.add_flag("--no-angle-uncertainty", a->no_angle_uncertainty,
                   "leave out the slope × angle-uncertainty term (when u_beta already holds it)");
      cmd.add_flag("--include-flagged", a->include_flagged,
                   "count samples with other flags in the statistics");
      cmd.add_option("--coverage-factor", a->coverage_factor, "'within' means |z| ≤ this")
          .capture_default_str()
          .positive();
      cmd.add_flag("--no-plots", a->no_plots, "do not draw the PNG plots");
      cli::add_out_option(cmd, a->common,
                          "output directory: per_sample.csv, per_light.csv, summary.json, plots/");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cmd.callback([a] {
        gonio::CompareRunOptions o;
        o.samples = a->samples;
        o.reference = a->reference;
        o.out = a->common.out;
        o.force = a->common.force;
        o.channels.sensitivities = a->sensitivities;
        o.channels.spd = a->spd;
        o.channels.observer = a->observer;
        o.matrix = a->matrix;
        if (!a->convention.empty()) {
          o.read.convention = gonio::parse_convention(a->convention);
          if (!o.read.convention)
            throw InputError("--angle-convention", 0, "", "expected ours | specular-positive");
        }
        if (!a->quantity.empty()) {
          o.read.quantity = gonio::parse_quantity(a->quantity);
          if (!o.read.quantity)
            throw InputError("--quantity", 0, "", "expected radiance_factor | brdf | flux_ratio");
        }
        if (a->omega_sr > 0.0) o.read.detector_solid_angle_sr = a->omega_sr;
        const auto method = gonio::parse_cubic_method(a->interpolation);
        if (!method) throw InputError("--interpolation", 0, "", "expected spline | pchip | linear");
        const auto coord = gonio::parse_coordinate(a->coordinate);
        if (!coord) throw InputError("--coordinate", 0, "", "expected specular | absolute");
        if (!(a->reference_uncertainty >= 0.0))
          throw InputError("--reference-uncertainty", 0, "", "must be >= 0");
        o.compare.interpolation = {*method, *coord, a->mirror};
        o.compare.reference_relative_uncertainty = a->reference_uncertainty;
        o.compare.angle_uncertainty = !a->no_angle_uncertainty;
        o.compare.include_flagged = a->include_flagged;
        o.compare.coverage_factor = a->coverage_factor;
        o.plots = !a->no_plots;
        o.command = cli::invocation();
        const gonio::CompareRunResult r = gonio::run_compare(o);
        if (a->common.json) {
          std::cout << r.summary.dump(2) << "\n";
        } else if (!a->common.quiet) {
          const auto& c = r.comparison;
          std::cout << "compared " << c.overall.compared << " of " << c.overall.samples << " samples ("
                    << c.overall.outside_reference << " outside the reference)\n";
          std::cout << std::setprecision(4);
          for (const auto& l : c.lights) {
            std::cout << "  " << l.light_id << ": n " << l.compared;
            for (std::size_t ch = 0; ch < c.channels.size(); ++ch)
              std::cout << "  ΔErr_p(" << c.channels[ch] << ") " << l.delta_err_p[ch] << " %";
            if (l.has_xyz)
              std::cout << "  |ΔY| " << l.abs_rel_delta_y_percent.mean << " %  ΔE_u'v' " << l.delta_uv.mean;
            if (l.has_de00) std::cout << "  ΔE00 " << l.delta_e00.mean;
            std::cout << "\n";
          }
          std::cout << "wrote " << a->common.out << "\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_compare(Registry& r) { r.add(compare_command); }
