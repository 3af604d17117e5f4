#pragma once
// What the report reads from a run directory (report.h lists the files): the samples, the
// FitResult JSONs with their models, the summary, the lighting-subset study, the colour
// calibration, the comparison with a reference instrument and the renders.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "photogonio/brdf/model.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/core/csv.h"
#include "photogonio/measure/sample_table.h"

namespace photogonio::report {

struct FitFile {
  std::filesystem::path path;
  nlohmann::json json;
  std::shared_ptr<brdf::Model> model;
  std::string label;
};

// The run's camera → XYZ conversion: M̂ of DIR/camera_to_xyz.json (what the fits' ΔE figures
// used), else the samples' sidecar matrix, else (three channels) linear sRGB.
struct RunMatrix {
  colour::ColourMatrix matrix;
  std::string how;       // in words, for the page
  bool measured = true;  // false: the linear-sRGB stand-in
};

struct RunData {
  std::filesystem::path dir;
  std::optional<measure::SampleTable> samples;
  std::vector<FitFile> fits;
  std::optional<CsvTable> summary;
  std::optional<CsvTable> study;
  std::optional<RunMatrix> matrix;
  // DIR/colour: the colour calibration (camera sensitivities, M̂, ColorChecker evaluation).
  std::optional<colour::Camera> camera;
  std::optional<CsvTable> checker_patches;
  nlohmann::json checker_summary;  // null when absent
  // DIR/comparison: our samples against a reference instrument (gonio/compare_run.h).
  std::optional<CsvTable> comparison_samples, comparison_lights;
  nlohmann::json comparison_summary;  // null when absent
  std::vector<std::filesystem::path> render_pngs;
  nlohmann::json render_comparison;  // DIR/renders/comparison.json, null when absent
  std::vector<std::string> notes;
  std::vector<std::filesystem::path> inputs;
};

RunData load_run(const std::filesystem::path& dir);

std::string read_bytes(const std::filesystem::path& p);

}  // namespace photogonio::report
