#include "photogonio/report/run_data.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "photogonio/brdf/registry.h"
#include "photogonio/core/error.h"
#include "photogonio/core/provenance.h"
#include "photogonio/fit/fit.h"
#include "photogonio/render/display_colour.h"

namespace photogonio::report {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {

std::vector<fs::path> regular_files(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::optional<CsvTable> optional_csv(RunData& run, const fs::path& p) {
  if (!fs::exists(p)) return std::nullopt;
  try {
    CsvTable t = read_csv(p);
    run.inputs.push_back(p);
    return t;
  } catch (const InputError& e) {
    run.notes.push_back("skipped " + p.filename().string() + ": " + e.what());
    return std::nullopt;
  }
}

nlohmann::json optional_json(RunData& run, const fs::path& p) {
  if (!fs::exists(p)) return nullptr;
  try {
    auto j = read_json_file(p);
    run.inputs.push_back(p);
    return j;
  } catch (const InputError& e) {
    run.notes.push_back("skipped " + p.filename().string() + ": " + e.what());
    return nullptr;
  }
}

void load_fit(RunData& run, const fs::path& f) {
  const std::string name = f.filename().string();
  nlohmann::json j;
  try {
    j = read_json_file(f);
  } catch (const InputError& e) {
    run.notes.push_back(std::string("skipped ") + name + ": " + e.what());
    return;
  }
  if (!j.is_object() || !j.contains("model") || !j["model"].is_object()) return;
  FitFile fit;
  fit.path = f;
  fit.json = j;
  try {
    fit.model = std::shared_ptr<brdf::Model>(brdf::make_model(j["model"], f.string()));
  } catch (const InputError& e) {
    run.notes.push_back(std::string("fit ") + name + " has a model this build cannot evaluate: " + e.what());
    return;
  }
  fit.label = fit.model->name();
  for (const auto& other : run.fits)
    if (other.label == fit.label) fit.label = f.stem().string();
  run.fits.push_back(std::move(fit));
  run.inputs.push_back(f);
}

void load_matrix(RunData& run) {
  const fs::path m = run.dir / "camera_to_xyz.json";
  if (fs::exists(m)) {
    try {
      run.matrix = RunMatrix{colour::read_matrix_json(m), "the run's M̂ (camera_to_xyz.json)", true};
      run.inputs.push_back(m);
    } catch (const InputError& e) {
      run.notes.push_back(std::string("skipped camera_to_xyz.json: ") + e.what());
    }
  }
  if (!run.samples) return;
  const auto& t = *run.samples;
  if (run.matrix && run.matrix->matrix.channels != t.channels) {
    run.notes.push_back("camera_to_xyz.json's channels are not the samples' channels: not used");
    run.matrix.reset();
  }
  if (!run.matrix)
    if (auto sidecar = fit::matrix_from_table(t))
      run.matrix = RunMatrix{*sidecar, "the capture's M̂ (samples sidecar)", true};
  if (!run.matrix && t.channel_count() == 3) {
    colour::ColourMatrix srgb;
    srgb.channels = t.channels;
    srgb.to_xyz = render::linear_srgb_to_xyz();
    srgb.method = "linear sRGB (D65)";
    run.matrix =
        RunMatrix{srgb, "no colour matrix in the run: the channels taken as linear sRGB (D65)", false};
  }
}

}  // namespace

RunData load_run(const fs::path& dir) {
  RunData run;
  run.dir = dir;
  if (!fs::is_directory(dir))
    throw InputError(dir.string(), 0, "", "not a directory (expected a `photogonio run` output)");
  if (fs::exists(dir / "samples.csv")) {
    run.samples = measure::read_sample_table(dir / "samples.csv");
    run.inputs.push_back(dir / "samples.csv");
    run.inputs.push_back(dir / "samples.csv.json");  // its sidecar
  }
  const auto top = regular_files(dir);
  std::vector<fs::path> study_files = regular_files(dir / "study");
  for (const auto& f : top) {
    const std::string name = f.filename().string();
    if (f.extension() == ".json" && name.find(".csv.json") == std::string::npos) {
      if (name != "camera_to_xyz.json") load_fit(run, f);
    } else if (f.extension() == ".csv" && name != "samples.csv") {
      if (name.rfind("summary", 0) == 0 && !run.summary) {
        run.summary = optional_csv(run, f);
      } else {
        study_files.push_back(f);
      }
    }
  }
  // The study: a CSV (DIR/study/results.csv as `photogonio study` writes it, or any CSV in DIR
  // or DIR/study) with a subset size column and one row per fit (not the box statistics).
  for (const auto& f : study_files) {
    if (run.study || f.extension() != ".csv") continue;
    const std::string name = f.filename().string();
    if (name.find("box") != std::string::npos || name.rfind("summary", 0) == 0) continue;
    CsvTable t;
    try {
      t = read_csv(f);
    } catch (const InputError& e) {
      run.notes.push_back(std::string("skipped ") + name + ": " + e.what());
      continue;
    }
    if (t.has_column("subset_size") || t.has_column("n_lights")) {
      run.study = t;
      run.inputs.push_back(f);
    }
  }
  load_matrix(run);
  // The colour calibration.
  const fs::path colour_dir = dir / "colour";
  if (fs::exists(colour_dir / "sensitivities.csv")) {
    try {
      run.camera = colour::read_camera_csv(colour_dir / "sensitivities.csv");
      run.inputs.push_back(colour_dir / "sensitivities.csv");
    } catch (const InputError& e) {
      run.notes.push_back(std::string("skipped colour/sensitivities.csv: ") + e.what());
    }
  }
  run.checker_patches = optional_csv(run, colour_dir / "checker_patches.csv");
  run.checker_summary = optional_json(run, colour_dir / "checker_summary.json");
  // The comparison with a reference instrument.
  run.comparison_samples = optional_csv(run, dir / "comparison" / "per_sample.csv");
  run.comparison_lights = optional_csv(run, dir / "comparison" / "per_light.csv");
  run.comparison_summary = optional_json(run, dir / "comparison" / "summary.json");
  // Renders.
  for (const auto& f : regular_files(dir / "renders"))
    if (f.extension() == ".png") run.render_pngs.push_back(f);
  for (const auto& f : top)
    if (f.extension() == ".png" && (f.filename().string().rfind("render", 0) == 0 ||
                                    f.filename().string().rfind("side_by_side", 0) == 0))
      run.render_pngs.push_back(f);
  std::sort(run.render_pngs.begin(), run.render_pngs.end());
  run.render_comparison = optional_json(run, dir / "renders" / "comparison.json");
  if (!run.samples && run.fits.empty())
    throw InputError(dir.string(), 0, "",
                     "holds neither samples.csv nor a FitResult JSON: not a run directory");
  return run;
}

}  // namespace photogonio::report
