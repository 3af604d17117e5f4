// Renders: the run's own (DIR/renders: the truth beside every fit with ΔE00 maps) and, when
// asked, each fitted model on a sphere in the procedural studio.
#include <cmath>

#include "photogonio/fit/fit.h"
#include "photogonio/render/display_colour.h"
#include "photogonio/render/image_output.h"
#include "photogonio/render/integrator.h"
#include "photogonio/report/html.h"
#include "photogonio/report/sections.h"

namespace photogonio::report {

namespace fs = std::filesystem;

std::string renders_section(const RunData& run, const ReportOptions& options, PageCounters& page) {
  std::string body;
  const auto& cmp = run.render_comparison;
  bool side_by_side = false;
  for (const auto& png : run.render_pngs)
    if (png.filename() == "side_by_side.png") {
      side_by_side = true;
      std::string how =
          "the ground truth, then every fitted model, in the same scene with the same random numbers";
      if (cmp.is_object()) {
        if (cmp.contains("spp") && cmp.contains("width"))
          how += " (" + cmp["width"].dump() + " px, " + cmp["spp"].dump() + " samples per pixel, seed " +
                 cmp.value("seed", nlohmann::json(1)).dump() + ")";
      }
      body += paragraph("Top row: " + how +
                        ". Bottom row: the ΔE00 difference of each fit from the truth "
                        "(Paper VII Fig 9–11).") +
              render_figure(read_bytes(png), "Truth and fits side by side (top), ΔE00 maps (bottom)", page);
    }
  if (side_by_side && cmp.is_object() && cmp.contains("fits") && cmp["fits"].is_array()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& f : cmp["fits"]) {
      if (!f.is_object()) continue;
      std::vector<std::string> row{f.value("label", std::string("?"))};
      for (const char* key : {"delta_e00_mean", "delta_e00_median", "delta_e00_max"})
        row.push_back(f.contains(key) && f[key].is_number() ? fmt(f[key].get<double>(), 3) : "–");
      rows.push_back(row);
    }
    std::string floor;
    if (cmp.contains("noise_floor") && cmp["noise_floor"].is_object()) {
      const auto& n = cmp["noise_floor"];
      std::vector<std::string> row{"noise floor: the truth rendered twice (seeds " +
                                   (n.contains("seeds") ? n["seeds"].dump() : std::string("?")) + ")"};
      for (const char* key : {"delta_e00_mean", "delta_e00_median", "delta_e00_max"})
        row.push_back(n.contains(key) && n[key].is_number() ? fmt(n[key].get<double>(), 3) : "–");
      floor = row[1];
      rows.push_back(row);
    }
    body += html_table({"fit", "mean ΔE00", "median ΔE00", "max ΔE00"}, rows);
    if (!floor.empty())
      body += paragraph(
          "Noise floor: the truth rendered twice with different seeds differs by a mean ΔE00 of " + floor +
          ". A fit's ΔE00 well above it shows model error; the fits share the truth's random "
          "numbers, so the noise in their maps is smaller than this bound.");
  }
  if (!side_by_side)
    for (const auto& png : run.render_pngs)
      body += render_figure(read_bytes(png), png.filename().string(), page);
  if (options.render && !run.fits.empty()) {
    body += paragraph("Each fitted model on a sphere in the procedural studio (" +
                      std::to_string(options.render_size_px) + " px, " + std::to_string(options.render_spp) +
                      " samples per pixel, MIS, seed " + std::to_string(options.seed) +
                      "), shown at its natural size.") +
            "<div class=\"renders\">";
    for (const auto& f : run.fits) {
      try {
        auto refl = std::make_shared<render::ModelReflectance>(f.model, f.label);
        render::SceneOptions so;
        so.width_px = so.height_px = options.render_size_px;
        so.lighting.kind = "studio";
        const auto scene = render::sphere_scene(refl, so);
        render::RenderOptions ro;
        ro.samples_per_pixel = options.render_spp;
        ro.seed = options.seed;
        const auto img = render::render(scene, ro);
        std::optional<colour::ColourMatrix> matrix;
        if (run.matrix && run.matrix->measured) matrix = run.matrix->matrix;
        const auto mode = matrix ? render::ColourMode::srgb : render::ColourMode::camera;
        const auto t = render::make_colour_transform(mode, img.channel_names, matrix);
        const auto bytes = render::to_srgb8(render::to_output_space(img, t), t.output_channels(),
                                            1.0 / scene.white_radiance(), render::ToneMap::clip);
        const std::string png = render::encode_png(img.width, img.height, t.output_channels(), bytes);
        body += render_figure(png, f.label, page);
      } catch (const std::exception& e) {
        page.notes.push_back("render of " + f.label + " failed: " + e.what());
      }
    }
    body += "</div>";
  }
  if (body.empty())
    return unavailable("no renders in DIR/renders, and rendering the fitted models was switched off");
  return body;
}

}  // namespace photogonio::report
