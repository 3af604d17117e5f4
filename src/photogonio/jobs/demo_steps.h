#pragma once
// The demo's steps beyond the main job, each writing one subdirectory of DIR/<material>:
//  - colour/: the camera's sensitivities, M̂ fitted to them [PaperII, Eq 5] and the simulated
//    ColorChecker evaluated through M̂ [PaperII] (colour/checker.h);
//  - study/: the lighting-subset study on the extracted samples [PaperVI, Fig 7 and 9]
//    (fit/study.h);
//  - reference/ and comparison/: what the virtual gonio-spectrophotometer measures of the
//    material (simulate/instrument.h) and our samples compared with it (gonio/compare_run.h).
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "photogonio/colour/camera.h"
#include "photogonio/fit/study.h"
#include "photogonio/simulate/material.h"

namespace photogonio::jobs {

// Writes dir/sensitivities.csv, dir/camera_to_xyz.json, dir/checker_patches.csv and
// dir/checker_summary.json (with provenance); returns the summary.
nlohmann::json write_colour_calibration(const colour::Camera& camera, const std::string& light_spd_spec,
                                        const std::filesystem::path& dir, const nlohmann::json& provenance);

// The study of the samples in `samples_csv` into `dir` (which must not exist).
fit::StudyResult run_demo_study(const std::filesystem::path& samples_csv, const fit::StudyOptions& options,
                                const std::filesystem::path& dir, const nlohmann::json& provenance);

// The virtual GCMS-3B's table of `material` (reference_csv) and our samples compared with it
// (into `out`, which must not exist); returns the comparison's summary.json.
nlohmann::json compare_with_instrument(const simulate::Material& material, const std::string& material_name,
                                       const std::filesystem::path& samples_csv,
                                       const std::string& camera_spec, const std::string& light_spd_spec,
                                       const std::filesystem::path& matrix_json,
                                       const std::filesystem::path& reference_csv,
                                       const std::filesystem::path& out, const std::string& command);

}  // namespace photogonio::jobs
