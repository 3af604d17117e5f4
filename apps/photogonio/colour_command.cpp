// `photogonio colour delta-e | xyz | checker`: colour differences, tristimulus values of
// reflectance spectra, and the colour-checker evaluation (docs/colour.md).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.h"
#include "commands.h"
#include "photogonio/colour/camera.h"
#include "photogonio/colour/checker.h"
#include "photogonio/colour/checker_csv.h"
#include "photogonio/colour/colorchecker.h"
#include "photogonio/colour/colorimetry.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/colour/colour_tables.h"
#include "photogonio/colour/difference.h"
#include "photogonio/colour/illuminant.h"
#include "photogonio/colour/observer.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/gnuplot_runner.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"

namespace {

using namespace photogonio;
namespace fs = std::filesystem;

std::vector<fs::path> spec_inputs(const std::string& spec) {
  if (colour::parse_standard_illuminant(spec) || spec == "generic") return {};
  return {fs::path(spec)};
}

// ---------------------------------------------------------------------------------------------
struct DeltaEArgs {
  cli::CommonOptions common;
  std::string input;
  std::string formula = "ciede2000";
};

const photogonio::cli::CommandSpec colour_delta_e_command{
    "colour delta-e", "CIE76 or CIEDE2000 colour differences of CIELAB pairs",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<DeltaEArgs>();
      cmd.add_option("input", a->input, "CSV with columns L1,a1,b1,L2,a2,b2 (others are carried through)")
          .required();
      cmd.add_option("--formula", a->formula, "cie76 | ciede2000").capture_default_str();
      cli::add_out_option(cmd, a->common, "output CSV: the input's columns and dE");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        const colour::DeltaEFormula formula = colour::parse_delta_e_formula(a->formula);
        const fs::path out(a->common.out);
        check_output_path(out, {a->common.force, {a->input}});
        const CsvTable t = read_csv(a->input);
        Provenance p;
        p.command = cli::invocation();
        p.inputs = {a->input};
        p.options = {{"formula", a->formula}};
        write_text_atomic(
            out, colour::delta_e_table_csv(t, formula, {"provenance: " + provenance_json(p).dump()}));
        if (!a->common.quiet)
          std::cout << "wrote " << t.row_count() << " differences to " << out.string() << "\n";
      });
    }};

// ---------------------------------------------------------------------------------------------
struct XyzArgs {
  cli::CommonOptions common;
  std::string spectra;
  std::string illuminant = "D65";
  std::string observer = "1931-2";
};

const photogonio::cli::CommandSpec colour_xyz_command{
    "colour xyz", "CIE XYZ, xy, CIELAB and u'v' of reflectance spectra", [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<XyzArgs>();
      cmd.add_option("spectra", a->spectra,
                     "CSV: wavelength_nm, then one reflectance-factor column (0-1) per sample")
          .required();
      cmd.add_option("--illuminant", a->illuminant, "A | D50 | D65 | E | a CSV (wavelength_nm, power)")
          .capture_default_str();
      cmd.add_option("--observer", a->observer, "1931-2 | 1964-10").capture_default_str();
      cli::add_out_option(cmd, a->common, "output CSV: sample,X,Y,Z,x,y,L,a,b,u_prime,v_prime");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cmd.callback([a] {
        const colour::Observer observer = colour::parse_observer(a->observer);
        const fs::path out(a->common.out);
        std::vector<fs::path> inputs{a->spectra};
        for (const auto& f : spec_inputs(a->illuminant)) inputs.push_back(f);
        check_output_path(out, {a->common.force, inputs});
        const colour::Spectrum illuminant = colour::illuminant_from_spec(a->illuminant);
        const CsvTable t = read_csv(a->spectra);
        Provenance p;
        p.command = cli::invocation();
        p.inputs = inputs;
        p.options = {{"illuminant", a->illuminant}, {"observer", a->observer}};
        const auto table =
            colour::xyz_table_csv(t, illuminant, observer, {"provenance: " + provenance_json(p).dump()});
        const std::size_t samples = table.samples;
        write_text_atomic(out, table.csv);
        if (!a->common.quiet)
          std::cout << "wrote XYZ of " << samples << " samples to " << out.string() << "\n";
      });
    }};

// ---------------------------------------------------------------------------------------------
struct CheckerArgs {
  cli::CommonOptions common;
  std::string rgb, matrix;
  std::string camera = "generic";
  std::string illuminant = "D65";
  std::string observer;
  std::string scale = "auto";
  bool white_exact = false;
  double bin_width = 1.0;
  bool no_plot = false;
};

// histogram.png through gnuplot (optional; the CSV is the result). Returns whether it was made.
bool plot_histogram(const fs::path& dir) {
  if (!gnuplot_on_path()) return false;
  const fs::path script = dir / "histogram.gp";
  std::ostringstream gp;
  gp << "set terminal pngcairo size 800,500\n"
     << "set output '" << (dir / "histogram.png").string() << "'\n"
     << "set datafile separator ','\nset key autotitle columnhead\n"
     << "set style data histograms\nset style fill solid 0.8 border -1\nset boxwidth 0.4\n"
     << "set xlabel 'colour difference'\nset ylabel 'patches'\nset xrange [0:*]\nset yrange [0:*]\nset "
        "offsets 0,0,1,0\n"
     << "set title 'ColorChecker: ΔE*ab and ΔE00 per patch'\n"
     << "plot '" << (dir / "histogram.csv").string()
     << "' using ($1+0.5*($2-$1)-0.2*($2-$1)):3 with boxes title 'ΔE*ab', '' using "
        "($1+0.5*($2-$1)+0.2*($2-$1)):4 "
        "with boxes title 'ΔE00'\n";
  write_text_atomic(script, gp.str());
  // The script names its files as `dir` is named: run it from the current directory.
  const bool ok = run_gnuplot({}, {script.string()}).ok() && fs::exists(dir / "histogram.png");
  return ok;
}

const photogonio::cli::CommandSpec colour_checker_command{
    "colour checker",
    "colour-checker evaluation: per-patch CIELAB, ΔE*ab, ΔE00 (built-in default: the generic camera on the "
    "24 built-in patches)",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<CheckerArgs>();
      cmd.add_option(
          "--rgb", a->rgb,
          "CSV: patch,<channels of the matrix>[,X,Y,Z]; a row 'perfect_white' scales (default: simulate)");
      cmd.add_option("--matrix", a->matrix, "M.json from `calibrate matrix` (with --rgb)");
      cmd.add_option("--camera", a->camera, "built-in simulation: generic | SSF.csv").capture_default_str();
      cmd.add_option("--illuminant", a->illuminant,
                     "A | D50 | D65 | E | FILE.csv (reference XYZ and CIELAB white)")
          .capture_default_str();
      cmd.add_option("--observer", a->observer, "1931-2 | 1964-10 (default: the matrix's, else 1931-2)");
      cmd.add_option("--scale", a->scale, "auto | none | white-patch | perfect-white (with --rgb)")
          .capture_default_str();
      cmd.add_flag("--white-exact", a->white_exact,
                   "built-in simulation: M̂ maps the illuminant's white exactly");
      cmd.add_option("--bin-width", a->bin_width, "histogram bin width (ΔE units)")
          .capture_default_str()
          .positive();
      cmd.add_flag("--no-plot", a->no_plot, "do not draw histogram.png");
      cli::add_out_option(cmd, a->common,
                          "output directory (patches.csv, summary.json, histogram.csv, histogram.png)");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cmd.callback([a] {
        if (a->rgb.empty() != a->matrix.empty()) throw InputError("options --rgb and --matrix go together");
        if (!(a->bin_width > 0.0)) throw InputError("option --bin-width must be positive");
        const fs::path out(a->common.out);
        std::vector<fs::path> inputs = spec_inputs(a->illuminant);
        if (!a->rgb.empty()) {
          inputs.push_back(a->rgb);
          inputs.push_back(a->matrix);
        } else {
          for (const auto& f : spec_inputs(a->camera)) inputs.push_back(f);
        }
        if (out.has_parent_path()) fs::create_directories(out.parent_path());
        check_output_path(out, {a->common.force, inputs});
        const colour::Spectrum illuminant = colour::illuminant_from_spec(a->illuminant);

        colour::CheckerEvaluation e;
        std::vector<std::string> channels;
        nlohmann::json matrix_info;
        std::string mode;
        if (a->rgb.empty()) {
          mode = "simulated";
          const colour::Camera camera = colour::camera_from_spec(a->camera);
          colour::SimulatedCheckerOptions o;
          o.observer = colour::parse_observer(a->observer.empty() ? "1931-2" : a->observer);
          o.map_white_exactly = a->white_exact;
          o.histogram_bin_width = a->bin_width;
          const auto sim = colour::simulate_checker(camera, illuminant, colour::colorchecker_patches(), o);
          e = sim.evaluation;
          channels = camera.channels;
          matrix_info = colour::matrix_json(sim.matrix);
        } else {
          mode = "measured";
          const colour::ColourMatrix m = colour::read_matrix_json(a->matrix);
          const colour::Observer observer =
              colour::parse_observer(a->observer.empty() ? m.observer : a->observer);
          const colour::CheckerInput in = colour::read_checker_csv(a->rgb, m.channels, illuminant, observer);
          colour::CheckerOptions o;
          o.histogram_bin_width = a->bin_width;
          o.scaling = colour::parse_camera_scaling(a->scale, in, o.white_patch_name);
          if (o.scaling == colour::CameraScaling::perfect_white) {
            if (!in.perfect_white)
              throw InputError(a->rgb, 0, "patch", "--scale perfect-white needs a row 'perfect_white'");
            o.camera_white = *in.perfect_white;
          }
          e = colour::evaluate_checker(in.names, in.camera, in.xyz, m,
                                       colour::white_point(illuminant, observer), o);
          channels = m.channels;
          matrix_info = colour::matrix_json(m);
        }

        StagedDirectory staged(out);
        write_text_atomic(staged.path() / "patches.csv", colour::checker_patches_csv(e, channels));
        write_text_atomic(staged.path() / "histogram.csv", colour::checker_histogram_csv(e));
        const bool plotted = !a->no_plot && plot_histogram(staged.path());
        if (plotted) {
          // The script named the staging directory; keep only the picture.
          fs::remove(staged.path() / "histogram.gp");
        }
        nlohmann::json summary = colour::checker_summary_json(e);
        summary["mode"] = mode;
        summary["illuminant"] = a->illuminant;
        if (mode == "simulated") summary["camera"] = a->camera;
        summary["matrix"] = matrix_info;
        summary["histogram_png"] = plotted ? nlohmann::json("histogram.png") : nlohmann::json(nullptr);
        summary["patch_source"] =
            "ColorChecker Classic, BabelColor average of 30 charts (D. Pascale, BabelColor 2006/2012)";
        Provenance p;
        p.command = cli::invocation();
        p.inputs = inputs;
        p.options = {{"camera", a->camera}, {"illuminant", a->illuminant},   {"observer", a->observer},
                     {"scale", a->scale},   {"white_exact", a->white_exact}, {"bin_width", a->bin_width}};
        summary["provenance"] = provenance_json(p);
        write_json_atomic(staged.path() / "summary.json", summary);
        staged.commit();

        if (a->common.json) {
          std::cout << summary.dump(2) << "\n";
        } else if (!a->common.quiet) {
          std::cout << std::fixed << std::setprecision(2) << "ColorChecker (" << e.patches.size()
                    << " patches, " << mode << "): ΔE*ab mean " << e.delta_e_ab.mean << ", median "
                    << e.delta_e_ab.median << ", max " << e.delta_e_ab.max << " (" << e.delta_e_ab.max_patch
                    << "); ΔE00 mean " << e.delta_e_00.mean << ", median " << e.delta_e_00.median << ", max "
                    << e.delta_e_00.max << " (" << e.delta_e_00.max_patch << ")\nwrote " << out.string()
                    << "/{patches.csv,summary.json,histogram.csv" << (plotted ? ",histogram.png" : "")
                    << "}\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_colour(Registry& r) {
  r.add(colour_delta_e_command);
  r.add(colour_xyz_command);
  r.add(colour_checker_command);
}
