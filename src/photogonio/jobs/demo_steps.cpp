#include "photogonio/jobs/demo_steps.h"

#include "photogonio/colour/checker.h"
#include "photogonio/colour/colorchecker.h"
#include "photogonio/colour/illuminant.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/gonio/compare_run.h"
#include "photogonio/measure/sample_table.h"
#include "photogonio/simulate/instrument.h"

namespace photogonio::jobs {

namespace fs = std::filesystem;

nlohmann::json write_colour_calibration(const colour::Camera& camera, const std::string& light_spd_spec,
                                        const fs::path& dir, const nlohmann::json& provenance) {
  fs::create_directories(dir);
  const colour::Spectrum light = colour::illuminant_from_spec(light_spd_spec);
  // M̂ from the sensitivities alone (as the main job fits it), the patches under the capture's light.
  const auto checker = colour::simulate_checker(camera, light, colour::colorchecker_patches());
  write_text_atomic(
      dir / "sensitivities.csv",
      colour::camera_csv(camera, {"camera " + camera.name + ": relative spectral sensitivity"}));
  write_json_atomic(dir / "camera_to_xyz.json", colour::matrix_json(checker.matrix));
  write_text_atomic(dir / "checker_patches.csv",
                    colour::checker_patches_csv(checker.evaluation, camera.channels));
  nlohmann::json summary = colour::checker_summary_json(checker.evaluation);
  summary["chart"] = "ColorChecker Classic, BabelColor average [Pascale2006]";
  summary["light"] = light_spd_spec;
  summary["provenance"] = provenance;
  write_json_atomic(dir / "checker_summary.json", summary);
  return summary;
}

fit::StudyResult run_demo_study(const fs::path& samples_csv, const fit::StudyOptions& options,
                                const fs::path& dir, const nlohmann::json& provenance) {
  const auto table = measure::read_sample_table(samples_csv);
  return fit::run_study(table, options, dir, false, provenance);
}

nlohmann::json compare_with_instrument(const simulate::Material& material, const std::string& material_name,
                                       const fs::path& samples_csv, const std::string& camera_spec,
                                       const std::string& light_spd_spec, const fs::path& matrix_json,
                                       const fs::path& reference_csv, const fs::path& out,
                                       const std::string& command) {
  fs::create_directories(reference_csv.parent_path());
  simulate::InstrumentOptions io;  // the virtual Murakami GCMS-3B
  simulate::write_instrument_reference(material, io, reference_csv,
                                       {"material: " + material_name, "written by: " + command});
  gonio::CompareRunOptions o;
  o.samples = samples_csv;
  o.reference = reference_csv;
  o.out = out;
  o.channels.sensitivities = camera_spec;
  o.channels.spd = light_spd_spec;
  if (fs::exists(matrix_json)) o.matrix = matrix_json.string();
  o.plots = false;  // the report draws them
  o.command = command;
  return gonio::run_compare(o).summary;
}

}  // namespace photogonio::jobs
