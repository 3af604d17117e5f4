#pragma once
// From rendered channels to pictures: the output colour space (camera channels, or linear sRGB
// through M̂ and a Bradford chromatic adaptation to D65), CIELAB for ΔE00, tone mapping and
// the 8-bit sRGB encoding.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "photogonio/colour/colorimetry.h"
#include "photogonio/colour/colour_matrix.h"
#include "photogonio/core/enum_names.h"
#include "photogonio/render/integrator.h"

namespace photogonio::render {

// Bradford cone-response matrix ([Lam1985]; [Hunt2004, §34.9]).
Eigen::Matrix3d bradford_cone_matrix();
// The von Kries-type Bradford adaptation XYZ_dst = A · XYZ_src that maps src_white onto dst_white.
Eigen::Matrix3d bradford_adaptation(const colour::XYZ& src_white, const colour::XYZ& dst_white);
// CIE XYZ (D65, Y of white = 1) → linear sRGB ([IEC61966-2-1:1999, Eq 5.2] inverse; D65 white).
Eigen::Matrix3d xyz_to_linear_srgb();
Eigen::Matrix3d linear_srgb_to_xyz();
// sRGB transfer function [IEC61966-2-1:1999, Eq 5.1]: linear [0, 1] → encoded [0, 1].
double srgb_encode(double linear);

enum class ColourMode { camera, srgb };
inline constexpr EnumEntry<ColourMode> kColourModeNames[] = {{ColourMode::camera, "camera"},
                                                             {ColourMode::srgb, "srgb"}};
constexpr EnumTable<ColourMode> enum_table(ColourMode) { return {"colour mode", kColourModeNames}; }

// How rendered channel values c (N of them) become output RGB and CIE XYZ.
//  - camera: output = the camera channels themselves (N = 1 or 3), shown on screen as if they
//    were linear sRGB; XYZ for ΔE00 through M̂ when a matrix is given, else through the sRGB
//    matrix (the channels taken as linear sRGB; `assumption` says so).
//  - srgb: XYZ = M̂ c; the camera white (M̂ · 1: a perfect white diffuser, all channels 1 in
//    radiance-factor units) is adapted to D65 by Bradford, then XYZ → linear sRGB. Without M̂
//    (1 or 3 channels) the channels are taken as linear sRGB: output = c (grey: R = G = B = c).
struct ColourTransform {
  ColourMode mode = ColourMode::camera;
  std::vector<std::string> channels;
  Eigen::MatrixXd to_xyz;     // 3 × N: rendered channels → XYZ (for CIELAB)
  Eigen::MatrixXd to_output;  // 3 × N (or 1 × 1 grey): rendered channels → output RGB
  colour::XYZ white_xyz;      // XYZ of channel values all 1
  std::string description;    // for the metadata: what was done
  std::string assumption;     // "" or what had to be assumed

  int output_channels() const { return static_cast<int>(to_output.rows()); }
  nlohmann::json to_json() const;
};
ColourTransform make_colour_transform(ColourMode mode, const std::vector<std::string>& channels,
                                      const std::optional<colour::ColourMatrix>& matrix);
ColourMode parse_colour_mode(const std::string& name);  // "camera" | "srgb"

// The run's M̂ for a material file: camera_to_xyz.json in the file's directory (where `run` and
// `demo` write it beside the FIT JSONs), when it exists and its channels are the material's.
struct RunMatrix {
  colour::ColourMatrix matrix;
  std::filesystem::path path;
};
std::optional<RunMatrix> run_matrix_beside(const std::filesystem::path& material,
                                           const std::vector<std::string>& channels);
// The M̂ a picture of `material` is shown through: the file `matrix_option` (--matrix) when
// given, else the run's beside the material (run_matrix_beside), else none.
std::optional<RunMatrix> display_matrix(const std::string& matrix_option,
                                        const std::filesystem::path& material,
                                        const std::vector<std::string>& channels);

// Output-space linear image: out(x, y, k) = to_output · c(x, y).
std::vector<float> to_output_space(const RenderImage& img, const ColourTransform& t);

// Tone mapping of linear output values times `exposure` to [0, 1]: "clip" (clamp), or
// "reinhard" ([Reinhard2002, Eq 4] with L_white = 4 on each channel).
enum class ToneMap { clip, reinhard };
inline constexpr EnumEntry<ToneMap> kToneMapNames[] = {{ToneMap::clip, "clip"},
                                                       {ToneMap::reinhard, "reinhard"}};
constexpr EnumTable<ToneMap> enum_table(ToneMap) { return {"tone map", kToneMapNames}; }
ToneMap parse_tone_map(const std::string& name);
std::vector<std::uint8_t> to_srgb8(const std::vector<float>& linear, int channels, double exposure,
                                   ToneMap tm);

// CIELAB of each pixel relative to `white_level` × the transform's white (the white a perfect
// diffuser shows in the scene's brightest direction: Scene::white_radiance).
std::vector<colour::Lab> to_lab(const RenderImage& img, const ColourTransform& t, double white_level);

}  // namespace photogonio::render
