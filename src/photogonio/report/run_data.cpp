#include "photogonio/report/run_data.h"

#include <algorithm>
#include <cmath>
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

// A FitResult in DIR: every JSON file at the top (sidecars and camera_to_xyz.json aside) is
// read; one named FIT_*.json, or one whose "model" is an object, is a FitResult and must load
// whole. A malformed one is refused (InputError naming the file and field), not left out.
void load_fit(RunData& run, const fs::path& f) {
  const std::string name = f.filename().string();
  const nlohmann::json j = read_json_file(f);
  const bool named_fit = name.rfind("FIT_", 0) == 0;
  const bool has_model_object = j.is_object() && j.contains("model") && j["model"].is_object();
  if (!has_model_object) {
    if (named_fit)
      throw InputError(f.string(), 0, "model", "must be the fitted model (an object): not a FitResult");
    return;  // another JSON (a model description, a provenance record): not a fit
  }
  const nlohmann::json& model = j["model"];
  if (!model.contains("model") || !model["model"].is_string())
    throw InputError(f.string(), 0, "model.model", "must name the model (a string such as \"ward\")");
  const std::string model_name = model["model"].get<std::string>();
  const auto* info = brdf::find_model_info(model_name);
  if (info == nullptr) throw InputError(f.string(), 0, "model.model", "unknown model '" + model_name + "'");
  FitFile fit;
  fit.path = f;
  fit.json = j;
  try {
    fit.model = std::shared_ptr<brdf::Model>(brdf::make_model(model, f.string()));
  } catch (const InputError& e) {
    // A per-wavelength model needs the capture's camera to be evaluated per channel; any other
    // model that does not build is a malformed file.
    if (!info->per_wavelength) throw;
    run.notes.push_back(std::string("fit ") + name + " has a model this build cannot evaluate: " + e.what());
    return;
  }
  fit.label = fit.model->name();
  for (const auto& other : run.fits)
    if (other.label == fit.label) fit.label = f.stem().string();
  run.fits.push_back(std::move(fit));
  run.inputs.push_back(f);
}

// The metric columns the study section plots must hold numbers (or nothing), and the subset
// size a whole number of lights on every row: a malformed study file is refused, naming its
// line and column.
void check_study(const CsvTable& t, const std::string& size_col) {
  constexpr double kMaxLights = 1e6;
  const auto sc = t.column_index(size_col);
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double size = t.number(r, sc);
    if (size < 1.0 || size > kMaxLights || size != std::floor(size))
      throw InputError(t.source, t.row_line.at(r), size_col,
                       "must be a whole number of lights from 1 to 1000000, not " + t.text(r, sc));
  }
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    std::string lower = t.header[c];
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    if (c == sc || (lower.find("err") == std::string::npos && lower.find("uv") == std::string::npos))
      continue;
    for (std::size_t r = 0; r < t.row_count(); ++r)
      if (!t.text(r, c).empty()) (void)t.number(r, c);
  }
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
    // A CSV here that does not read is refused: it may be the study.
    CsvTable t = read_csv(f);
    // DIR/study/results.csv is the study `photogonio study` writes: it must be one.
    if (f == dir / "study" / "results.csv" && !t.has_column("subset_size") && !t.has_column("n_lights"))
      throw InputError(f.string(), 0, "subset_size", "no such column: not the results of a study");
    if (t.has_column("subset_size") || t.has_column("n_lights")) {
      check_study(t, t.has_column("subset_size") ? "subset_size" : "n_lights");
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
