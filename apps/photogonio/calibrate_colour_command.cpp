// `photogonio calibrate sensitivity | matrix`: camera spectral sensitivities from monochromator
// data [PaperII] and the camera → XYZ matrix M̂ [PaperII, Eq 5], docs/colour.md.
#include <iomanip>
#include <iostream>

#include "command.h"
#include "commands.h"
#include "photogonio/colour/camera.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/colour/illuminant.h"
#include "photogonio/colour/observer.h"
#include "photogonio/colour/sensitivity.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"

namespace {

using namespace photogonio;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
struct SensitivityArgs {
  cli::CommonOptions common;
  std::string responses, bands;
  std::string method = "nnls";
  double step_nm = 2.0;
  double smoothing = 2.0;
};

const photogonio::cli::CommandSpec calibrate_sensitivity_command{
    "calibrate sensitivity",
    "camera spectral sensitivities from monochromator bands ([PaperII, Eq 4], or regularised NNLS)",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<SensitivityArgs>();
      cmd.add_option("--responses", a->responses, "CSV: band,<channel>,... dark-corrected response per band")
          .required();
      cmd.add_option("--bands", a->bands,
                     "CSV: band,wavelength_nm,radiance (each band's measured spectral radiance)")
          .required();
      cmd.add_option("--method", a->method, "nnls (bandwidth-aware, default) | peak ([PaperII, Eq 4])")
          .capture_default_str();
      cmd.add_option("--step", a->step_nm, "nnls: wavelength step of the estimate, nm")
          .capture_default_str()
          .positive();
      cmd.add_option("--smoothing", a->smoothing,
                     "nnls: relative smoothing weight (<= 0: generalised cross-validation)")
          .capture_default_str();
      cli::add_out_option(cmd, a->common,
                          "SSF CSV (wavelength_nm,<channel>...); OUT.json holds bands and provenance");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cmd.callback([a] {
        if (a->method != "nnls" && a->method != "peak")
          throw InputError("option --method: '" + a->method + "' is not a method (nnls or peak)");
        if (!(a->step_nm > 0.0)) throw InputError("option --step must be positive");
        const fs::path out(a->common.out);
        const fs::path sidecar(out.string() + ".json");
        const std::vector<fs::path> inputs{a->responses, a->bands};
        check_output_path(out, {a->common.force, inputs});
        check_output_path(sidecar, {a->common.force, inputs});
        const colour::MonochromatorData data = colour::read_monochromator_csv(a->responses, a->bands);

        nlohmann::json bands = nlohmann::json::array();
        for (const auto& b : data.bands) {
          const colour::BandShape s = colour::band_shape(b.radiance);
          bands.push_back(
              {{"band", b.id}, {"peak_nm", s.peak_nm}, {"fwhm_nm", s.fwhm_nm}, {"integral", s.integral}});
        }
        colour::Camera camera;
        nlohmann::json method{{"name", a->method}};
        if (a->method == "peak") {
          camera = colour::sensitivity_peak_estimate(data);
          method["formula"] = "Q_k(peak) = C_k / sum L dlambda [PaperII, Eq 4]";
        } else {
          colour::NnlsSensitivityOptions o;
          o.grid_step_nm = a->step_nm;
          o.relative_smoothing = a->smoothing;
          const auto r = colour::sensitivity_nnls_estimate(data, o);
          camera = r.camera;
          method["formula"] = "min |A q - c|^2 + alpha^2 |D2 q|^2, q >= 0 (Lawson-Hanson NNLS)";
          method["step_nm"] = a->step_nm;
          method["relative_smoothing"] = r.relative_smoothing;
          method["residual_rms"] = r.residual_rms;
        }
        Provenance p;
        p.command = cli::invocation();
        p.inputs = inputs;
        p.options = {{"method", a->method}, {"step_nm", a->step_nm}, {"smoothing", a->smoothing}};
        const nlohmann::json prov = provenance_json(p);
        const std::string csv = colour::camera_csv(
            camera,
            {"camera spectral sensitivities, method " + a->method + " (photogonio calibrate sensitivity)",
             "provenance: " + prov.dump()});
        const nlohmann::json side{
            {"channels", camera.channels}, {"bands", bands}, {"method", method}, {"provenance", prov}};
        StagedFile staged_csv(out);
        write_text_atomic(staged_csv.path(), csv);
        write_json_atomic(sidecar, side);
        staged_csv.commit();
        if (a->common.json) {
          std::cout << side.dump(2) << "\n";
        } else if (!a->common.quiet) {
          std::cout << "band      peak_nm  fwhm_nm\n" << std::fixed << std::setprecision(1);
          for (const auto& b : bands)
            std::cout << std::left << std::setw(9) << b["band"].get<std::string>() << std::right
                      << std::setw(8) << b["peak_nm"].get<double>() << std::setw(9)
                      << b["fwhm_nm"].get<double>() << "\n";
          std::cout << "wrote " << camera.channel_count() << " sensitivity curves ("
                    << camera.sensitivity[0].size() << " wavelengths) to " << out.string() << " and "
                    << sidecar.string() << "\n";
        }
      });
    }};

// ---------------------------------------------------------------------------------------------
struct MatrixArgs {
  cli::CommonOptions common;
  std::string sensitivities, patches;
  std::string observer = "1931-2";
  std::string white, weight;
};

const photogonio::cli::CommandSpec calibrate_matrix_command{
    "calibrate matrix", "the camera → CIE XYZ matrix M̂ by least squares [PaperII, Eq 5]",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<MatrixArgs>();
      cmd.add_option("--sensitivities", a->sensitivities,
                     "SSF CSV (wavelength_nm,<channel>...) or 'generic'");
      cmd.add_option("--patches", a->patches,
                     "instead: CSV patch,<channel>...,X,Y,Z of paired camera/XYZ values");
      cmd.add_option("--observer", a->observer, "1931-2 | 1964-10").capture_default_str();
      cmd.add_option(
          "--white", a->white,
          "map a white exactly: A|D50|D65|E|FILE.csv with --sensitivities, a patch name with --patches");
      cmd.add_option("--weight-illuminant", a->weight,
                     "with --sensitivities: fit the colour signals under this light");
      cli::add_out_option(cmd, a->common, "M.json");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cmd.callback([a] {
        if (a->sensitivities.empty() == a->patches.empty())
          throw InputError("give exactly one of --sensitivities and --patches");
        const colour::Observer observer = colour::parse_observer(a->observer);
        const fs::path out(a->common.out);
        std::vector<fs::path> inputs;
        for (const std::string* s : {&a->sensitivities, &a->patches, &a->white, &a->weight})
          if (!s->empty() && *s != "generic" && !colour::parse_standard_illuminant(*s) &&
              !(s == &a->white && !a->patches.empty()))
            inputs.emplace_back(*s);
        check_output_path(out, {a->common.force, inputs});
        colour::ColourMatrix m;
        if (!a->sensitivities.empty()) {
          const colour::Camera camera = colour::camera_from_spec(a->sensitivities);
          colour::MatrixFitOptions o;
          colour::Spectrum weight;
          if (!a->weight.empty()) {
            weight = colour::illuminant_from_spec(a->weight);
            o.illuminant = &weight;
          }
          if (!a->white.empty()) {
            const colour::WhitePair w =
                colour::raw_white(camera, colour::illuminant_from_spec(a->white), observer);
            o.white_camera = w.camera;
            o.white_xyz = w.xyz;
          }
          m = colour::fit_matrix_from_sensitivities(camera, observer, o);
        } else {
          const CsvTable t = read_csv(a->patches);
          const std::size_t patch_col = t.column_index("patch");
          std::vector<std::string> channels;
          std::vector<std::size_t> cols;
          for (std::size_t i = 0; i < t.header.size(); ++i)
            if (i != patch_col && t.header[i] != "X" && t.header[i] != "Y" && t.header[i] != "Z") {
              channels.push_back(t.header[i]);
              cols.push_back(i);
            }
          if (channels.empty()) throw InputError(t.source, 0, "", "no camera channel columns");
          const auto p = static_cast<Eigen::Index>(t.row_count());
          Eigen::MatrixXd cam(p, static_cast<Eigen::Index>(cols.size())), xyz(p, 3);
          std::optional<std::vector<double>> white_cam;
          std::optional<colour::XYZ> white_xyz;
          for (std::size_t r = 0; r < t.row_count(); ++r) {
            const auto i = static_cast<Eigen::Index>(r);
            for (std::size_t k = 0; k < cols.size(); ++k)
              cam(i, static_cast<Eigen::Index>(k)) = t.number(r, cols[k]);
            xyz(i, 0) = t.number(r, "X");
            xyz(i, 1) = t.number(r, "Y");
            xyz(i, 2) = t.number(r, "Z");
            if (!a->white.empty() && t.text(r, patch_col) == a->white) {
              white_cam = std::vector<double>{};
              for (Eigen::Index k = 0; k < cam.cols(); ++k) white_cam->push_back(cam(i, k));
              white_xyz = colour::XYZ{xyz(i, 0), xyz(i, 1), xyz(i, 2)};
            }
          }
          if (!a->white.empty() && !white_cam)
            throw InputError(t.source, 0, "patch", "no patch named '" + a->white + "' for --white");
          m = colour::fit_matrix_from_patches(channels, cam, xyz, white_cam, white_xyz);
          m.observer = a->observer;
        }
        nlohmann::json j = colour::matrix_json(m);
        if (!a->white.empty()) j["white"] = a->white;
        if (!a->weight.empty()) j["weight_illuminant"] = a->weight;
        Provenance p;
        p.command = cli::invocation();
        p.inputs = inputs;
        p.options = {{"observer", a->observer},
                     {"white", a->white},
                     {"weight_illuminant", a->weight},
                     {"sensitivities", a->sensitivities},
                     {"patches", a->patches}};
        j["provenance"] = provenance_json(p);
        write_json_atomic(out, j);
        if (a->common.json) {
          std::cout << j.dump(2) << "\n";
        } else if (!a->common.quiet) {
          std::cout << "M̂ (" << m.method << "), XYZ = M · camera:\n" << std::fixed << std::setprecision(5);
          for (Eigen::Index i = 0; i < 3; ++i) {
            std::cout << "  "
                      << "XYZ"[i] << ":";
            for (Eigen::Index k = 0; k < m.to_xyz.cols(); ++k)
              std::cout << " " << std::setw(10) << m.to_xyz(i, k);
            std::cout << "\n";
          }
          std::cout << "residual RMS " << std::setprecision(6) << m.residual_rms << " (relative "
                    << m.residual_relative << ")\nwrote " << out.string() << "\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_calibrate_colour(Registry& r) {
  r.add(calibrate_sensitivity_command);
  r.add(calibrate_matrix_command);
}
