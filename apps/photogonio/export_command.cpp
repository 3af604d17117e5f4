// `photogonio export mitsuba MODEL_OR_FIT.json --out scene.xml`: a Mitsuba 3 scene of a model's
// material (its Mitsuba stand-in, with the stand-in's error); `photogonio export merl` is the
// same command as `photogonio merl export`; `photogonio export alta IN --out F` writes ALTA's
// text data format of a SampleTable or a tabulated model; `photogonio export brdf-explorer
// MODEL.json --out F.brdf` the model as a Disney BRDF Explorer shader; `photogonio export blender
// MODEL_OR_FIT.json --out scene.py` a Blender (Cycles) scene script with the model's stand-in.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "command.h"
#include "commands.h"
#include "photogonio/brdf/registry.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/measure/alta_export.h"
#include "photogonio/measure/sample_table.h"
#include "photogonio/render/blender_export.h"
#include "photogonio/render/brdf_explorer_export.h"
#include "photogonio/render/display_colour.h"
#include "photogonio/render/image_output.h"
#include "photogonio/render/mitsuba_export.h"

namespace {

using namespace photogonio;
namespace fs = std::filesystem;

struct ExportArgs {
  cli::CommonOptions common;
  std::string model;
  std::string scene = "sphere";
  std::string light = "studio";
  std::vector<double> light_dir;
  double strength = 1.0;
  int width = 512, height = 512, spp = 64, bounces = 3;
  std::string colour_mode = "srgb";
  std::string matrix;
  std::size_t pairs = 16384;
  bool background = true;
};

void run_export(const ExportArgs& a) {
  const fs::path out = a.common.out;
  if (out.extension() != ".xml")
    throw InputError(out.string(), 0, "--out", "the Mitsuba scene's --out must end in .xml");
  std::vector<fs::path> inputs{a.model};
  if (!a.matrix.empty()) inputs.push_back(a.matrix);
  if (fs::path(a.light).has_extension()) inputs.push_back(a.light);
  const std::string scene = a.scene == "test-object" ? "object" : a.scene;
  if (scene != "sphere" && scene != "object")
    throw InputError(
        "--scene", 0, "",
        "Mitsuba export supports the scenes sphere and object (test-object), not '" + a.scene + "'");

  render::MitsubaSceneOptions o;
  o.scene = scene;
  o.lighting.kind = a.light;
  o.lighting.strength = a.strength;
  if (!a.light_dir.empty()) o.lighting.direction = render::light_direction(a.light_dir);
  o.width_px = a.width;
  o.height_px = a.height;
  o.spp = a.spp;
  o.bounces = a.bounces;
  o.seed = a.common.seed;
  o.background = a.background;
  o.file_stem = out.stem().string();
  if (a.pairs < 256) throw InputError("--pairs", 0, "", "at least 256 direction pairs are needed");

  // Everything that will be written is checked before any work.
  const fs::path dir = out.parent_path();
  std::vector<fs::path> targets{out};
  if (scene == "object") targets.push_back(dir / (o.file_stem + "_object.ply"));
  const bool map_light = a.light == "studio" || fs::path(a.light).has_extension();
  if (map_light) {
    targets.push_back(dir / (o.file_stem + "_envmap" + (render::have_exr_writer() ? ".exr" : ".pfm")));
  }
  for (const auto& t : targets) check_output_path(t, {a.common.force, inputs});

  const auto model = brdf::load_model(a.model);
  std::optional<colour::ColourMatrix> matrix;
  if (auto chosen = render::display_matrix(a.matrix, a.model, model->channels()))
    matrix = std::move(chosen->matrix);
  const auto colour =
      render::make_colour_transform(render::parse_colour_mode(a.colour_mode), model->channels(), matrix);
  o.colour_space = colour.mode == render::ColourMode::camera
                       ? "the model's camera channels (" + std::to_string(model->channel_count()) +
                             "), written unchanged as linear RGB"
                       : "linear sRGB (D65): " + colour.description;
  o.material_description = a.model + " (" + model->name() + ")";

  const auto fit = render::fit_mitsuba_standin(*model, colour.to_output, a.pairs, a.common.seed);
  Provenance prov{cli::invocation(), inputs, {}, a.common.seed};
  prov.options = {{"scene", scene},         {"light", a.light},
                  {"strength", a.strength}, {"width", a.width},
                  {"height", a.height},     {"spp", a.spp},
                  {"bounces", a.bounces},   {"colour", a.colour_mode},
                  {"pairs", a.pairs},       {"background", a.background}};
  o.provenance = provenance_json(prov);
  const auto result = render::mitsuba_scene(fit, o);

  // Staged beside their targets and renamed only when all are written: no half-written scene.
  std::vector<std::unique_ptr<StagedFile>> staged;
  std::vector<fs::path> written{out};
  auto stage = [&](const fs::path& target, const std::string& bytes) {
    staged.push_back(std::make_unique<StagedFile>(target));
    std::ofstream f(staged.back()->path(), std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f.flush()) throw InputError(target.string(), 0, "", "cannot be written");
  };
  stage(out, result.xml);
  for (const auto& f : result.files) {
    stage(dir / f.name, f.bytes);
    written.push_back(dir / f.name);
  }
  for (auto& s : staged) s->commit();

  const auto split = render::blend_split(fit.standin);
  if (a.common.json) {
    nlohmann::json files = nlohmann::json::array();
    for (const auto& w : written) files.push_back(w.string());
    std::cout << nlohmann::json{{"xml", out.string()},
                                {"files", files},
                                {"mapping", fit.mapping},
                                {"exact", fit.exact},
                                {"relative_error", fit.relative_error},
                                {"distribution", render::distribution_name(fit.standin.distribution)},
                                {"alpha", fit.standin.alpha},
                                {"diffuse", fit.standin.diffuse},
                                {"specular", fit.standin.specular},
                                {"blend_weight", split.weight},
                                {"colour", o.colour_space}}
                     .dump(2)
              << "\n";
  } else if (!a.common.quiet) {
    std::cout << "stand-in: " << fit.mapping << "\n"
              << "stand-in relative error: " << 100.0 * fit.relative_error << " %"
              << (fit.exact ? " (exact mapping)" : "") << "\n";
    for (const auto& w : written) std::cout << "wrote " << w.string() << "\n";
  }
  if (fit.relative_error > 0.25 && !a.common.quiet)
    std::cerr << "warning: no Mitsuba BSDF of this form represents the model well (relative error "
              << 100.0 * fit.relative_error
              << " %); Mitsuba's picture will differ from `photogonio render`\n";
}

const photogonio::cli::CommandSpec export_mitsuba_command{
    "export mitsuba", "write a Mitsuba 3 scene (XML) of a model's material, with the stand-in's error",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<ExportArgs>();
      cmd.add_option("model", a->model, "MODEL.json or a FIT JSON (its model)").required();
      cli::add_out_option(cmd, a->common, "scene.xml (a PLY mesh and an EXR map may be written beside it)");
      cmd.add_option("--scene", a->scene, "sphere | object (= test-object)").capture_default_str();
      cmd.add_option("--light", a->light, "studio | uniform | point | directional | an .exr/.hdr map")
          .capture_default_str();
      cmd.add_option("--light-dir", a->light_dir, "point/directional light direction x,y,z").delimiter(',');
      cmd.add_option("--strength", a->strength, "radiance scale of the lighting")
          .capture_default_str()
          .at_least(0);
      cmd.add_option("--width", a->width, "image width (px)").capture_default_str().at_least(1);
      cmd.add_option("--height", a->height, "image height (px)").capture_default_str().at_least(1);
      cmd.add_option("--spp", a->spp, "samples per pixel").capture_default_str().at_least(1);
      cmd.add_option("--bounces", a->bounces, "path length (1 = direct light only)")
          .capture_default_str()
          .at_least(1);
      cmd.add_option("--colour", a->colour_mode,
                     "srgb (display colour: M̂ of --matrix or the run's camera_to_xyz.json) | camera")
          .capture_default_str();
      cmd.add_option("--matrix", a->matrix, "the camera's M.json (M̂: camera channels → XYZ)");
      cmd.add_option("--pairs", a->pairs, "direction pairs for fitting the stand-in")
          .capture_default_str()
          .at_least(1);
      cmd.add_flag("!--no-background", a->background, "hide the environment (Mitsuba hide_emitters)");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cli::add_seed_option(cmd, a->common);
      cmd.callback([a] { run_export(*a); });
    }};

struct BlenderArgs {
  cli::CommonOptions common;
  std::string model;
  std::string scene = "sphere";
  std::string setup;
  std::string light = "studio";
  std::string light_id;
  std::vector<double> light_dir;
  double strength = 1.0;
  int width = 512, height = 512, spp = 64, bounces = 3, error_spp = 16, error_width = 128;
  std::string colour_mode = "srgb";
  std::string matrix;
  std::size_t pairs = 16384;
  bool background = true;
};

void run_blender(const BlenderArgs& a) {
  const fs::path out = a.common.out;
  if (out.extension() != ".py")
    throw InputError(out.string(), 0, "--out", "the Blender script's --out must end in .py");
  std::vector<fs::path> inputs{a.model};
  for (const auto& s : {a.setup, a.matrix, fs::path(a.light).has_extension() ? a.light : std::string()})
    if (!s.empty()) inputs.push_back(s);
  check_output_path(out, {a.common.force, inputs});
  if (a.pairs < 256) throw InputError("--pairs", 0, "", "at least 256 direction pairs are needed");
  const std::string scene_name = a.scene == "test-object" ? "object" : a.scene;

  std::shared_ptr<const brdf::Model> model = brdf::load_model(a.model);
  std::optional<colour::ColourMatrix> matrix;
  std::string matrix_source;
  if (auto chosen = render::display_matrix(a.matrix, a.model, model->channels())) {
    matrix = std::move(chosen->matrix);
    matrix_source = chosen->path.string();
  }
  const auto colour =
      render::make_colour_transform(render::parse_colour_mode(a.colour_mode), model->channels(), matrix);
  std::optional<geometry::Setup> setup;
  if (!a.setup.empty()) setup = geometry::load_setup(a.setup);

  render::SceneOptions so;
  so.width_px = a.width;
  so.height_px = a.height;
  so.lighting.kind = a.light;
  so.lighting.strength = a.strength;
  so.lighting.light_id = a.light_id;
  if (!a.light_dir.empty()) so.lighting.direction = render::light_direction(a.light_dir);
  auto make_with = [&](const render::SceneOptions& opt) {
    return [&, opt](std::shared_ptr<const render::Reflectance> m) {
      return render::make_scene(scene_name, std::move(m), opt, setup ? &*setup : nullptr);
    };
  };
  const render::Scene scene = make_with(so)(std::make_shared<render::ModelReflectance>(model, model->name()));

  const auto fit = render::fit_blender_standin(*model, colour.to_output, a.pairs, a.common.seed);
  // The stand-in's error in the scene, on photogonio's renders at most error_width pixels wide.
  render::SceneOptions eo = so;
  // (the scene's own camera size: the cylinder keeps the setup camera's aspect, not --height)
  const int w = scene.camera.width_px, h = scene.camera.height_px;
  const double k = std::min(1.0, static_cast<double>(a.error_width) / std::max(w, h));
  eo.width_px = std::max(8, static_cast<int>(std::lround(w * k)));
  eo.height_px = std::max(8, static_cast<int>(std::lround(h * k)));
  render::RenderOptions ro;
  ro.samples_per_pixel = a.error_spp;
  ro.max_bounces = a.bounces;
  ro.seed = a.common.seed;
  ro.environment_background = a.background;
  // The lighting's own sampling for direct light: both renders then use the same directions,
  // so that their difference is the BRDFs' and not Monte Carlo noise.
  ro.sampling = render::Sampling::light;
  render::BlenderSceneOptions o;
  o.scene_error = render::standin_scene_error(model, fit, colour, make_with(eo), ro);
  o.spp = a.spp;
  o.bounces = a.bounces;
  o.seed = a.common.seed;
  o.background = a.background;
  o.uniform_world = a.light == "uniform";
  o.exposure = 1.0 / scene.white_radiance();
  o.colour_space = colour.mode == render::ColourMode::camera
                       ? "the model's camera channels, written unchanged"
                       : colour.description + (matrix_source.empty() ? "" : " (M̂: " + matrix_source + ")");
  o.material_description = a.model + " (" + model->name() + ")";
  Provenance prov{cli::invocation(), inputs, {}, a.common.seed};
  prov.options = {{"scene", scene_name},      {"light", a.light},          {"strength", a.strength},
                  {"width", a.width},         {"height", a.height},        {"spp", a.spp},
                  {"bounces", a.bounces},     {"colour", a.colour_mode},   {"pairs", a.pairs},
                  {"error_spp", a.error_spp}, {"background", a.background}};
  o.provenance = provenance_json(prov);
  write_text_atomic(out, render::blender_script(fit, scene, colour, o));

  const auto& e = o.scene_error;
  if (a.common.json) {
    std::cout << nlohmann::json{{"script", out.string()},
                                {"mapping", fit.mapping},
                                {"exact", fit.exact},
                                {"relative_error", fit.relative_error},
                                {"scene_delta_e00_mean", e.delta_e00_mean},
                                {"scene_delta_e00_p95", e.delta_e00_p95},
                                {"alpha", fit.standin.alpha},
                                {"roughness", render::cycles_roughness(fit.standin.alpha)},
                                {"diffuse", fit.standin.diffuse},
                                {"glossy", fit.standin.specular},
                                {"colour", o.colour_space}}
                     .dump(2)
              << "\n";
  } else if (!a.common.quiet) {
    std::cout << "stand-in: " << fit.mapping << "\n"
              << "stand-in relative error: " << 100.0 * fit.relative_error << " %"
              << (fit.exact ? " (exact mapping)" : "") << "\n"
              << "stand-in error in the scene: mean CIEDE2000 " << e.delta_e00_mean << " (95th percentile "
              << e.delta_e00_p95 << "; photogonio renders, " << e.width << " x " << e.height << " px, "
              << e.spp << " spp)\n"
              << "wrote " << out.string() << " (render: blender -b -P " << out.string()
              << " -- --render out.png)\n";
  }
}

const photogonio::cli::CommandSpec export_blender_command{
    "export blender",
    "write a Blender (Cycles) Python script of a scene with the model's stand-in material and its error",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<BlenderArgs>();
      cmd.add_option("model", a->model, "MODEL.json or a FIT JSON (its model)").required();
      cli::add_out_option(cmd, a->common, "scene.py (run: blender -b -P scene.py -- --render out.png)");
      cmd.add_option("--scene", a->scene, "sphere | object (= test-object) | cylinder").capture_default_str();
      cmd.add_option("--setup", a->setup, "setup TOML for --scene cylinder (default: the built-in one)");
      cmd.add_option("--light", a->light,
                     "studio | uniform | point | directional | setup (cylinder) | an .exr/.hdr map")
          .capture_default_str();
      cmd.add_option("--light-id", a->light_id, "with --light setup: which light of the setup");
      cmd.add_option("--light-dir", a->light_dir, "point/directional light direction x,y,z").delimiter(',');
      cmd.add_option("--strength", a->strength, "radiance scale of the lighting")
          .capture_default_str()
          .at_least(0);
      cmd.add_option("--width", a->width, "image width (px)").capture_default_str().in_range(1, 16384);
      cmd.add_option("--height", a->height, "image height (px; the cylinder keeps the camera's aspect)")
          .capture_default_str()
          .in_range(1, 16384);
      cmd.add_option("--spp", a->spp, "Cycles samples per pixel").capture_default_str().at_least(1);
      cmd.add_option("--bounces", a->bounces, "path length (1 = direct light only)")
          .capture_default_str()
          .at_least(1);
      cmd.add_option("--colour", a->colour_mode,
                     "srgb (display colour: M̂ of --matrix or the run's camera_to_xyz.json) | camera")
          .capture_default_str();
      cmd.add_option("--matrix", a->matrix, "the camera's M.json (M̂: camera channels → XYZ)");
      cmd.add_option("--pairs", a->pairs, "direction pairs for fitting the stand-in")
          .capture_default_str()
          .at_least(1);
      cmd.add_option("--error-spp", a->error_spp, "samples per pixel of the renders that measure the error")
          .capture_default_str()
          .at_least(1);
      cmd.add_option("--error-width", a->error_width, "longest side (px) of those renders")
          .capture_default_str()
          .in_range(8, 4096);
      cmd.add_flag("!--no-background", a->background,
                   "transparent film instead of the world behind the shape");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cli::add_seed_option(cmd, a->common);
      cmd.callback([a] { run_blender(*a); });
    }};

struct AltaArgs {
  cli::CommonOptions common;
  std::string input;
  std::string param_in = "rusin";
  std::vector<double> grid{32, 32, 64};
};

void run_alta(const AltaArgs& a) {
  const fs::path in = a.input, out = a.common.out;
  check_output_path(out, {a.common.force, {in}});
  const auto param_in = parse_enum<measure::AltaParamIn>(a.param_in, "--param-in");
  std::string text;
  std::string what;
  if (in.extension() == ".csv") {
    const auto table = measure::read_sample_table(in);
    text = measure::alta_from_table(table, param_in, in.string());
    what = std::to_string(table.size()) + " samples";
  } else {
    if (a.grid.size() != 3)
      throw InputError("--grid", 0, "", "three counts n_theta_h,n_theta_d,n_phi_d expected");
    const auto model = brdf::load_model(in.string());
    for (double g : a.grid)
      if (!(g >= 1.0 && g <= 4096.0 && g == std::floor(g)))
        throw InputError("--grid", 0, "", "every count must be a whole number from 1 to 4096");
    const measure::AltaGrid grid{static_cast<int>(a.grid[0]), static_cast<int>(a.grid[1]),
                                 static_cast<int>(a.grid[2])};
    text = measure::alta_from_model(*model, param_in, grid, in.string() + " (" + model->name() + ")");
    what = model->name() + " on a " + std::to_string(grid.theta_h) + " x " + std::to_string(grid.theta_d) +
           " x " + std::to_string(grid.phi_d) + " grid";
  }
  write_text_atomic(out, text);
  if (a.common.json)
    std::cout << nlohmann::json{{"alta", out.string()}, {"param_in", a.param_in}, {"content", what}}.dump(2)
              << "\n";
  else if (!a.common.quiet)
    std::cout << "wrote " << out.string() << " (" << what << ")\n";
}

const photogonio::cli::CommandSpec export_alta_command{
    "export alta", "write ALTA's text data format of a SampleTable or of a model tabulated on a grid",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<AltaArgs>();
      cmd.add_option("input", a->input, "samples.csv, MODEL.json or a FIT JSON (its model)").required();
      cli::add_out_option(cmd, a->common, "the ALTA data file (text)");
      cmd.add_option("--param-in", a->param_in, "rusin (RUSIN_TH_TD_PD) | cartesian (CARTESIAN: l, v)")
          .capture_default_str();
      cmd.add_option("--grid", a->grid, "a model's grid: n_theta_h,n_theta_d,n_phi_d cell centres")
          .delimiter(',')
          .capture_default_str();
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cmd.callback([a] { run_alta(*a); });
    }};

struct BrdfExplorerArgs {
  cli::CommonOptions common;
  std::string model;
};

void run_brdf_explorer(const BrdfExplorerArgs& a) {
  const fs::path out = a.common.out;
  if (out.extension() != ".brdf")
    throw InputError(out.string(), 0, "--out", "the BRDF Explorer file's --out must end in .brdf");
  check_output_path(out, {a.common.force, {a.model}});
  const auto model = brdf::load_model(a.model);
  write_text_atomic(out, render::brdf_explorer_file(*model, a.model));
  if (a.common.json)
    std::cout << nlohmann::json{{"brdf", out.string()}, {"model", model->name()}}.dump(2) << "\n";
  else if (!a.common.quiet)
    std::cout << "wrote " << out.string() << " (" << model->name() << ")\n";
}

const photogonio::cli::CommandSpec export_brdf_explorer_command{
    "export brdf-explorer", "write a model as a Disney BRDF Explorer .brdf file (parameters and GLSL shader)",
    [](photogonio::cli::Command& cmd) {
      auto a = std::make_shared<BrdfExplorerArgs>();
      cmd.add_option("model", a->model, "MODEL.json or a FIT JSON (its model)").required();
      cli::add_out_option(cmd, a->common, "F.brdf");
      cli::add_force_option(cmd, a->common);
      cli::add_quiet_option(cmd, a->common);
      cli::add_json_option(cmd, a->common);
      cmd.callback([a] { run_brdf_explorer(*a); });
    }};

}  // namespace

void photogonio::cli::register_export(Registry& r) {
  r.add(export_mitsuba_command);
  r.add(export_alta_command);
  r.add(export_brdf_explorer_command);
  r.add(export_blender_command);
  // The MERL export under the export group: the same options and behaviour as `merl export`
  // (looked up when the tree is built, after every command is registered).
  r.add({"export merl", "tabulate a 3-channel model into a MERL .binary table (= merl export)",
         [&r](Command& cmd) {
           const auto it = r.commands().find("merl export");
           if (it == r.commands().end()) throw InputError("export merl: the merl export command is missing");
           it->second.setup(cmd);
         }});
}
