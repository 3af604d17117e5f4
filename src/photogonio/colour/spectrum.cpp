#include "photogonio/colour/spectrum.h"

#include <algorithm>
#include <cmath>

#include "photogonio/core/error.h"

namespace photogonio::colour {

double Spectrum::at(double wl) const {
  const std::size_t n = wavelength_nm.size();
  if (n == 0 || wl < wavelength_nm.front() || wl > wavelength_nm.back()) return 0.0;
  if (n == 1) return value[0];
  const auto it = std::upper_bound(wavelength_nm.begin(), wavelength_nm.end(), wl);
  if (it == wavelength_nm.end()) return value.back();
  const std::size_t hi = static_cast<std::size_t>(it - wavelength_nm.begin());
  const std::size_t lo = hi - 1;
  const double t = (wl - wavelength_nm[lo]) / (wavelength_nm[hi] - wavelength_nm[lo]);
  return value[lo] + t * (value[hi] - value[lo]);
}

double Spectrum::at_clamped(double wl) const {
  if (empty()) return 0.0;
  if (wl <= wavelength_nm.front()) return value.front();
  if (wl >= wavelength_nm.back()) return value.back();
  return at(wl);
}

void validate(const Spectrum& s, const std::string& source) {
  if (s.wavelength_nm.size() != s.value.size())
    throw InputError(source, 0, "",
                     "spectrum has " + std::to_string(s.wavelength_nm.size()) + " wavelengths but " +
                         std::to_string(s.value.size()) + " values");
  if (s.empty()) throw InputError(source, 0, "", "spectrum has no samples");
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s.wavelength_nm[i]) || s.wavelength_nm[i] <= 0.0)
      throw InputError(source, 0, "wavelength_nm",
                       "wavelength " + std::to_string(i + 1) + " is not a positive number");
    if (!std::isfinite(s.value[i]))
      throw InputError(source, 0, "", "value at " + std::to_string(s.wavelength_nm[i]) + " nm is not finite");
    if (i > 0 && !(s.wavelength_nm[i] > s.wavelength_nm[i - 1]))
      throw InputError(source, 0, "wavelength_nm",
                       "wavelengths must increase strictly (" + std::to_string(s.wavelength_nm[i - 1]) +
                           " then " + std::to_string(s.wavelength_nm[i]) + " nm)");
  }
}

Spectrum resample(const Spectrum& s, const std::vector<double>& grid_nm) {
  Spectrum out;
  out.wavelength_nm = grid_nm;
  out.value.reserve(grid_nm.size());
  for (double wl : grid_nm) out.value.push_back(s.at(wl));
  return out;
}

std::vector<double> regular_grid(double first_nm, double last_nm, double step_nm) {
  std::vector<double> grid;
  if (!(step_nm > 0.0) || last_nm < first_nm) return grid;
  const auto n = static_cast<std::size_t>(std::floor((last_nm - first_nm) / step_nm + 1e-9)) + 1;
  grid.reserve(n);
  for (std::size_t i = 0; i < n; ++i) grid.push_back(first_nm + static_cast<double>(i) * step_nm);
  return grid;
}

std::vector<double> quadrature_weights(const std::vector<double>& grid_nm, Integration rule) {
  const std::size_t n = grid_nm.size();
  std::vector<double> w(n, 0.0);
  if (n < 2) return w;
  if (rule == Integration::trapezoid) {
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double h = grid_nm[i + 1] - grid_nm[i];
      w[i] += 0.5 * h;
      w[i + 1] += 0.5 * h;
    }
  } else {
    // Σ f·Δλ with the local step ([Sole2019, §3.1]; [CIE015:2018, §7.1] sums at the table
    // interval).
    w[0] = grid_nm[1] - grid_nm[0];
    w[n - 1] = grid_nm[n - 1] - grid_nm[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i) w[i] = 0.5 * (grid_nm[i + 1] - grid_nm[i - 1]);
  }
  return w;
}

double integrate(const Spectrum& s, Integration rule) {
  const auto w = quadrature_weights(s.wavelength_nm, rule);
  double sum = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) sum += w[i] * s.value[i];
  return sum;
}

double integrate_product(const Spectrum& a, const Spectrum& b, Integration rule) {
  if (a.empty() || b.empty()) return 0.0;
  const double lo = std::max(a.wavelength_nm.front(), b.wavelength_nm.front());
  const double hi = std::min(a.wavelength_nm.back(), b.wavelength_nm.back());
  Spectrum prod;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double wl = a.wavelength_nm[i];
    if (wl < lo || wl > hi) continue;
    prod.wavelength_nm.push_back(wl);
    prod.value.push_back(a.value[i] * b.at(wl));
  }
  return integrate(prod, rule);
}

AlignedSpectra align(const Spectrum& a, const Spectrum& b) {
  AlignedSpectra out;
  if (a.empty() || b.empty()) return out;
  const double lo = std::max(a.wavelength_nm.front(), b.wavelength_nm.front());
  const double hi = std::min(a.wavelength_nm.back(), b.wavelength_nm.back());
  if (lo > hi) return out;
  std::vector<double> grid;
  for (double wl : a.wavelength_nm)
    if (wl >= lo && wl <= hi) grid.push_back(wl);
  for (double wl : b.wavelength_nm)
    if (wl >= lo && wl <= hi) grid.push_back(wl);
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end(), [](double x, double y) { return std::abs(x - y) < 1e-9; }),
             grid.end());
  out.a = resample(a, grid);
  out.b = resample(b, grid);
  return out;
}

Spectrum multiply(const Spectrum& a, const Spectrum& b) {
  Spectrum out = a;
  for (std::size_t i = 0; i < out.size(); ++i) out.value[i] *= b.at(out.wavelength_nm[i]);
  return out;
}

Spectrum scaled(const Spectrum& s, double factor) {
  Spectrum out = s;
  for (double& v : out.value) v *= factor;
  return out;
}

double peak_value(const Spectrum& s) {
  if (s.empty()) return 0.0;
  return *std::max_element(s.value.begin(), s.value.end());
}

double peak_wavelength_nm(const Spectrum& s) {
  if (s.empty()) return 0.0;
  const auto it = std::max_element(s.value.begin(), s.value.end());
  return s.wavelength_nm[static_cast<std::size_t>(it - s.value.begin())];
}

}  // namespace photogonio::colour
