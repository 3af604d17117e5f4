#pragma once
// Spectra on any wavelength grid [Sole2019, §3.1]: values sampled at increasing wavelengths.
#include <string>
#include <vector>

namespace photogonio::colour {

struct Spectrum {
  std::vector<double> wavelength_nm;  // strictly increasing
  std::vector<double> value;          // same length

  std::size_t size() const { return wavelength_nm.size(); }
  bool empty() const { return wavelength_nm.empty(); }
  // Linear interpolation at one wavelength; 0 outside the sampled range.
  double at(double wavelength_nm) const;
  // Linear interpolation, held at the end values outside the sampled range; 0 when empty.
  double at_clamped(double wavelength_nm) const;
};

// Throws InputError (naming `source`) unless the grid is strictly increasing, finite and sized.
void validate(const Spectrum& s, const std::string& source);

// Linear resampling onto a grid; 0 outside the spectrum's range.
Spectrum resample(const Spectrum& s, const std::vector<double>& grid_nm);

// A regular grid first, first+step, ..., last (inclusive).
std::vector<double> regular_grid(double first_nm, double last_nm, double step_nm);

// Integration conventions: Σ f·Δλ with Δλ the local step [Sole2019], or trapezoidal.
enum class Integration { rectangle_sum, trapezoid };
double integrate(const Spectrum& s, Integration rule = Integration::rectangle_sum);
// ∫ a(λ) b(λ) dλ on the overlap of the two, on a's grid.
double integrate_product(const Spectrum& a, const Spectrum& b, Integration rule = Integration::rectangle_sum);

// Two spectra on one common grid: the overlap of their ranges, sampled at the union of their
// wavelengths inside that overlap (no information of either is lost to interpolation).
struct AlignedSpectra {
  Spectrum a;
  Spectrum b;
};
AlignedSpectra align(const Spectrum& a, const Spectrum& b);

// The per-wavelength quadrature weights w_i of a grid, so that Σ w_i f(λ_i) is the rule's
// integral. rectangle_sum: w_i = the local step Δλ_i ((λ_{i+1} − λ_{i−1})/2 inside, the adjacent
// step at either end), so on a regular grid every w_i = Δλ ([Sole2019]'s Σ f·Δλ, the sum of
// [CIE015:2018]). trapezoid: the trapezoidal weights (half a step at both ends). A single sample
// has weight 0.
std::vector<double> quadrature_weights(const std::vector<double>& grid_nm, Integration rule);

// Pointwise product a(λ)·b(λ) on a's grid (b linearly interpolated, 0 outside b's range).
Spectrum multiply(const Spectrum& a, const Spectrum& b);
// Every value times `factor`.
Spectrum scaled(const Spectrum& s, double factor);
// Peak value (max) and its wavelength.
double peak_value(const Spectrum& s);
double peak_wavelength_nm(const Spectrum& s);

}  // namespace photogonio::colour
