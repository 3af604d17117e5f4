#include "photogonio/jobs/truth_comparison.h"

#include "photogonio/core/provenance.h"

namespace photogonio::jobs {

bool lend_fit_sampler(SimulatorReflectance& truth, const std::vector<render::ComparisonEntry>& fits) {
  for (const auto& f : fits)
    if (f.material->samples_lobe()) {
      truth.set_sampling_proxy(f.material);
      return true;
    }
  return false;
}

nlohmann::json render_truth_comparison(const std::filesystem::path& dir, const render::ComparisonEntry& truth,
                                       const std::shared_ptr<SimulatorReflectance>& builtin_truth,
                                       const std::vector<render::ComparisonEntry>& fits,
                                       TruthComparisonOptions options) {
  if (builtin_truth && lend_fit_sampler(*builtin_truth, fits) &&
      options.metadata.contains("material_sampling"))
    options.metadata["material_sampling"] = builtin_truth->sampling_name();
  std::vector<render::ComparisonEntry> entries{truth};
  entries.insert(entries.end(), fits.begin(), fits.end());
  render::ComparisonResult result;
  for (const auto& e : entries) {
    result.labels.push_back(e.label);
    options.render.progress =
        options.quiet ? nullptr : render::stderr_progress_bar(options.progress_label + " " + e.label);
    result.renders.push_back(render::render(options.make_scene(e.material), options.render));
  }
  nlohmann::json summary = render::write_comparison(dir, result, options.colour, options.display,
                                                    options.white_level, options.max_de, options.metadata);
  if (options.noise_floor) {
    render::RenderOptions again = options.render;
    again.seed = options.render.seed + 1;
    again.progress =
        options.quiet ? nullptr : render::stderr_progress_bar(options.progress_label + " truth again");
    const auto second = render::render(options.make_scene(truth.material), again);
    const auto d = render::delta_e_image(result.renders.front(), second, options.colour, options.white_level);
    summary["noise_floor"] = {{"what", "ΔE00 between the truth rendered with two seeds"},
                              {"seeds", {options.render.seed, again.seed}},
                              {"delta_e00_mean", d.mean},
                              {"delta_e00_median", d.median},
                              {"delta_e00_p95", d.p95},
                              {"delta_e00_max", d.max}};
    write_json_atomic(dir / "comparison.json", summary);
  }
  return summary;
}

}  // namespace photogonio::jobs
