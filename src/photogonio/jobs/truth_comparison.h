#pragma once
// The ground truth beside fitted models ([PaperVII, Fig 9–11]), as `render --compare` and `demo`
// make it: every material rendered in the same scene with the same seed, the fits compared with
// the truth by ΔE00 (render/comparison.h). A built-in simulator truth, which has no sampler of
// its own, draws its directions like the first fit that has one.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "photogonio/jobs/simulator_reflectance.h"
#include "photogonio/render/comparison.h"

namespace photogonio::jobs {

struct TruthComparisonOptions {
  // The scene every material is rendered in.
  std::function<render::Scene(std::shared_ptr<const render::Reflectance>)> make_scene;
  render::RenderOptions render;  // its progress is replaced per material (below)
  // Progress bars on standard error, "<progress_label> <material label>"; none when quiet.
  bool quiet = false;
  std::string progress_label = "render";
  render::ColourTransform colour;
  render::DisplayOptions display;
  double white_level = 1.0;  // the scene's white radiance
  double max_de = 10.0;      // ΔE00 at the top of the difference colour scale
  // Recorded in comparison.json; a "material_sampling" entry is set to the truth's sampling.
  nlohmann::json metadata = nlohmann::json::object();
  // Render the truth a second time with seed + 1 and record the ΔE00 between the two truth
  // renders as comparison.json's "noise_floor" (mean/median/p95/max, the seeds): the Monte
  // Carlo noise a fit's ΔE00 map shows at these settings even for a perfect model.
  bool noise_floor = false;
};

// If `truth` is a built-in simulator material, it borrows the sampler of the first of `fits`
// that is not cosine sampling. Returns whether it did.
bool lend_fit_sampler(SimulatorReflectance& truth, const std::vector<render::ComparisonEntry>& fits);

// Renders `truth` and each of `fits`, writes the comparison into `dir` (which must exist; see
// render::write_comparison) and returns its summary (mean ΔE00 per fit under "fits").
// `builtin_truth` is `truth.material` when that is a simulator material, else null.
nlohmann::json render_truth_comparison(const std::filesystem::path& dir, const render::ComparisonEntry& truth,
                                       const std::shared_ptr<SimulatorReflectance>& builtin_truth,
                                       const std::vector<render::ComparisonEntry>& fits,
                                       TruthComparisonOptions options);

}  // namespace photogonio::jobs
