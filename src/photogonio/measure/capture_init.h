#pragma once
// `photogonio capture init`: from a folder of photographs and the setup, the capture manifest
// (docs/measure.md, "From photographs to a manifest"). The photographs are found and grouped by
// light (capture_scan.h); in each light's best-exposed image the uniform bands of rows are found
// (strip_detect.h) and the two nearest the optical centre's row are the strips; the reference is
// the one whose column profile is a diffuse white's under the setup's geometry
// (∝ cos θ_i / |PL|², [PaperVI, Eq 2–3]); the columns are the setup's usable region where both
// strips are lit and unsaturated in at least one exposure of every light. The result is the
// ordinary manifest's text with a comment block saying what was found and how well; it loads
// with load_manifest.
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "photogonio/imaging/image.h"
#include "photogonio/measure/capture_scan.h"
#include "photogonio/measure/geometry_check.h"
#include "photogonio/measure/manifest.h"
#include "photogonio/measure/refine_setup.h"
#include "photogonio/measure/strip_detect.h"

namespace photogonio::measure {

enum class ReferenceSide { kAuto, kAbove, kBelow };
inline constexpr EnumEntry<ReferenceSide> kReferenceSideNames[] = {
    {ReferenceSide::kAuto, "auto"}, {ReferenceSide::kAbove, "above"}, {ReferenceSide::kBelow, "below"}};
constexpr EnumTable<ReferenceSide> enum_table(ReferenceSide) {
  return {"reference side", kReferenceSideNames};
}

struct CaptureInitOptions {
  ScanOptions scan;
  std::filesystem::path setup;     // SETUP.toml
  std::filesystem::path manifest;  // the manifest to be written (its folder anchors the paths)
  ReferenceSide reference = ReferenceSide::kAuto;
  // --reference-factor: "" (none given: 1, with a note to replace it), a number, or a spectrum CSV.
  std::string reference_factor;
  StripDetectOptions strips;
  // Auto choice: the reference's profile residual must be below this fraction of the other
  // strip's, else the choice is refused (both look like a diffuse white, or neither does).
  double reference_residual_ratio = 0.5;
  // The best-exposed image of a light: the longest exposure with at most this fraction of the
  // usable region's pixels saturated.
  double max_saturated_fraction = 0.02;
  // A picture of the band search, decoded whole, keeps the rows of its strips and this many
  // more on each side (the strips common to every light may lie a few rows off one light's)
  // for the later reads, so that a file that cannot be read band by band is decoded once.
  int kept_rows_slack = 32;
  SensorSettings sensor;  // saturation_fraction and underexposed_dn of the column check
  // The geometry check on the manifest found (geometry_check.h): a failure is an InputError
  // unless refine_setup, which fits the setup to the pictures (refine_setup.h) and points the
  // manifest at SETUP.refined.toml beside it.
  GeometryCheckOptions geometry;
  bool refine_setup = false;
  std::string command;  // recorded in the refined setup's comments
};

// The lit silhouette's and the terminator's columns in one light's image, as the geometry check
// measured them, beside the setup's prediction (a tangent ray; cos θ_i = 0); NaN when not found
// or not in the picture. The preview draws them.
struct EdgeColumns {
  double silhouette_predicted = std::numeric_limits<double>::quiet_NaN();  // the lit side's
  double silhouette_measured = std::numeric_limits<double>::quiet_NaN();
  double terminator_predicted = std::numeric_limits<double>::quiet_NaN();
  double terminator_measured = std::numeric_limits<double>::quiet_NaN();
};

struct LightDetection {
  std::string id;
  std::filesystem::path image;  // the best-exposed image, where the strips were found
  double exposure_s = 0.0;
  double saturated_fraction = 0.0;  // of its usable-region pixels
  DetectedBands bands;
  RowBand above, below;  // the two bands nearest the optical centre's row
  // Relative RMS residual of each strip's column profile from a diffuse white's
  // (s · cos θ_i / |PL|², s fitted): small for the reference white.
  double residual_above = 0.0, residual_below = 0.0;
  int profile_columns = 0;  // columns that entered the residuals
  int good_columns = 0;     // usable columns where both strips are lit and unsaturated
  // Each strip's channel mean per column in the best-exposed image; the reference's.
  std::vector<float> above_profile, below_profile, reference_profile;
  EdgeColumns edges;
  // The best-exposed image binned picture_bin × picture_bin (for the preview): source pixel
  // (x, y) is picture pixel (x / picture_bin, y / picture_bin).
  imaging::Image picture;
  int picture_bin = 1;
};

struct CaptureInitResult {
  std::string manifest_text;
  CaptureScan scan;
  std::vector<LightDetection> lights;
  RowBand sample_band, reference_band;  // the bands common to every light
  RowBand sample_rows, reference_rows;  // the strips' rows written
  bool reference_below = true;
  std::string reference_decided_by;          // "profile" | "--reference"
  int usable_first = 0, usable_end = 0;      // the setup's usable region (centre row)
  int cylinder_first = 0, cylinder_end = 0;  // the columns whose ray meets the cylinder (centre row)
  int column_begin = 0, column_end = 0;      // the columns written
  std::vector<std::string> warnings;         // also in the comment block
  GeometryCheck geometry;                    // with the given setup
  std::optional<SetupRefinement> refinement;
  std::optional<GeometryCheck> refined_check;  // with the refined setup
  std::filesystem::path refined_setup;         // where SETUP.refined.toml is to be written (empty: none)
  std::string refined_setup_text;
  // Whole-file decodes of the files that cannot be read band by band (OpenCV's formats, camera
  // raw): one per such file when every read was served from its one decode.
  int decodes = 0;
  nlohmann::json summary() const;  // what --json prints
};

// Throws InputError (bad input: no exposure time, an image of no light, a light without images,
// no strips, ambiguous reference, no usable column, a bad --reference-factor, …).
CaptureInitResult capture_init(const CaptureInitOptions& options);

}  // namespace photogonio::measure
