#include "photogonio/jobs/demo.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>

#include "photogonio/colour/colour_matrix.h"
#include "photogonio/colour/illuminant.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/jobs/demo_steps.h"
#include "photogonio/jobs/truth_comparison.h"
#include "photogonio/report/report.h"
#include "photogonio/simulate/capture.h"
#include "photogonio/simulate/material.h"

namespace photogonio::jobs {

namespace {

namespace fs = std::filesystem;

// DIR/renders: the simulated material (the ground truth) beside every fitted model on the test
// object in the studio, with ΔE00 difference images ([PaperVII, Fig 9–11]); returns the
// comparison summary (mean ΔE00 per fit).
nlohmann::json render_comparison(const std::string& material, const simulate::CaptureSpec& spec,
                                 const fs::path& dir, const fit::PipelineOutput& out, const DemoOptions& a,
                                 const nlohmann::json& provenance) {
  auto truth = std::make_shared<SimulatorReflectance>(simulate::make_material(material), spec.camera,
                                                      colour::illuminant_from_spec(spec.light_spd_spec));
  std::vector<render::ComparisonEntry> fits;
  for (const auto& f : out.fits) {
    std::string label = f.stem().string();
    if (label.rfind("FIT_", 0) == 0) label = label.substr(4);
    fits.push_back({label, render::load_reflectance((dir / f).string())});
  }
  render::SceneOptions so;
  so.width_px = so.height_px = a.render_px;
  so.lighting.kind = "studio";
  TruthComparisonOptions o;
  o.make_scene = [so](std::shared_ptr<const render::Reflectance> r) {
    return render::make_scene("object", std::move(r), so, nullptr);
  };
  o.render.samples_per_pixel = a.render_spp;
  o.render.seed = a.seed;
  o.quiet = a.quiet;
  o.progress_label = "render " + material;
  const render::Scene probe = o.make_scene(truth);
  o.white_level = probe.white_radiance();
  o.display.exposure = 1.0 / o.white_level;
  std::optional<colour::ColourMatrix> matrix;
  if (fs::exists(dir / "camera_to_xyz.json")) matrix = colour::read_matrix_json(dir / "camera_to_xyz.json");
  o.colour = render::make_colour_transform(matrix ? render::ColourMode::srgb : render::ColourMode::camera,
                                           truth->channels(), matrix);
  o.max_de = 10.0;
  o.noise_floor = true;
  o.metadata = {{"scene", "object"},       {"lighting", "studio"},
                {"width", a.render_px},    {"spp", a.render_spp},
                {"seed", a.seed},          {"truth", "simulator material " + material},
                {"provenance", provenance}};
  fs::create_directories(dir / "renders");
  return render_truth_comparison(dir / "renders", {material, truth}, truth, fits, o);
}

}  // namespace

DemoResult run_demo(const DemoOptions& a) {
  check_output_path(a.out, {a.force, {}});
  if (a.render_px < 0 || a.render_px > 4096)
    throw InputError("--render-px", 0, "", "must be 0 (no renders) to 4096");
  if (a.render_spp < 1) throw InputError("--render-spp", 0, "", "must be at least 1");
  if (a.materials.empty()) throw InputError("--materials: give at least one material");
  if (a.study && (a.study_models.empty() || a.study_costs.empty()))
    throw InputError("--study-models, --study-costs: give at least one model and one cost");
  DemoResult result;
  StagedDirectory staged(a.out);
  std::string index = "# photogonio demo\n\n";
  for (const auto& name : a.materials) {
    const auto dir = staged.path() / name;
    fs::create_directories(dir / "capture");
    // The setup like [Sole2019]'s with six lights, a band of rows about the optical centre.
    geometry::Setup setup = geometry::default_setup({0.0, -10.0, -20.0, -30.0, -40.0, -50.0});
    const int first = static_cast<int>(std::floor(setup.camera.principal_y_px + 0.5)) - a.rows / 2;
    setup.camera.height_px = a.rows;
    setup.camera.principal_y_px -= first;
    const auto material = simulate::make_material(name);
    simulate::CaptureSpec spec;
    spec.setup = setup;
    spec.material = material.get();
    spec.material_spec = name;
    spec.seed = a.seed;
    spec.column_stride = a.stride;
    Provenance p;
    p.command = a.command;
    p.options = {{"material", name}, {"rows", a.rows}, {"stride", a.stride}};
    p.seed = a.seed;
    spec.provenance = provenance_json(p);
    nlohmann::json checker;
    if (spec.camera.spectral) {
      if (!a.quiet) std::cerr << "demo: colour calibration (sensitivities → M̂ → ColorChecker)\n";
      checker = write_colour_calibration(*spec.camera.spectral, spec.light_spd_spec, dir / "colour",
                                         provenance_json(p));
    }
    if (!a.quiet) std::cerr << "demo: simulating " << name << "\n";
    const auto capture = simulate::simulate_capture(spec, dir / "capture");
    fit::PipelineOptions o = a.job;
    o.quiet = a.quiet;
    if (simulate::builtin_material_goniochromatic(name))
      for (const auto& m : a.goniochromatic_models)
        if (std::find(o.models.begin(), o.models.end(), m) == o.models.end()) o.models.push_back(m);
    p.options["models"] = o.models;
    o.provenance = provenance_json(p);
    if (!a.quiet) std::cerr << "demo: fitting " << name << "\n";
    const auto out = fit::run_pipeline(capture.manifest, dir, o);
    if (a.study) {
      if (!a.quiet) std::cerr << "demo: lighting-subset study of " << name << "\n";
      fit::StudyOptions so;
      so.models = a.study_models;
      so.costs = a.study_costs;
      so.optimizers = {a.study_optimizer.kind};
      so.seeds = {a.seed};
      so.base.optimizer = a.study_optimizer;
      if (fs::exists(dir / "camera_to_xyz.json"))
        so.base.matrix = colour::read_matrix_json(dir / "camera_to_xyz.json");
      so.quiet = a.quiet;
      Provenance sp = p;
      sp.options["study"] = fit::study_config_json(so);
      run_demo_study(dir / out.samples_csv, so, dir / "study", provenance_json(sp));
    }
    nlohmann::json instrument;
    if (a.compare) {
      if (!a.quiet) std::cerr << "demo: comparing " << name << " with the virtual GCMS-3B\n";
      instrument = compare_with_instrument(*material, name, dir / out.samples_csv, spec.camera.spec,
                                           spec.light_spd_spec, dir / "camera_to_xyz.json",
                                           dir / "reference" / "gcms-3b.csv", dir / "comparison", a.command);
    }
    nlohmann::json comparison;
    if (a.render_px > 0) {
      if (!a.quiet) std::cerr << "demo: rendering " << name << "\n";
      comparison = render_comparison(name, spec, dir, out, a, o.provenance);
    }
    report::ReportOptions ro;
    ro.seed = a.seed;
    ro.title = "photogonio demo — " + name;
    ro.command = {a.command};
    ro.run_label = (a.out / name).string();  // not the staging directory
    ro.render = a.render_px == 0;            // with the side-by-side renders the report needs no others
    ro.render_size_px = 160;
    report::write_report(dir, dir / "report.html", ro);
    index += "- report: " + name + "/report.html\n";
    result.warnings.insert(result.warnings.end(), out.warnings.begin(), out.warnings.end());
    index += "## " + name + "\n\n- samples: " + name + "/" + out.samples_csv.string() +
             "\n- summary: " + name + "/" + out.summary_md.string() + "\n";
    for (const auto& pl : out.plots) index += "- plot: " + name + "/" + pl.string() + "\n";
    if (!checker.is_null())
      index += "- colour: " + name + "/colour (M̂ and the ColorChecker: mean ΔE00 " +
               format_number(std::round(100.0 * checker["dE00"]["mean"].get<double>()) / 100.0) + ")\n";
    if (a.study) index += "- study: " + name + "/study/results.csv (every subset of the lights)\n";
    if (!instrument.is_null()) index += "- comparison with the virtual GCMS-3B: " + name + "/comparison\n";
    if (!comparison.is_null()) {
      index += "- renders: " + name + "/renders/side_by_side.png (truth, then each fit; ΔE00 below)\n";
      for (const auto& f : comparison["fits"])
        index += "  - " + f["label"].get<std::string>() + ": mean ΔE00 against the truth " +
                 format_number(std::round(100.0 * f["delta_e00_mean"].get<double>()) / 100.0) + "\n";
    }
    std::ifstream md(dir / out.summary_md);
    index += "\n" + std::string(std::istreambuf_iterator<char>(md), {}) + "\n";
    result.materials.push_back({name, out, a.out / name / "report.html", checker, instrument, comparison});
  }
  write_text_atomic(staged.path() / "README.md", index);
  staged.commit();
  return result;
}

}  // namespace photogonio::jobs
