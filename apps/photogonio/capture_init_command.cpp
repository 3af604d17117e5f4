// `photogonio capture init`: photographs and a setup → a capture manifest (docs/measure.md,
// "From photographs to a manifest").
#include <iostream>

#include "command.h"
#include "commands.h"
#include "photogonio/core/enum_names.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/imaging/image_io.h"
#include "photogonio/measure/capture_init.h"
#include "photogonio/measure/capture_preview.h"

namespace {

using namespace photogonio;
namespace fs = std::filesystem;

struct CaptureInitArgs {
  cli::CommonOptions common;
  std::vector<std::string> photos, darks;
  std::string setup, lights_from = "name", reference = "auto", reference_factor, preview;
  bool refine_setup = false;
  double tolerance_deg = 0.5;
};

const photogonio::cli::CommandSpec capture_init_command{
    "capture init",
    "write a capture manifest from photographs: images grouped by light, strips, reference, columns",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<CaptureInitArgs>();
      cmd.add_option("photo", a->photos,
                     "the photographs: files or folders (dark frames named dark* among them)")
          .required();
      cmd.add_option("--setup", a->setup, "the setup (SETUP.toml, docs/geometry.md)").required();
      cli::add_out_option(cmd, a->common, "the manifest to write (MANIFEST.toml)");
      cmd.add_option(
          "--lights-from", a->lights_from,
          "name (a light id of the setup in each file name, default) or a CSV file,light_id[,exposure_s]");
      cmd.add_option("--dark", a->darks,
                     "dark frames: files or folders (matched to the images by exposure time)");
      cmd.add_option("--reference", a->reference,
                     "which strip is the reference white: auto (its profile, default), above or below");
      cmd.add_option("--reference-factor", a->reference_factor,
                     "the reference white's radiance factor: a number (0.9) or a spectrum CSV");
      cmd.add_option("--preview", a->preview, "also write a PNG contact sheet of what was detected");
      cmd.add_flag("--refine-setup", a->refine_setup,
                   "fit the camera distance, focal length, principal point x, yaw and each light's theta_L "
                   "to the pictures; write SETUP.refined.toml beside the manifest, which then uses it");
      cmd.add_option("--geometry-tolerance-deg", a->tolerance_deg,
                     "largest disagreement of an edge with the setup, in degrees of theta_S (0: no check)")
          .capture_default_str()
          .at_least(0);
      cli::add_force_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cmd.callback([a] {
        const fs::path out(a->common.out);
        check_output_path(out, {a->common.force, {}});
        if (!a->preview.empty()) check_output_path(a->preview, {a->common.force, {}});
        if (!a->preview.empty() &&
            fs::weakly_canonical(fs::absolute(a->preview)) == fs::weakly_canonical(fs::absolute(out)))
          throw InputError("--preview", 0, "", "is the same file as --out");
        measure::CaptureInitOptions o;
        for (const auto& p : a->photos) o.scan.photos.emplace_back(p);
        for (const auto& p : a->darks) o.scan.darks.emplace_back(p);
        o.scan.lights_from = a->lights_from;
        o.scan.exclude = {out};
        if (!a->preview.empty()) o.scan.exclude.emplace_back(a->preview);
        o.setup = a->setup;
        o.manifest = out;
        o.reference = parse_enum<measure::ReferenceSide>(a->reference, "--reference");
        o.reference_factor = a->reference_factor;
        o.geometry.tolerance_deg = a->tolerance_deg;
        o.refine_setup = a->refine_setup;
        o.command = cli::invocation();
        const measure::CaptureInitResult r = measure::capture_init(o);

        std::vector<fs::path> inputs{o.setup};
        if (a->lights_from != "name") inputs.emplace_back(a->lights_from);
        for (const auto& l : r.scan.lights)
          for (const auto& im : l.images) inputs.push_back(im.file);
        for (const auto& d : r.scan.darks) inputs.push_back(d.file);
        check_output_path(out, {a->common.force, inputs});
        if (!r.refined_setup.empty()) check_output_path(r.refined_setup, {a->common.force, inputs});
        if (!a->preview.empty()) {
          check_output_path(a->preview, {a->common.force, inputs});
          imaging::write_image8(a->preview, measure::capture_preview(r));
        }
        try {
          if (!r.refined_setup.empty()) write_text_atomic(r.refined_setup, r.refined_setup_text);
          write_text_atomic(out, r.manifest_text);
        } catch (...) {
          if (!a->preview.empty()) fs::remove(a->preview);
          if (!r.refined_setup.empty()) fs::remove(r.refined_setup);
          throw;
        }
        if (a->common.json) {
          nlohmann::json j = r.summary();
          j["out"] = out.string();
          if (!a->preview.empty()) j["preview"] = a->preview;
          std::cout << j.dump(2) << "\n";
        } else {
          std::cout << "wrote " << out.string() << ": " << r.lights.size() << " lights, sample rows ["
                    << r.sample_rows.begin << ", " << r.sample_rows.end << "), reference rows ["
                    << r.reference_rows.begin << ", " << r.reference_rows.end << ") ("
                    << (r.reference_below ? "below" : "above") << "), columns [" << r.column_begin << ", "
                    << r.column_end << ")\n";
          std::cout << measure::format_geometry_check(r.refined_check ? *r.refined_check : r.geometry);
          if (!r.refined_setup.empty())
            std::cout << measure::format_refinement(*r.refinement) << "wrote " << r.refined_setup.string()
                      << " (the manifest's setup)\n";
          for (const auto& w : r.warnings) std::cout << "warning: " << w << "\n";
          if (!a->preview.empty()) std::cout << "wrote " << a->preview << "\n";
        }
      });
    }};

}  // namespace

void photogonio::cli::register_capture_init(Registry& r) { r.add(capture_init_command); }
