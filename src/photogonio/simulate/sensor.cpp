#include "photogonio/simulate/sensor.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "photogonio/core/error.h"

namespace photogonio::simulate {

SensorModel SensorModel::from_name(const std::string& name) {
  SensorModel s;
  if (name == "default") return s;
  if (name == "none") {
    // An ideal sensor: no shot, dark or read noise, and a 16-bit ADC so that the rounding left
    // stays below 0.4 % in the darkest usable channel (docs/simulate.md; 14 bits: 1.2 %).
    s.noise = false;
    s.bits = 16;
    s.black_level_dn = 2048.0;
    return s;
  }
  throw InputError("--noise", 0, "", "must be 'default' or 'none', not '" + name + "'");
}

double SensorModel::sample_dn(double signal_e, double exposure_s, std::mt19937_64& rng) const {
  double electrons = std::max(0.0, signal_e) + dark_current_e_per_s * exposure_s;
  double read = 0.0;
  if (noise) {
    // Poisson photon and dark-current shot noise; the normal approximation above 1000 e⁻
    // (relative error of the variance < 1e-3) keeps large signals fast.
    if (electrons < 1000.0) {
      std::poisson_distribution<long long> p(electrons);
      electrons = static_cast<double>(p(rng));
    } else {
      std::normal_distribution<double> g(electrons, std::sqrt(electrons));
      electrons = std::max(0.0, g(rng));
    }
    std::normal_distribution<double> r(0.0, read_noise_dn);
    read = r(rng);
  }
  electrons = std::min(electrons, full_well_e);
  const double dn = std::round(electrons / gain_e_per_dn() + black_level_dn + read);
  return std::clamp(dn, 0.0, white_level_dn());
}

double SensorModel::effective_read_noise_dn(int dark_frames) const {
  const double q = 1.0 / 12.0;
  const double per_frame = (noise ? read_noise_dn * read_noise_dn : 0.0) + q;
  const double darks = dark_frames > 0 ? per_frame / dark_frames : 0.0;
  return std::sqrt(per_frame + darks);
}

}  // namespace photogonio::simulate
