#include "photogonio/render/display_colour.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "photogonio/core/error.h"

namespace photogonio::render {

Eigen::Matrix3d bradford_cone_matrix() {
  Eigen::Matrix3d m;
  m << 0.8951, 0.2664, -0.1614, -0.7502, 1.7135, 0.0367, 0.0389, -0.0685, 1.0296;
  return m;
}

Eigen::Matrix3d bradford_adaptation(const colour::XYZ& src, const colour::XYZ& dst) {
  const Eigen::Matrix3d m = bradford_cone_matrix();
  const Eigen::Vector3d s = m * Eigen::Vector3d(src.X, src.Y, src.Z);
  const Eigen::Vector3d d = m * Eigen::Vector3d(dst.X, dst.Y, dst.Z);
  if (!(s.array().abs() > 0.0).all())
    throw ComputeError("Bradford adaptation: source white has a zero cone response");
  return m.inverse() * d.cwiseQuotient(s).asDiagonal() * m;
}

Eigen::Matrix3d linear_srgb_to_xyz() {
  Eigen::Matrix3d m;
  m << 0.4124, 0.3576, 0.1805, 0.2126, 0.7152, 0.0722, 0.0193, 0.1192, 0.9505;
  return m;
}
Eigen::Matrix3d xyz_to_linear_srgb() {
  Eigen::Matrix3d m;
  m << 3.2406, -1.5372, -0.4986, -0.9689, 1.8758, 0.0415, 0.0557, -0.2040, 1.0570;
  return m;
}

double srgb_encode(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

ColourMode parse_colour_mode(const std::string& name) { return parse_enum<ColourMode>(name, "--colour"); }

std::optional<RunMatrix> run_matrix_beside(const std::filesystem::path& material,
                                           const std::vector<std::string>& channels) {
  std::error_code ec;
  const auto path = material.parent_path() / "camera_to_xyz.json";
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  auto m = colour::read_matrix_json(path);
  if (m.channels != channels) return std::nullopt;
  return RunMatrix{std::move(m), path};
}

std::optional<RunMatrix> display_matrix(const std::string& matrix_option,
                                        const std::filesystem::path& material,
                                        const std::vector<std::string>& channels) {
  if (!matrix_option.empty()) return RunMatrix{colour::read_matrix_json(matrix_option), matrix_option};
  return run_matrix_beside(material, channels);
}

nlohmann::json ColourTransform::to_json() const {
  nlohmann::json j{{"mode", std::string(enum_name(mode))},
                   {"channels", channels},
                   {"description", description},
                   {"white_xyz", {white_xyz.X, white_xyz.Y, white_xyz.Z}}};
  auto rows = [](const Eigen::MatrixXd& m) {
    nlohmann::json r = nlohmann::json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
      r.push_back(row);
    }
    return r;
  };
  j["to_output"] = rows(to_output);
  j["to_xyz"] = rows(to_xyz);
  if (!assumption.empty()) j["assumption"] = assumption;
  return j;
}

ColourTransform make_colour_transform(ColourMode mode, const std::vector<std::string>& channels,
                                      const std::optional<colour::ColourMatrix>& matrix) {
  ColourTransform t;
  t.mode = mode;
  t.channels = channels;
  const auto n = static_cast<Eigen::Index>(channels.size());
  if (matrix) {
    if (matrix->to_xyz.cols() != n || matrix->channels != channels)
      throw InputError("--matrix", 0, "channels",
                       "the matrix's channels do not match the material's channels");
    t.to_xyz = matrix->to_xyz;
  } else if (n == 3) {
    t.to_xyz = linear_srgb_to_xyz();
  } else if (n == 1) {
    t.to_xyz = linear_srgb_to_xyz() * Eigen::Vector3d::Ones();
  } else {
    throw InputError("--matrix", 0, "",
                     "a " + std::to_string(n) + "-channel material needs a colour matrix (M.json)");
  }
  const Eigen::Vector3d w = t.to_xyz * Eigen::VectorXd::Ones(n);
  t.white_xyz = {w.x(), w.y(), w.z()};
  if (mode == ColourMode::camera) {
    if (n != 1 && n != 3)
      throw InputError("--colour", 0, "", "camera output needs 1 or 3 channels; use --colour srgb");
    t.to_output = Eigen::MatrixXd::Identity(n, n);
    t.description =
        "camera channels (" + std::to_string(n) + "), written unchanged; PNG shows them as sRGB primaries";
    if (!matrix)
      t.assumption = "no colour matrix: for CIELAB the camera channels are taken as linear sRGB (D65)";
    return t;
  }
  if (!matrix) {
    // No M̂: the camera channels are taken as linear sRGB already (a grey channel as R = G = B).
    t.to_output = n == 3 ? Eigen::MatrixXd(Eigen::MatrixXd::Identity(3, 3)) : Eigen::MatrixXd::Ones(3, 1);
    t.description = "linear sRGB (D65): no colour matrix, the camera channels taken as linear sRGB";
    t.assumption = "no colour matrix: the camera channels are taken as linear sRGB (D65)";
    return t;
  }
  const colour::XYZ d65{0.95047, 1.0, 1.08883};  // D65 white, 2° observer, Y = 1 [CIE015:2018, Table 11.3]
  const colour::XYZ src{w.x() / w.y(), 1.0, w.z() / w.y()};
  const Eigen::Matrix3d adapt = bradford_adaptation(src, d65);
  t.to_output = xyz_to_linear_srgb() * adapt * t.to_xyz;
  t.description =
      "linear sRGB (D65): XYZ = M̂·c, camera white M̂·1 adapted to D65 by Bradford, XYZ→sRGB (IEC 61966-2-1)";
  return t;
}

std::vector<float> to_output_space(const RenderImage& img, const ColourTransform& t) {
  const int k = t.output_channels();
  const std::size_t pixels = static_cast<std::size_t>(img.width) * img.height;
  std::vector<float> out(pixels * k);
  Eigen::VectorXd c(img.channels);
  for (std::size_t p = 0; p < pixels; ++p) {
    for (int i = 0; i < img.channels; ++i) c[i] = img.radiance[p * img.channels + i];
    const Eigen::VectorXd o = t.to_output * c;
    for (int i = 0; i < k; ++i) out[p * k + i] = static_cast<float>(o[i]);
  }
  return out;
}

ToneMap parse_tone_map(const std::string& name) { return parse_enum<ToneMap>(name, "--tonemap"); }

std::vector<std::uint8_t> to_srgb8(const std::vector<float>& linear, int, double exposure, ToneMap tm) {
  std::vector<std::uint8_t> out(linear.size());
  const double white2 = 16.0;  // L_white = 4
  for (std::size_t i = 0; i < linear.size(); ++i) {
    double v = std::max(0.0, static_cast<double>(linear[i]) * exposure);
    if (tm == ToneMap::reinhard) v = v * (1.0 + v / white2) / (1.0 + v);
    out[i] = static_cast<std::uint8_t>(std::lround(255.0 * srgb_encode(v)));
  }
  return out;
}

std::vector<colour::Lab> to_lab(const RenderImage& img, const ColourTransform& t, double white_level) {
  const std::size_t pixels = static_cast<std::size_t>(img.width) * img.height;
  std::vector<colour::Lab> lab(pixels);
  const colour::XYZ white{t.white_xyz.X * white_level, t.white_xyz.Y * white_level,
                          t.white_xyz.Z * white_level};
  Eigen::VectorXd c(img.channels);
  for (std::size_t p = 0; p < pixels; ++p) {
    for (int i = 0; i < img.channels; ++i) c[i] = std::max(0.0f, img.radiance[p * img.channels + i]);
    const Eigen::Vector3d xyz = t.to_xyz * c;
    lab[p] = colour::xyz_to_lab({xyz.x(), xyz.y(), xyz.z()}, white);
  }
  return lab;
}

}  // namespace photogonio::render
