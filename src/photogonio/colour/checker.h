#pragma once
// Colour-checker evaluation [PaperII]: camera values per patch through M̂ to XYZ, compared with
// the reference XYZ in CIELAB (a chosen white): per-patch Lab, ΔE*ab, ΔE00, their mean,
// median, max and a histogram.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "photogonio/colour/camera.h"
#include "photogonio/colour/colorchecker.h"
#include "photogonio/colour/colorimetry.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/core/enum_names.h"

namespace photogonio::colour {

struct PatchResult {
  std::string name;
  std::vector<double> camera;  // camera values (after scaling)
  XYZ reference_xyz, estimated_xyz;
  Lab reference_lab, estimated_lab;
  double delta_e_ab = 0.0;
  double delta_e_00 = 0.0;
};

struct DifferenceStats {
  double mean = 0.0, median = 0.0, max = 0.0;
  std::string max_patch;
};

struct Histogram {
  double bin_width = 1.0;     // ΔE units; bins [i·w, (i+1)·w)
  std::vector<int> count_ab;  // ΔE*ab per bin
  std::vector<int> count_00;  // ΔE00 per bin
};

struct CheckerEvaluation {
  std::vector<PatchResult> patches;
  XYZ white;  // CIELAB reference white
  DifferenceStats delta_e_ab, delta_e_00;
  Histogram histogram;
  double camera_scale = 1.0;  // the factor applied to the camera values (see evaluate_checker)
  std::string scaling;        // how camera_scale was chosen
};

// How the camera values are put on the XYZ scale (Y of the perfect diffuser = 100):
//   none:          used as given;
//   perfect_white: camera_white (the camera values of the perfect diffuser) must map to Y = 100;
//   white_patch:   the patch named `white_patch_name` gets the estimated Y of its reference.
enum class CameraScaling { none, perfect_white, white_patch };
inline constexpr EnumEntry<CameraScaling> kCameraScalingNames[] = {
    {CameraScaling::none, "none"},
    {CameraScaling::white_patch, "white-patch"},
    {CameraScaling::perfect_white, "perfect-white"}};
constexpr EnumTable<CameraScaling> enum_table(CameraScaling) { return {"scaling", kCameraScalingNames}; }
struct CheckerOptions {
  CameraScaling scaling = CameraScaling::none;
  std::vector<double> camera_white;
  std::string white_patch_name = "white_9.5";
  double histogram_bin_width = 1.0;
};

// camera: P × N, reference_xyz: P × 3 (Y of the perfect diffuser = 100), white: the CIELAB white.
CheckerEvaluation evaluate_checker(const std::vector<std::string>& patch_names, const Eigen::MatrixXd& camera,
                                   const Eigen::MatrixXd& reference_xyz, const ColourMatrix& matrix,
                                   const XYZ& white, const CheckerOptions& options = {});

// The whole procedure on spectra ([Sole2019]'s, simulated): the patches' camera signals
// C_k = Σ I R Q_k Δλ ([PaperIII, Eq 12] with L = I·R), M̂ from the sensitivities ([PaperII, Eq 5],
// optionally mapping the illuminant's white exactly), scaling by the perfect diffuser's camera
// signal, reference XYZ from the spectra under the same illuminant, CIELAB relative to its white.
struct SimulatedCheckerOptions {
  Observer observer = Observer::cie1931_2deg;
  bool map_white_exactly = false;
  bool weight_by_illuminant = false;  // fit M̂ to the illuminant-weighted CMFs
  double histogram_bin_width = 1.0;
  // The sensitivities M̂ is fitted to, when they differ from the camera that renders the patches
  // (e.g. curves estimated from monochromator data, as in [Sole2019]); nullptr = the camera itself.
  const Camera* fit_camera = nullptr;
};
struct SimulatedChecker {
  ColourMatrix matrix;
  CheckerEvaluation evaluation;
};
SimulatedChecker simulate_checker(const Camera& camera, const Spectrum& illuminant,
                                  const std::vector<NamedSpectrum>& patches,
                                  const SimulatedCheckerOptions& options = {});

DifferenceStats difference_stats(const std::vector<double>& values, const std::vector<std::string>& names);

// Output: per-patch CSV text (patch,<channels>,X_ref,Y_ref,Z_ref,L_ref,a_ref,b_ref,X_est,Y_est,
// Z_est,L_est,a_est,b_est,dE_ab,dE00), histogram CSV text (bin_low,bin_high,count_dE_ab,
// count_dE00), summary JSON (no provenance; the caller adds it).
std::string checker_patches_csv(const CheckerEvaluation& e, const std::vector<std::string>& channels);
std::string checker_histogram_csv(const CheckerEvaluation& e);
nlohmann::json checker_summary_json(const CheckerEvaluation& e);

}  // namespace photogonio::colour
