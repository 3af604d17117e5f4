#include "photogonio/colour/camera.h"

#include <algorithm>
#include <cmath>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"

namespace photogonio::colour {

namespace {

double gaussian(double l, double mu, double sigma) { return std::exp(-0.5 * std::pow((l - mu) / sigma, 2)); }

// Value of a reflectance-like spectrum, linearly interpolated and extended with its end values.
}  // namespace

std::size_t Camera::channel_index(const std::string& channel) const {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i] == channel) return i;
  throw InputError("camera '" + name + "' has no channel '" + channel + "'");
}

void validate(const Camera& camera, const std::string& source) {
  if (camera.channels.empty()) throw InputError(source, 0, "", "camera has no channels");
  if (camera.channels.size() != camera.sensitivity.size())
    throw InputError(source, 0, "",
                     "camera has " + std::to_string(camera.channels.size()) + " channels but " +
                         std::to_string(camera.sensitivity.size()) + " sensitivity curves");
  for (std::size_t k = 0; k < camera.channels.size(); ++k) {
    validate(camera.sensitivity[k], source);
    for (std::size_t i = 0; i < camera.sensitivity[k].size(); ++i)
      if (camera.sensitivity[k].value[i] < 0.0)
        throw InputError(
            source, 0, camera.channels[k],
            "sensitivity is negative at " + format_number(camera.sensitivity[k].wavelength_nm[i]) + " nm");
    if (!(peak_value(camera.sensitivity[k]) > 0.0))
      throw InputError(source, 0, camera.channels[k], "the sensitivity is zero at every wavelength");
  }
}

Camera generic_camera() {
  Camera c;
  c.name = "generic";
  c.channels = {"r", "g", "b"};
  c.sensitivity.resize(3);
  for (int wl = 380; wl <= 780; ++wl) {
    const double l = wl;
    const double r = 0.80 * gaussian(l, 600.0, 30.0) + 0.04 * gaussian(l, 445.0, 20.0);
    const double g = 1.00 * gaussian(l, 535.0, 36.0);
    const double b = 0.85 * gaussian(l, 455.0, 28.0);
    const double v[3] = {r, g, b};
    for (int k = 0; k < 3; ++k) {
      c.sensitivity[k].wavelength_nm.push_back(l);
      c.sensitivity[k].value.push_back(v[k]);
    }
  }
  return c;
}

Camera read_camera_csv(const std::filesystem::path& path) {
  const CsvTable t = read_csv(path);
  const std::size_t wl_col = t.column_index("wavelength_nm");
  if (t.header.size() < 2)
    throw InputError(t.source, 0, "", "a sensitivity file needs wavelength_nm and at least one channel");
  if (t.row_count() < 2)
    throw InputError(t.source, 0, "", "a sensitivity file needs at least two wavelengths");
  Camera c;
  c.name = path.filename().string();
  std::vector<std::size_t> cols;
  for (std::size_t i = 0; i < t.header.size(); ++i)
    if (i != wl_col) {
      if (t.header[i].empty()) throw InputError(t.source, 0, "", "a channel column has an empty name");
      c.channels.push_back(t.header[i]);
      cols.push_back(i);
    }
  c.sensitivity.resize(cols.size());
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double wl = t.number(r, wl_col);
    if (r > 0 && !(wl > c.sensitivity[0].wavelength_nm.back()))
      throw InputError(t.source, t.row_line[r], "wavelength_nm", "wavelengths must increase strictly");
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double v = t.number(r, cols[k]);
      if (v < 0.0)
        throw InputError(t.source, t.row_line[r], c.channels[k], "sensitivity must not be negative");
      c.sensitivity[k].wavelength_nm.push_back(wl);
      c.sensitivity[k].value.push_back(v);
    }
  }
  validate(c, t.source);
  return c;
}

std::string camera_csv(const Camera& camera, const std::vector<std::string>& comments) {
  std::vector<std::string> header{"wavelength_nm"};
  header.insert(header.end(), camera.channels.begin(), camera.channels.end());
  CsvWriter w(header);
  for (const auto& c : comments) w.comment(c);
  const Spectrum& first = camera.sensitivity.at(0);
  for (std::size_t i = 0; i < first.size(); ++i) {
    std::vector<std::string> row{format_number(first.wavelength_nm[i])};
    for (const auto& s : camera.sensitivity) row.push_back(format_number(s.at(first.wavelength_nm[i])));
    w.row(row);
  }
  return w.str();
}

Camera camera_from_spec(const std::string& name_or_path) {
  if (name_or_path == "generic") return generic_camera();
  return read_camera_csv(name_or_path);
}

std::vector<double> camera_signal(const Camera& camera, const Spectrum& radiance, Integration rule) {
  std::vector<double> out;
  for (const Spectrum& q : camera.sensitivity) {
    const auto w = quadrature_weights(q.wavelength_nm, rule);
    double c = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) c += radiance.at(q.wavelength_nm[i]) * q.value[i] * w[i];
    out.push_back(c);  // [PaperIII, Eq 12]: C_k = Σ L(λ) Q_k(λ) Δλ
  }
  return out;
}

std::vector<double> camera_radiance_factor(const Camera& camera, const Spectrum& radiance_factor,
                                           const Spectrum& illuminant, double white_value, Integration rule) {
  std::vector<double> out;
  for (const Spectrum& q : camera.sensitivity) {
    const auto w = quadrature_weights(q.wavelength_nm, rule);
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double l = q.wavelength_nm[i];
      const double gi = q.value[i] * illuminant.at(l) * w[i];
      num += gi * radiance_factor.at_clamped(l);
      den += gi;
    }
    // [PaperVI, Eq 4–5]: β_k = k Σ ḡ I β Δλ, k = 100 / Σ ḡ I Δλ (white_value in place of 100).
    out.push_back(den > 0.0 ? white_value * num / den : 0.0);
  }
  return out;
}

Eigen::MatrixXd camera_weights(const Camera& camera, const Spectrum& illuminant,
                               const std::vector<double>& grid_nm, double white_value, bool normalise,
                               Integration rule) {
  const std::size_t n = grid_nm.size();
  Eigen::MatrixXd W =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(camera.channel_count()), static_cast<Eigen::Index>(n));
  if (n == 0) return W;
  for (std::size_t k = 0; k < camera.channel_count(); ++k) {
    const Spectrum& q = camera.sensitivity[k];
    const auto w = quadrature_weights(q.wavelength_nm, rule);
    double den = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double l = q.wavelength_nm[i];
      const double gi = q.value[i] * illuminant.at(l) * w[i];
      den += gi;
      // Linear interpolation of β between grid nodes, end values beyond the grid.
      std::size_t lo = 0, hi = 0;
      double t = 0.0;
      if (n == 1 || l <= grid_nm.front()) {
        lo = hi = 0;
      } else if (l >= grid_nm.back()) {
        lo = hi = n - 1;
      } else {
        hi = static_cast<std::size_t>(std::upper_bound(grid_nm.begin(), grid_nm.end(), l) - grid_nm.begin());
        lo = hi - 1;
        t = (l - grid_nm[lo]) / (grid_nm[hi] - grid_nm[lo]);
      }
      const auto kk = static_cast<Eigen::Index>(k);
      W(kk, static_cast<Eigen::Index>(lo)) += (1.0 - t) * gi;
      W(kk, static_cast<Eigen::Index>(hi)) += t * gi;
    }
    if (normalise && den > 0.0) W.row(static_cast<Eigen::Index>(k)) *= white_value / den;  // [PaperVI, Eq 5]
  }
  return W;
}

}  // namespace photogonio::colour
