#include "photogonio/colour/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <Eigen/Cholesky>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"

namespace photogonio::colour {

MonochromatorData read_monochromator_csv(const std::filesystem::path& responses_csv,
                                         const std::filesystem::path& bands_csv) {
  const CsvTable resp = read_csv(responses_csv);
  const CsvTable bands = read_csv(bands_csv);
  MonochromatorData data;
  const std::size_t band_col = resp.column_index("band");
  std::vector<std::size_t> channel_cols;
  for (std::size_t i = 0; i < resp.header.size(); ++i)
    if (i != band_col) {
      data.channels.push_back(resp.header[i]);
      channel_cols.push_back(i);
    }
  if (data.channels.empty()) throw InputError(resp.source, 0, "", "no channel columns after 'band'");
  if (resp.row_count() < 3) throw InputError(resp.source, 0, "", "need at least three bands");
  std::map<std::string, std::size_t> index;
  for (std::size_t r = 0; r < resp.row_count(); ++r) {
    MonochromatorBand band;
    band.id = resp.text(r, band_col);
    if (index.count(band.id))
      throw InputError(resp.source, resp.row_line[r], "band", "band '" + band.id + "' repeats");
    for (std::size_t k = 0; k < channel_cols.size(); ++k)
      band.response.push_back(resp.number(r, channel_cols[k]));
    index[band.id] = data.bands.size();
    data.bands.push_back(std::move(band));
  }
  const std::size_t b_col = bands.column_index("band");
  const std::size_t wl_col = bands.column_index("wavelength_nm");
  const std::size_t l_col = bands.column_index("radiance");
  for (std::size_t r = 0; r < bands.row_count(); ++r) {
    const std::string& id = bands.text(r, b_col);
    const auto it = index.find(id);
    if (it == index.end())
      throw InputError(bands.source, bands.row_line[r], "band",
                       "band '" + id + "' has no row in " + resp.source);
    const double wl = bands.number(r, wl_col);
    const double l = bands.number(r, l_col);
    if (l < 0.0)
      throw InputError(bands.source, bands.row_line[r], "radiance", "radiance must not be negative");
    Spectrum& s = data.bands[it->second].radiance;
    if (!s.empty() && !(wl > s.wavelength_nm.back()))
      throw InputError(bands.source, bands.row_line[r], "wavelength_nm",
                       "wavelengths of band '" + id + "' must increase strictly");
    s.wavelength_nm.push_back(wl);
    s.value.push_back(l);
  }
  for (const auto& band : data.bands) {
    if (band.radiance.size() < 3)
      throw InputError(bands.source, 0, "band",
                       "band '" + band.id + "' has fewer than three radiance samples");
    if (peak_value(band.radiance) <= 0.0)
      throw InputError(bands.source, 0, "radiance", "band '" + band.id + "' has no positive radiance");
  }
  return data;
}

BandShape band_shape(const Spectrum& s) {
  BandShape b;
  if (s.empty()) return b;
  const auto it = std::max_element(s.value.begin(), s.value.end());
  const std::size_t ip = static_cast<std::size_t>(it - s.value.begin());
  const double half = 0.5 * *it;
  b.peak_nm = s.wavelength_nm[ip];
  b.integral = integrate(s);
  // Half-maximum crossings, interpolated linearly between the samples that bracket them.
  double left = s.wavelength_nm.front(), right = s.wavelength_nm.back();
  for (std::size_t i = ip; i > 0; --i)
    if (s.value[i - 1] < half) {
      const double t = (half - s.value[i - 1]) / (s.value[i] - s.value[i - 1]);
      left = s.wavelength_nm[i - 1] + t * (s.wavelength_nm[i] - s.wavelength_nm[i - 1]);
      break;
    }
  for (std::size_t i = ip; i + 1 < s.size(); ++i)
    if (s.value[i + 1] < half) {
      const double t = (s.value[i] - half) / (s.value[i] - s.value[i + 1]);
      right = s.wavelength_nm[i] + t * (s.wavelength_nm[i + 1] - s.wavelength_nm[i]);
      break;
    }
  b.fwhm_nm = right - left;
  return b;
}

Camera sensitivity_peak_estimate(const MonochromatorData& data) {
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < data.bands.size(); ++i)
    order.emplace_back(band_shape(data.bands[i].radiance).peak_nm, i);
  std::sort(order.begin(), order.end());
  Camera c;
  c.name = "peak estimate [PaperII, Eq 4]";
  c.channels = data.channels;
  c.sensitivity.resize(data.channels.size());
  for (const auto& [peak, i] : order) {
    if (!c.sensitivity[0].empty() && !(peak > c.sensitivity[0].wavelength_nm.back()))
      throw InputError("band '" + data.bands[i].id + "' peaks at the same wavelength as another band");
    const double sum = integrate(data.bands[i].radiance);  // Σ L Δλ
    for (std::size_t k = 0; k < data.channels.size(); ++k) {
      c.sensitivity[k].wavelength_nm.push_back(peak);
      c.sensitivity[k].value.push_back(std::max(0.0, data.bands[i].response[k]) / sum);  // [PaperII, Eq 4]
    }
  }
  return c;
}

namespace {

// Second-difference operator D₂ ((m−2) × m).
Eigen::MatrixXd second_difference(Eigen::Index m) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(m - 2, 0), m);
  for (Eigen::Index i = 0; i + 2 < m; ++i) {
    d(i, i) = 1.0;
    d(i, i + 1) = -2.0;
    d(i, i + 2) = 1.0;
  }
  return d;
}

// Generalised cross-validation of the unconstrained Tikhonov problem [Golub1979]:
// GCV(α) = n‖A q_α − c‖² / (n − tr H_α)², H_α = A (AᵀA + α² DᵀD)⁻¹ Aᵀ.
double gcv(const Eigen::MatrixXd& A, const Eigen::MatrixXd& DtD, const Eigen::VectorXd& c, double alpha) {
  const Eigen::MatrixXd normal = A.transpose() * A + alpha * alpha * DtD;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
  const Eigen::MatrixXd X = ldlt.solve(A.transpose());  // m × n
  const Eigen::MatrixXd H = A * X;
  const Eigen::VectorXd r = H * c - c;
  const double n = static_cast<double>(A.rows());
  const double denom = n - H.trace();
  return n * r.squaredNorm() / (denom * denom);
}

}  // namespace

NnlsSensitivityResult sensitivity_nnls_estimate(const MonochromatorData& data,
                                                const NnlsSensitivityOptions& opt) {
  if (data.bands.size() < 3) throw InputError("sensitivity estimate: need at least three bands");
  if (!(opt.grid_step_nm > 0.0)) throw InputError("sensitivity estimate: the grid step must be positive");
  double min_peak = 1e300, max_peak = -1e300, lo = 1e300, hi = -1e300;
  for (const auto& b : data.bands) {
    const double p = band_shape(b.radiance).peak_nm;
    min_peak = std::min(min_peak, p);
    max_peak = std::max(max_peak, p);
    lo = std::min(lo, b.radiance.wavelength_nm.front());
    hi = std::max(hi, b.radiance.wavelength_nm.back());
  }
  const double first = std::max(lo, min_peak - opt.margin_nm);
  const double last = std::min(hi, max_peak + opt.margin_nm);
  const std::vector<double> grid = regular_grid(first, last, opt.grid_step_nm);
  const auto w = quadrature_weights(grid, Integration::rectangle_sum);
  const auto nb = static_cast<Eigen::Index>(data.bands.size());
  const auto m = static_cast<Eigen::Index>(grid.size());
  if (m < 3) throw InputError("sensitivity estimate: the bands span less than three grid steps");
  // C_b = Σ_j L_b(λ_j) w_j Q(λ_j): the discretised [PaperIII, Eq 12] for each band.
  Eigen::MatrixXd A(nb, m);
  for (Eigen::Index b = 0; b < nb; ++b)
    for (Eigen::Index j = 0; j < m; ++j)
      A(b, j) = data.bands[static_cast<std::size_t>(b)].radiance.at(grid[static_cast<std::size_t>(j)]) *
                w[static_cast<std::size_t>(j)];
  const Eigen::MatrixXd D = second_difference(m);
  const Eigen::MatrixXd DtD = D.transpose() * D;
  const double scale = A.norm() / std::sqrt(static_cast<double>(nb));

  NnlsSensitivityResult result;
  result.camera.name = "NNLS estimate";
  result.camera.channels = data.channels;
  for (std::size_t k = 0; k < data.channels.size(); ++k) {
    Eigen::VectorXd c(nb);
    for (Eigen::Index b = 0; b < nb; ++b) c(b) = data.bands[static_cast<std::size_t>(b)].response[k];
    double rel = opt.relative_smoothing;
    if (!(rel > 0.0)) {
      double best = std::numeric_limits<double>::infinity();
      for (double e = -4.0; e <= 1.0 + 1e-9; e += 0.25) {
        const double r = std::pow(10.0, e);
        const double g = gcv(A, DtD, c, r * scale);
        if (g < best) {
          best = g;
          rel = r;
        }
      }
    }
    const double alpha = rel * scale;
    // min ‖A q − c‖² + α² ‖D₂ q‖², q ≥ 0, as one stacked NNLS problem.
    Eigen::MatrixXd S(nb + D.rows(), m);
    S << A, alpha * D;
    Eigen::VectorXd t = Eigen::VectorXd::Zero(nb + D.rows());
    t.head(nb) = c;
    const Eigen::VectorXd q = nnls(S, t);
    Spectrum s;
    s.wavelength_nm = grid;
    s.value.assign(q.data(), q.data() + q.size());
    result.camera.sensitivity.push_back(std::move(s));
    result.relative_smoothing.push_back(rel);
    result.residual_rms.push_back(std::sqrt((A * q - c).squaredNorm() / static_cast<double>(nb)));
  }
  return result;
}

MonochromatorData synthetic_monochromator(const Camera& camera, const std::vector<double>& peaks_nm,
                                          double fwhm_nm, double peak_radiance, double noise_relative,
                                          unsigned long long seed) {
  MonochromatorData d;
  d.channels = camera.channels;
  const double sigma = fwhm_nm / (2.0 * std::sqrt(2.0 * std::log(2.0)));
  std::vector<std::vector<double>> clean;
  for (std::size_t i = 0; i < peaks_nm.size(); ++i) {
    MonochromatorBand b;
    b.id = "b" + std::to_string(i + 1);
    const double p = peaks_nm[i];
    for (double l = std::round(p - 3.0 * fwhm_nm); l <= p + 3.0 * fwhm_nm + 1e-9; l += 1.0) {
      b.radiance.wavelength_nm.push_back(l);
      b.radiance.value.push_back(peak_radiance * std::exp(-0.5 * std::pow((l - p) / sigma, 2)));
    }
    for (const Spectrum& q : camera.sensitivity)
      b.response.push_back(integrate_product(b.radiance, q));  // [PaperIII, Eq 12] on the band's 1 nm grid
    d.bands.push_back(std::move(b));
  }
  double max_response = 0.0;
  for (const auto& b : d.bands)
    for (double v : b.response) max_response = std::max(max_response, v);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_relative * max_response);
  if (noise_relative > 0.0)
    for (auto& b : d.bands)
      for (double& v : b.response) v += noise(rng);
  return d;
}

double sensitivity_rms_error(const Spectrum& estimate, const Spectrum& truth) {
  if (estimate.empty() || truth.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double l = truth.wavelength_nm[i];
    if (l < estimate.wavelength_nm.front() || l > estimate.wavelength_nm.back()) continue;
    const double d = estimate.at(l) - truth.value[i];
    sum += d * d;
    ++n;
  }
  const double peak = peak_value(truth);
  if (n == 0 || peak <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(sum / static_cast<double>(n)) / peak;
}

}  // namespace photogonio::colour
