#include "photogonio/colour/colour_matrix.h"

#include <cmath>

#include <Eigen/Dense>

#include "photogonio/core/error.h"
#include "photogonio/core/provenance.h"

namespace photogonio::colour {

namespace {

// Rows of `to_xyz` (3 × N) from min ‖Q mᵢ − tᵢ‖² for each XYZ row i, optionally subject to
// wᵀ mᵢ = xᵢ (a white mapped exactly) through the KKT system [QᵀQ w; wᵀ 0][m; μ] = [Qᵀt; x].
Eigen::MatrixXd solve_rows(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& T,
                           const std::optional<Eigen::VectorXd>& w, const std::optional<Eigen::Vector3d>& x) {
  const Eigen::Index n = Q.cols();
  Eigen::MatrixXd M(3, n);
  // Collinear rows of Q (patches whose camera values lie on one line or plane, or a channel that
  // is zero or a multiple of another) leave the matrix undetermined: refused, not solved.
  const auto qr = Q.colPivHouseholderQr();
  if (qr.rank() < n)
    throw InputError("matrix fit: the camera values have rank " + std::to_string(qr.rank()) +
                     " but there are " + std::to_string(n) +
                     " channels (collinear patches, or a channel that is zero or a multiple of another): "
                     "the matrix is singular");
  if (!w) {
    const Eigen::MatrixXd sol = qr.solve(T);  // N × 3
    M = sol.transpose();
    return M;
  }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 1, n + 1);
  K.topLeftCorner(n, n) = Q.transpose() * Q;
  K.block(0, n, n, 1) = *w;
  K.block(n, 0, 1, n) = w->transpose();
  const auto lu = K.fullPivLu();
  for (int i = 0; i < 3; ++i) {
    Eigen::VectorXd rhs(n + 1);
    rhs.head(n) = Q.transpose() * T.col(i);
    rhs(n) = (*x)(i);
    M.row(i) = lu.solve(rhs).head(n).transpose();
  }
  return M;
}

void set_residual(ColourMatrix& m, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& T) {
  const Eigen::MatrixXd r = Q * m.to_xyz.transpose() - T;
  const double count = static_cast<double>(T.size());
  m.residual_rms = std::sqrt(r.squaredNorm() / count);
  const double target_rms = std::sqrt(T.squaredNorm() / count);
  m.residual_relative = target_rms > 0.0 ? m.residual_rms / target_rms : 0.0;
}

}  // namespace

XYZ ColourMatrix::apply(const double* c) const {
  XYZ out;
  for (Eigen::Index k = 0; k < to_xyz.cols(); ++k) {
    out.X += to_xyz(0, k) * c[k];
    out.Y += to_xyz(1, k) * c[k];
    out.Z += to_xyz(2, k) * c[k];
  }
  return out;
}

WhitePair raw_white(const Camera& camera, const Spectrum& illuminant, Observer observer, Integration rule) {
  WhitePair w;
  const ColourMatchingFunctions& c = cmf(observer);
  const Spectrum& q0 = camera.sensitivity.at(0);
  const auto weights = quadrature_weights(q0.wavelength_nm, rule);
  for (std::size_t i = 0; i < q0.size(); ++i) {
    const double l = q0.wavelength_nm[i];
    const double e = illuminant.at(l) * weights[i];
    w.xyz.X += e * c.x.at(l);
    w.xyz.Y += e * c.y.at(l);
    w.xyz.Z += e * c.z.at(l);
  }
  w.camera.resize(camera.channel_count(), 0.0);
  for (std::size_t k = 0; k < camera.channel_count(); ++k)
    for (std::size_t i = 0; i < q0.size(); ++i) {
      const double l = q0.wavelength_nm[i];
      w.camera[k] += illuminant.at(l) * camera.sensitivity[k].at(l) * weights[i];  // [PaperIII, Eq 12]
    }
  return w;
}

ColourMatrix fit_matrix_from_sensitivities(const Camera& camera, Observer observer,
                                           const MatrixFitOptions& o) {
  validate(camera, camera.name);
  const ColourMatchingFunctions& c = cmf(observer);
  // The first channel's grid within the CMF range (360–830 nm).
  std::vector<double> grid;
  for (double l : camera.sensitivity[0].wavelength_nm)
    if (l >= c.y.wavelength_nm.front() && l <= c.y.wavelength_nm.back()) grid.push_back(l);
  const auto n = static_cast<Eigen::Index>(camera.channel_count());
  if (static_cast<Eigen::Index>(grid.size()) < n)
    throw InputError(camera.name, 0, "", "too few wavelengths within 360–830 nm to fit a matrix");
  Eigen::MatrixXd Q(static_cast<Eigen::Index>(grid.size()), n), T(static_cast<Eigen::Index>(grid.size()), 3);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double l = grid[i];
    const double wt = o.illuminant ? o.illuminant->at(l) : 1.0;
    const auto r = static_cast<Eigen::Index>(i);
    for (Eigen::Index k = 0; k < n; ++k) Q(r, k) = wt * camera.sensitivity[static_cast<std::size_t>(k)].at(l);
    T(r, 0) = wt * c.x.at(l);  // [PaperII, Eq 5]: [x̄ ȳ z̄] ≈ [Q_1 … Q_N] M̂
    T(r, 1) = wt * c.y.at(l);
    T(r, 2) = wt * c.z.at(l);
  }
  ColourMatrix m;
  m.channels = camera.channels;
  m.observer = observer_name(observer);
  std::optional<Eigen::VectorXd> w;
  std::optional<Eigen::Vector3d> x;
  if (o.white_camera || o.white_xyz) {
    if (!o.white_camera || !o.white_xyz)
      throw InputError("matrix fit: a white needs both camera values and XYZ");
    if (o.white_camera->size() != camera.channel_count())
      throw InputError("matrix fit: the white has " + std::to_string(o.white_camera->size()) +
                       " camera values, the camera " + std::to_string(camera.channel_count()) + " channels");
    w = Eigen::Map<const Eigen::VectorXd>(o.white_camera->data(), n);
    x = Eigen::Vector3d(o.white_xyz->X, o.white_xyz->Y, o.white_xyz->Z);
  }
  m.method = w ? "sensitivities+white" : "sensitivities";
  if (o.illuminant) m.method += "+illuminant-weighted";
  m.to_xyz = solve_rows(Q, T, w, x);
  set_residual(m, Q, T);
  return m;
}

ColourMatrix fit_matrix_from_patches(const std::vector<std::string>& channels, const Eigen::MatrixXd& camera,
                                     const Eigen::MatrixXd& xyz,
                                     const std::optional<std::vector<double>>& white_camera,
                                     const std::optional<XYZ>& white_xyz) {
  const auto n = static_cast<Eigen::Index>(channels.size());
  if (camera.cols() != n || xyz.cols() != 3 || camera.rows() != xyz.rows())
    throw InputError("matrix fit: patch tables must be P × N camera values and P × 3 XYZ");
  if (camera.rows() < n) throw InputError("matrix fit: need at least as many patches as channels");
  ColourMatrix m;
  m.channels = channels;
  std::optional<Eigen::VectorXd> w;
  std::optional<Eigen::Vector3d> x;
  if (white_camera && white_xyz) {
    w = Eigen::Map<const Eigen::VectorXd>(white_camera->data(), n);
    x = Eigen::Vector3d(white_xyz->X, white_xyz->Y, white_xyz->Z);
  }
  m.method = w ? "patches+white" : "patches";
  m.to_xyz = solve_rows(camera, xyz, w, x);
  set_residual(m, camera, xyz);
  return m;
}

nlohmann::json matrix_json(const ColourMatrix& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < 3; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index k = 0; k < m.to_xyz.cols(); ++k) row.push_back(m.to_xyz(i, k));
    rows.push_back(row);
  }
  return {{"channels", m.channels},
          {"observer", m.observer},
          {"method", m.method},
          {"convention",
           "XYZ = to_xyz * camera; rows X, Y, Z; columns the channels (the transpose of [PaperII]'s M)"},
          {"to_xyz", rows},
          {"residual", {{"rms", m.residual_rms}, {"relative", m.residual_relative}}}};
}

ColourMatrix matrix_from_json(const nlohmann::json& j, const std::string& source) {
  ColourMatrix m;
  try {
    if (!j.contains("channels") || !j.at("channels").is_array() || j.at("channels").empty())
      throw InputError(source, 0, "channels", "missing or empty list of channel names");
    for (const auto& c : j.at("channels")) m.channels.push_back(c.get<std::string>());
    if (!j.contains("to_xyz") || !j.at("to_xyz").is_array() || j.at("to_xyz").size() != 3)
      throw InputError(source, 0, "to_xyz", "must be three rows (X, Y, Z)");
    const auto n = static_cast<Eigen::Index>(m.channels.size());
    m.to_xyz.resize(3, n);
    for (Eigen::Index i = 0; i < 3; ++i) {
      const auto& row = j.at("to_xyz").at(static_cast<std::size_t>(i));
      if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != n)
        throw InputError(
            source, 0, "to_xyz",
            "row " + std::to_string(i + 1) + " must have one number per channel (" + std::to_string(n) + ")");
      for (Eigen::Index k = 0; k < n; ++k) {
        const auto& v = row.at(static_cast<std::size_t>(k));
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          throw InputError(source, 0, "to_xyz", "entries must be finite numbers");
        m.to_xyz(i, k) = v.get<double>();
      }
    }
    m.observer = j.value("observer", "1931-2");
    m.method = j.value("method", "");
    if (j.contains("residual")) {
      m.residual_rms = j.at("residual").value("rms", 0.0);
      m.residual_relative = j.at("residual").value("relative", 0.0);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, 0, "", std::string("not a colour matrix: ") + e.what());
  }
  return m;
}

ColourMatrix read_matrix_json(const std::filesystem::path& path) {
  return matrix_from_json(read_json_file(path), path.string());
}

}  // namespace photogonio::colour
