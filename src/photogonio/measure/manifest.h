#pragma once
// The capture manifest (format with a full example in docs/measure.md): a TOML file
// naming the setup, the camera, the light's SPD, per light its exposure bracket and dark
// frames, the strips' rows, the reference white and how to average. Relative paths are
// resolved against the manifest's folder; every bad field is an InputError naming the file,
// the line and the field.
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "photogonio/colour/camera.h"
#include "photogonio/colour/spectrum.h"
#include "photogonio/core/enum_names.h"
#include "photogonio/geometry/ruler.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/geometry/uncertainty.h"
#include "photogonio/imaging/response_curve.h"
#include "photogonio/imaging/strip.h"

namespace photogonio::measure {

// One exposure of a bracket.
struct ExposureImage {
  std::filesystem::path file;
  double exposure_s = std::numeric_limits<double>::quiet_NaN();  // NaN: from the file's metadata
  // true: exposure_s is right and the exposure the file records is wrong (otherwise the two
  // must agree within kExposureTolerance).
  bool exposure_override = false;
  std::vector<std::filesystem::path> dark;  // averaged; may be empty
  long line = 0;                            // the manifest line of its exposure_s (else its file)
};

// A stated exposure_s and the file's recorded exposure disagreeing by more than this fraction
// of the file's value is an error unless exposure_override = true.
inline constexpr double kExposureTolerance = 0.01;

struct LightCapture {
  std::string id;  // a light of the setup
  std::vector<ExposureImage> images;
};

// Rows [begin, end) of the full source image.
struct RowBand {
  int begin = 0;
  int end = 0;
  int count() const { return end - begin; }
};

enum class ReferenceKind {
  kWhiteOnCylinder,  // a white sheet wrapped on the cylinder [PaperVI, Eq 2–3]
  kFlatTile,         // a flat Spectralon tile at a stated position and normal [PaperIV, Eq 3]
};
inline constexpr EnumEntry<ReferenceKind> kReferenceKindNames[] = {
    {ReferenceKind::kWhiteOnCylinder, "white-on-cylinder"}, {ReferenceKind::kFlatTile, "flat-tile"}};
constexpr EnumTable<ReferenceKind> enum_table(ReferenceKind) {
  return {"reference type", kReferenceKindNames};
}

// A reference white's radiance factor above this is taken for a percentage (90 for 0.9).
inline constexpr double kMaxReferenceRadianceFactor = 1.5;

// Fewer usable samples (no flag) than this for a light is an error (manifest min_usable_samples,
// extract --min-usable-samples).
inline constexpr int kDefaultMinUsableSamples = 20;

struct Reference {
  ReferenceKind kind = ReferenceKind::kWhiteOnCylinder;
  // The reference's radiance factor per camera channel (resolved from 1 value, a list, or a
  // spectrum file through the camera and the light SPD).
  std::vector<double> radiance_factor;
  std::string radiance_factor_source;  // "1", "list", or the spectrum file
  // Flat tile: centre (world frame, mm), unit normal (world frame), and its image columns
  // [column_begin, column_end) (its rows are regions.reference_rows).
  Eigen::Vector3d tile_centre_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d tile_normal = Eigen::Vector3d::UnitZ();
  int tile_column_begin = 0, tile_column_end = 0;
};

// The sensor noise model used for HDR weights and the image part of u_β; thresholds.
struct SensorSettings {
  double gain_e_per_dn = 1.0;
  double read_noise_dn = 2.0;
  double saturation_fraction = 0.98;
  double saturation_dn = std::numeric_limits<double>::quiet_NaN();  // NaN: from the files
  double underexposed_dn = 16.0;
};

// Standard uncertainties of the setup (geometry's SIGMAS format; [Sole2019, Table 3.1]);
// only when the manifest states them (`uncertainty = "sigmas.toml"` or an inline
// [uncertainty] table) does u_β include the geometric part.
struct GeometricUncertainty {
  bool stated = false;
  std::string source;
  geometry::SetupSigmas sigmas;
};

// An angular-ruler strip in the pictures (the manifest's optional [ruler] table, written by
// `photogonio simulate --ruler`): the printed ruler of the geometry module's calibration in its
// own rows, outside both strips. extract does not use it; `photogonio calibrate ruler
// --manifest` takes its rows and ticks from it.
struct RulerRegion {
  RowBand rows;
  std::filesystem::path ticks_file;  // CSV with a column theta_s_deg (resolved)
  geometry::RulerSpec spec;          // ticks (from ticks_file), tick width, paper and ink
};

// Whose rows give a sample's angles.
enum class AngleRows {
  kStripMean,  // l and v averaged over the strip's rows (default)
  kCentreRow,  // the strip's centre row
};
inline constexpr EnumEntry<AngleRows> kAngleRowsNames[] = {{AngleRows::kStripMean, "strip-mean"},
                                                           {AngleRows::kCentreRow, "centre-row"}};
constexpr EnumTable<AngleRows> enum_table(AngleRows) { return {"angle rows", kAngleRowsNames}; }

struct Manifest {
  std::filesystem::path path;  // the manifest file
  std::filesystem::path dir;   // its folder (relative paths are resolved against it)
  geometry::Setup setup;
  std::string setup_source;              // the setup file, or "<manifest> [setup]"
  std::string camera_spec;               // "generic" | "rgb" | SSF CSV path (resolved)
  std::optional<colour::Camera> camera;  // absent for "rgb"
  std::string light_spd_spec;            // "A" (or D50, D65, E) | spectrum CSV path (resolved)
  colour::Spectrum light_spd;
  std::vector<LightCapture> lights;
  RowBand sample_rows, reference_rows;
  int column_begin = 0, column_end = -1;  // usable columns ([regions] columns)
  int column_stride = 1;
  imaging::RowAverage row_average = imaging::RowAverage::kSigmaClip;
  double clip_sigma = 3.0;
  AngleRows angle_rows = AngleRows::kStripMean;
  double max_angle_deg = 80.0;        // θ_i or θ_r beyond: flagged outside_usable
  bool irradiance_correction = true;  // scale by E_reference / E_sample from the geometry
  Reference reference;
  SensorSettings sensor;
  GeometricUncertainty uncertainty;
  std::optional<RulerRegion> ruler;
  // The camera response curve that linearises non-linear images (`response = "crf.csv"`);
  // without it, non-linear images are an error.
  std::optional<imaging::ResponseCurve> response;
  std::filesystem::path response_file;
  // A light with fewer usable samples than this is an error (`min_usable_samples`).
  int min_usable_samples = kDefaultMinUsableSamples;

  // Every input file (setup, camera, SPD, images, darks) for provenance and --force checks.
  std::vector<std::filesystem::path> input_files() const;
};

// Reads and validates a manifest (files are checked to exist; images are not opened).
Manifest load_manifest(const std::filesystem::path& path);
// Parses manifest text; `path` gives the folder for relative paths and names the source.
Manifest parse_manifest(const std::string& text, const std::filesystem::path& path);

}  // namespace photogonio::measure
