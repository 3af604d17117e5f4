#include "photogonio/colour/checker.h"

#include <algorithm>
#include <cmath>

#include "photogonio/colour/difference.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"

namespace photogonio::colour {

DifferenceStats difference_stats(const std::vector<double>& v, const std::vector<std::string>& names) {
  DifferenceStats s;
  if (v.empty()) return s;
  double sum = 0.0;
  std::size_t imax = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += v[i];
    if (v[i] > v[imax]) imax = i;
  }
  s.mean = sum / static_cast<double>(v.size());
  s.max = v[imax];
  s.max_patch = imax < names.size() ? names[imax] : "";
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  s.median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  return s;
}

CheckerEvaluation evaluate_checker(const std::vector<std::string>& names, const Eigen::MatrixXd& camera,
                                   const Eigen::MatrixXd& reference_xyz, const ColourMatrix& matrix,
                                   const XYZ& white, const CheckerOptions& o) {
  const auto p = static_cast<Eigen::Index>(names.size());
  if (camera.rows() != p || reference_xyz.rows() != p || reference_xyz.cols() != 3)
    throw InputError("checker: patch names, camera values and reference XYZ differ in number");
  if (camera.cols() != matrix.to_xyz.cols())
    throw InputError("checker: the camera has " + std::to_string(camera.cols()) + " channels, the matrix " +
                     std::to_string(matrix.to_xyz.cols()));
  if (!(o.histogram_bin_width > 0.0)) throw InputError("checker: the histogram bin width must be positive");
  CheckerEvaluation e;
  e.white = white;
  switch (o.scaling) {
    case CameraScaling::none:
      e.scaling = "none";
      break;
    case CameraScaling::perfect_white: {
      if (static_cast<Eigen::Index>(o.camera_white.size()) != camera.cols())
        throw InputError("checker: the perfect white needs one camera value per channel");
      const double y = matrix.apply(o.camera_white).Y;
      if (!(y > 0.0)) throw InputError("checker: the perfect white maps to Y ≤ 0 through the matrix");
      e.camera_scale = white.Y / y;
      e.scaling = "perfect_white";
      break;
    }
    case CameraScaling::white_patch: {
      const auto it = std::find(names.begin(), names.end(), o.white_patch_name);
      if (it == names.end())
        throw InputError("checker: no patch named '" + o.white_patch_name + "' to scale by");
      const auto i = static_cast<Eigen::Index>(it - names.begin());
      const Eigen::VectorXd c = camera.row(i).transpose();
      const double y = matrix.apply(c.data()).Y;
      if (!(y > 0.0))
        throw InputError("checker: patch '" + o.white_patch_name + "' maps to Y ≤ 0 through the matrix");
      e.camera_scale = reference_xyz(i, 1) / y;
      e.scaling = "white_patch:" + o.white_patch_name;
      break;
    }
  }
  std::vector<double> ab, de00;
  for (Eigen::Index i = 0; i < p; ++i) {
    PatchResult r;
    r.name = names[static_cast<std::size_t>(i)];
    for (Eigen::Index k = 0; k < camera.cols(); ++k) r.camera.push_back(e.camera_scale * camera(i, k));
    r.reference_xyz = {reference_xyz(i, 0), reference_xyz(i, 1), reference_xyz(i, 2)};
    r.estimated_xyz = matrix.apply(r.camera);
    r.reference_lab = xyz_to_lab(r.reference_xyz, white);
    r.estimated_lab = xyz_to_lab(r.estimated_xyz, white);
    r.delta_e_ab = delta_e_76(r.reference_lab, r.estimated_lab);
    r.delta_e_00 = delta_e_2000(r.reference_lab, r.estimated_lab);
    ab.push_back(r.delta_e_ab);
    de00.push_back(r.delta_e_00);
    e.patches.push_back(std::move(r));
  }
  e.delta_e_ab = difference_stats(ab, names);
  e.delta_e_00 = difference_stats(de00, names);
  const double top = std::max(e.delta_e_ab.max, e.delta_e_00.max);
  const auto bins = static_cast<std::size_t>(std::floor(top / o.histogram_bin_width)) + 1;
  e.histogram.bin_width = o.histogram_bin_width;
  e.histogram.count_ab.assign(bins, 0);
  e.histogram.count_00.assign(bins, 0);
  for (std::size_t i = 0; i < ab.size(); ++i) {
    ++e.histogram.count_ab[std::min(bins - 1, static_cast<std::size_t>(ab[i] / o.histogram_bin_width))];
    ++e.histogram.count_00[std::min(bins - 1, static_cast<std::size_t>(de00[i] / o.histogram_bin_width))];
  }
  return e;
}

SimulatedChecker simulate_checker(const Camera& camera, const Spectrum& illuminant,
                                  const std::vector<NamedSpectrum>& patches,
                                  const SimulatedCheckerOptions& o) {
  validate(camera, camera.name);
  validate(illuminant, "illuminant");
  SimulatedChecker out;
  const Camera& fit_camera = o.fit_camera ? *o.fit_camera : camera;
  if (fit_camera.channel_count() != camera.channel_count())
    throw InputError("checker: the fitted sensitivities and the camera differ in channel count");
  const WhitePair white_raw = raw_white(fit_camera, illuminant, o.observer);
  MatrixFitOptions fit;
  if (o.weight_by_illuminant) fit.illuminant = &illuminant;
  if (o.map_white_exactly) {
    fit.white_camera = white_raw.camera;
    fit.white_xyz = white_raw.xyz;
  }
  out.matrix = fit_matrix_from_sensitivities(fit_camera, o.observer, fit);

  // Colour signals L = I·R on 1 nm (R extended with its end values, as reflectance_to_xyz does).
  const double lo = std::max(360.0, std::ceil(illuminant.wavelength_nm.front()));
  const double hi = std::min(830.0, std::floor(illuminant.wavelength_nm.back()));
  const auto grid = regular_grid(lo, hi, 1.0);
  std::vector<std::string> names;
  Eigen::MatrixXd cam(static_cast<Eigen::Index>(patches.size()),
                      static_cast<Eigen::Index>(camera.channel_count()));
  Eigen::MatrixXd ref(static_cast<Eigen::Index>(patches.size()), 3);
  for (std::size_t i = 0; i < patches.size(); ++i) {
    Spectrum radiance;
    radiance.wavelength_nm = grid;
    for (double l : grid) radiance.value.push_back(illuminant.at(l) * patches[i].spectrum.at_clamped(l));
    const auto c = camera_signal(camera, radiance);  // [PaperIII, Eq 12]
    for (std::size_t k = 0; k < c.size(); ++k)
      cam(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = c[k];
    const XYZ x = reflectance_to_xyz(patches[i].spectrum, illuminant, o.observer);
    ref.row(static_cast<Eigen::Index>(i)) << x.X, x.Y, x.Z;
    names.push_back(patches[i].name);
  }
  Spectrum white_radiance;
  white_radiance.wavelength_nm = grid;
  for (double l : grid) white_radiance.value.push_back(illuminant.at(l));
  CheckerOptions co;
  co.scaling = CameraScaling::perfect_white;
  co.camera_white = camera_signal(camera, white_radiance);
  co.histogram_bin_width = o.histogram_bin_width;
  out.evaluation = evaluate_checker(names, cam, ref, out.matrix, white_point(illuminant, o.observer), co);
  return out;
}

std::string checker_patches_csv(const CheckerEvaluation& e, const std::vector<std::string>& channels) {
  std::vector<std::string> header{"patch"};
  header.insert(header.end(), channels.begin(), channels.end());
  for (const char* h : {"X_ref", "Y_ref", "Z_ref", "L_ref", "a_ref", "b_ref", "X_est", "Y_est", "Z_est",
                        "L_est", "a_est", "b_est", "dE_ab", "dE00"})
    header.emplace_back(h);
  CsvWriter w(header);
  w.comment("camera values after scaling (" + e.scaling + ", factor " + format_number(e.camera_scale) +
            "); XYZ with Y(perfect diffuser) = 100; CIELAB white X,Y,Z = " + format_number(e.white.X) + "," +
            format_number(e.white.Y) + "," + format_number(e.white.Z));
  for (const auto& p : e.patches) {
    std::vector<std::string> row{p.name};
    for (double c : p.camera) row.push_back(format_number(c));
    for (double v :
         {p.reference_xyz.X, p.reference_xyz.Y, p.reference_xyz.Z, p.reference_lab.L, p.reference_lab.a,
          p.reference_lab.b, p.estimated_xyz.X, p.estimated_xyz.Y, p.estimated_xyz.Z, p.estimated_lab.L,
          p.estimated_lab.a, p.estimated_lab.b, p.delta_e_ab, p.delta_e_00})
      row.push_back(format_number(v));
    w.row(row);
  }
  return w.str();
}

std::string checker_histogram_csv(const CheckerEvaluation& e) {
  CsvWriter w({"bin_low", "bin_high", "count_dE_ab", "count_dE00"});
  for (std::size_t i = 0; i < e.histogram.count_ab.size(); ++i) {
    const double lo = static_cast<double>(i) * e.histogram.bin_width;
    w.row({format_number(lo), format_number(lo + e.histogram.bin_width),
           std::to_string(e.histogram.count_ab[i]), std::to_string(e.histogram.count_00[i])});
  }
  return w.str();
}

nlohmann::json checker_summary_json(const CheckerEvaluation& e) {
  auto stats = [](const DifferenceStats& s) {
    return nlohmann::json{{"mean", s.mean}, {"median", s.median}, {"max", s.max}, {"max_patch", s.max_patch}};
  };
  return {{"patches", e.patches.size()},
          {"white_xyz", {e.white.X, e.white.Y, e.white.Z}},
          {"camera_scaling", e.scaling},
          {"camera_scale", e.camera_scale},
          {"dE_ab", stats(e.delta_e_ab)},
          {"dE00", stats(e.delta_e_00)},
          {"histogram",
           {{"bin_width", e.histogram.bin_width},
            {"count_dE_ab", e.histogram.count_ab},
            {"count_dE00", e.histogram.count_00}}}};
}

}  // namespace photogonio::colour
