// `photogonio render MATERIAL --out X.png`: a physically based picture of a material (a MODEL.json,
// a FitResult JSON, a MERL .binary or a built-in simulator material) on a sphere, the test object
// or the setup's cylinder; with --compare FIT.json..., the ground truth beside fitted models with
// ΔE00 difference images (--out is then a directory).
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "command.h"
#include "commands.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/colour/illuminant.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/core/units.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/jobs/simulator_reflectance.h"
#include "photogonio/jobs/truth_comparison.h"
#include "photogonio/render/comparison.h"
#include "photogonio/render/image_output.h"
#include "photogonio/render/integrator.h"
#include "photogonio/simulate/camera_view.h"
#include "photogonio/simulate/material.h"

namespace {

using namespace photogonio;
namespace fs = std::filesystem;

using jobs::SimulatorReflectance;

struct RenderArgs {
  cli::CommonOptions common;
  std::string material;
  std::vector<std::string> compare;
  std::string scene = "sphere";
  std::string light = "studio";
  std::string light_id;
  std::vector<double> light_dir;
  double strength = 1.0;
  std::string setup;
  int width = 512, height = 512, spp = 64, bounces = 3, threads = 0;
  std::string sampling = "mis";
  std::string sampler = "sobol";
  std::string colour_mode = "srgb";
  std::string matrix;
  std::string camera = "rgb";
  std::string spd = "A";
  double exposure_ev = 0.0;
  std::string tonemap = "clip";
  double max_de = 10.0;
  bool background = true;
};

std::string label_of(const std::string& spec, const render::Reflectance& r) {
  if (jobs::is_builtin_material(spec)) return spec;
  const auto d = r.description();
  const auto colon = d.find(':');
  return colon == std::string::npos ? d : d.substr(0, colon);
}

// The camera a model defined per wavelength is seen through: --camera unless "rgb" (which has no
// sensitivities: the model's own camera and light then apply).
std::string model_camera(const RenderArgs& a) { return a.camera == "rgb" ? std::string() : a.camera; }

void run_render(const RenderArgs& a) {
  const fs::path out = a.common.out;
  std::vector<fs::path> inputs;
  for (const auto& s : std::vector<std::string>{a.material, a.setup, a.matrix, a.light})
    if (!s.empty() && fs::exists(s)) inputs.push_back(s);
  for (const auto& s : a.compare) inputs.push_back(s);
  const bool comparing = !a.compare.empty();
  if (comparing) {
    check_output_path(out, {a.common.force, inputs});
  } else {
    if (out.extension() != ".png")
      throw InputError(out.string(), 0, "--out", "a render's --out must end in .png");
    const auto paths = render::render_output_paths(out);
    for (const auto& p : {paths.png, paths.linear, paths.json})
      check_output_path(p, {a.common.force, inputs});
  }
  std::optional<geometry::Setup> setup;
  if (!a.setup.empty()) setup = geometry::load_setup(a.setup);

  render::SceneOptions so;
  so.width_px = a.width;
  so.height_px = a.height;
  so.lighting.kind = a.light;
  so.lighting.strength = a.strength;
  so.lighting.light_id = a.light_id;
  if (!a.light_dir.empty()) so.lighting.direction = render::light_direction(a.light_dir);
  if (a.width < 1 || a.height < 1 || a.width > 16384 || a.height > 16384)
    throw InputError("--width/--height", 0, "", "image size must be 1..16384 pixels");
  auto make = [&](std::shared_ptr<const render::Reflectance> m) {
    return render::make_scene(a.scene, std::move(m), so, setup ? &*setup : nullptr);
  };
  render::RenderOptions ro;
  ro.samples_per_pixel = a.spp;
  ro.max_bounces = a.bounces;
  ro.seed = a.common.seed;
  ro.sampling = render::parse_sampling(a.sampling);
  ro.sequence = parse_enum<render::SampleSequence>(a.sampler, "--sampler");
  ro.threads = a.threads;
  ro.environment_background = a.background;
  if (!a.common.quiet) ro.progress = render::stderr_progress_bar("render");
  const auto mode = render::parse_colour_mode(a.colour_mode);
  render::DisplayOptions display;
  display.tone_map = render::parse_tone_map(a.tonemap);

  // A built-in material is kept as such, so that it can borrow a fit's sampler below.
  std::shared_ptr<SimulatorReflectance> builtin;
  if (jobs::is_builtin_material(a.material))
    builtin = std::make_shared<SimulatorReflectance>(simulate::make_material(a.material),
                                                     simulate::camera_choice(a.camera),
                                                     colour::illuminant_from_spec(a.spd));
  const std::shared_ptr<const render::Reflectance> truth =
      builtin ? builtin
              : render::load_reflectance(a.material, model_camera(a), model_camera(a).empty() ? "" : a.spd);
  const render::Scene probe = make(truth);
  display.exposure = std::pow(2.0, a.exposure_ev) / probe.white_radiance();
  std::optional<colour::ColourMatrix> matrix;
  if (auto chosen = render::display_matrix(a.matrix, a.material, truth->channels()))
    matrix = std::move(chosen->matrix);
  const auto colour = render::make_colour_transform(mode, truth->channels(), matrix);
  nlohmann::json meta{{"scene", a.scene},
                      {"lighting", probe.environment ? probe.environment->description() : a.light},
                      {"white_radiance", probe.white_radiance()},
                      {"sampling", render::sampling_name(ro.sampling)},
                      {"sampler", std::string(enum_name(ro.sequence))},
                      {"max_bounces", a.bounces},
                      {"seed", a.common.seed},
                      {"material", truth->description()},
                      {"material_sampling", truth->sampling_name()}};
  Provenance prov{cli::invocation(), inputs, {}, a.common.seed};
  prov.options = {{"scene", a.scene},    {"light", a.light}, {"width", a.width},
                  {"height", a.height},  {"spp", a.spp},     {"colour", a.colour_mode},
                  {"camera", a.camera},  {"spd", a.spd},     {"sampling", a.sampling},
                  {"sampler", a.sampler}};
  meta["provenance"] = provenance_json(prov);

  if (!comparing) {
    ro.progress =
        a.common.quiet ? nullptr : render::stderr_progress_bar("render " + label_of(a.material, *truth));
    const auto img = render::render(probe, ro);
    const auto w = render::write_render(out, img, colour, display, meta);
    if (a.common.json)
      std::cout << nlohmann::json{{"png", w.png},
                                  {"linear", w.linear},
                                  {"json", w.json},
                                  {"time_s", img.time_s}}
                       .dump(2)
                << "\n";
    else if (!a.common.quiet)
      std::cout << "wrote " << w.png.string() << ", " << w.linear.string() << ", " << w.json.string() << " ("
                << img.time_s << " s)\n";
    return;
  }
  const render::ComparisonEntry truth_entry{label_of(a.material, *truth), truth};
  std::vector<render::ComparisonEntry> fits;
  for (const auto& f : a.compare) {
    auto m = render::load_reflectance(f, model_camera(a), model_camera(a).empty() ? "" : a.spd);
    std::string label = label_of(f, *m);
    if (label == truth_entry.label) label = fs::path(f).stem().string();
    for (const auto& e : fits)
      if (e.label == label) label = fs::path(f).stem().string();
    fits.push_back({label, m});
  }
  jobs::TruthComparisonOptions co;
  co.make_scene = make;
  co.render = ro;
  co.quiet = a.common.quiet;
  co.colour = colour;
  co.display = display;
  co.white_level = probe.white_radiance();
  co.max_de = a.max_de;
  co.metadata = meta;
  StagedDirectory staged(out);
  const auto summary = jobs::render_truth_comparison(staged.path(), truth_entry, builtin, fits, co);
  staged.commit();
  if (a.common.json) {
    std::cout << summary["fits"].dump(2) << "\n";
  } else if (!a.common.quiet) {
    for (const auto& f : summary["fits"])
      std::cout << f["label"].get<std::string>() << ": mean ΔE00 " << f["delta_e00_mean"].get<double>()
                << "\n";
    std::cout << "wrote " << out.string() << "/side_by_side.png\n";
  }
}

const photogonio::cli::CommandSpec render_command{
    "render", "render a material (MODEL.json, FIT JSON, MERL .binary or built-in) as a picture",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<RenderArgs>();
      cmd.add_option("material", a->material,
                     "MODEL.json, a FIT JSON, a MERL .binary, or a built-in simulator material")
          .required();
      cmd.add_option("--compare", a->compare,
                     "fitted models to show beside MATERIAL (the ground truth); --out is a directory")
          .expected(1, 64);
      cli::add_out_option(cmd, a->common, "output PNG (with .exr and .json beside it), or directory");
      cmd.add_option("--scene", a->scene, "sphere | object | cylinder").capture_default_str();
      cmd.add_option("--light", a->light,
                     "studio | uniform | point | directional | setup (cylinder) | an .exr/.hdr map")
          .capture_default_str();
      cmd.add_option("--light-id", a->light_id, "with --light setup: which light of the setup");
      cmd.add_option("--light-dir", a->light_dir, "point/directional light direction x,y,z").delimiter(',');
      cmd.add_option("--strength", a->strength, "radiance scale of the lighting")
          .capture_default_str()
          .at_least(0);
      cmd.add_option("--setup", a->setup, "setup TOML for --scene cylinder (default: the built-in one)");
      cmd.add_option("--width", a->width, "image width (px)").capture_default_str().at_least(1);
      cmd.add_option("--height", a->height, "image height (px; the cylinder keeps the camera's aspect)")
          .capture_default_str()
          .at_least(1);
      cmd.add_option("--spp", a->spp, "samples per pixel").capture_default_str().at_least(1);
      cmd.add_option("--bounces", a->bounces, "path length (1 = direct light only)")
          .capture_default_str()
          .at_least(1);
      cmd.add_option("--sampling", a->sampling, "mis | material | light").capture_default_str();
      cmd.add_option("--sampler", a->sampler, "sobol (scrambled low-discrepancy points) | independent")
          .capture_default_str();
      cmd.add_option("--threads", a->threads, "threads (0 = all cores)").capture_default_str().at_least(0);
      cmd.add_option("--colour", a->colour_mode,
                     "srgb (display colour: M̂ of --matrix or the run's camera_to_xyz.json) | camera")
          .capture_default_str();
      cmd.add_option("--matrix", a->matrix, "the camera's M.json (M̂: camera channels → XYZ)");
      cmd.add_option(
             "--camera", a->camera,
             "built-in materials and models defined per wavelength (thin-film): rgb | generic | SSF.csv "
             "(rgb: a thin-film model keeps its own camera)")
          .capture_default_str();
      cmd.add_option("--spd", a->spd,
                     "built-in materials (and thin-film with --camera): the light's SPD (A, D65, ... or CSV)")
          .capture_default_str();
      cmd.add_option("--exposure", a->exposure_ev, "exposure in stops relative to the scene's white")
          .capture_default_str();
      cmd.add_option("--tonemap", a->tonemap, "clip | reinhard").capture_default_str();
      cmd.add_option("--max-de", a->max_de, "ΔE00 at the top of the difference colour scale")
          .capture_default_str()
          .positive();
      cmd.add_flag("!--no-background", a->background, "black background instead of the environment");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cli::add_seed_option(cmd, a->common);
      cmd.callback([a] { run_render(*a); });
    }};

}  // namespace

void photogonio::cli::register_render(Registry& r) { r.add(render_command); }
