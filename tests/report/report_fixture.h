#pragma once
// A small run directory made from synthetic data in the formats `photogonio run` writes:
// samples.csv (+ sidecar) of a known Ward material with 1 % noise, two FitResult JSONs with
// parameter uncertainties, a summary CSV, a study CSV, a colour calibration (generic camera,
// M̂, ColorChecker) and a comparison with an instrument (our Y with 1 % noise against the truth).
#include <filesystem>

#include "photogonio/colour/colour_matrix.h"

namespace photogonio::report::testing {

void write_synthetic_run(const std::filesystem::path& dir);

// DIR/colour (the generic camera's sensitivities and ColorChecker evaluation) and
// DIR/camera_to_xyz.json (M̂ from the sensitivities); returns M̂.
colour::ColourMatrix write_colour_calibration(const std::filesystem::path& dir);

}  // namespace photogonio::report::testing
