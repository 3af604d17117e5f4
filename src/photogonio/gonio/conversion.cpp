#include "photogonio/gonio/conversion.h"

#include <cmath>

#include "photogonio/colour/colorimetry.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/units.h"

namespace photogonio::gonio {

namespace {

ChannelReference apply_weights(const ReferenceTable& beta, const Eigen::MatrixXd& w,
                               std::vector<std::string> channels, std::string conversion) {
  ChannelReference out;
  out.channels = std::move(channels);
  out.theta_i_deg = beta.theta_i_deg;
  out.theta_r_deg = beta.theta_r_deg;
  out.value = (beta.value.matrix() * w.transpose()).array();
  out.u_value = (beta.u_value.square().matrix() * w.array().square().matrix().transpose()).array().sqrt();
  out.conversion = std::move(conversion);
  return out;
}

void require_spectral(const ReferenceTable& t, const std::string& what) {
  if (!t.spectral())
    throw InputError(t.source, 0, "wavelength_nm",
                     "the table holds channels, not spectra: it cannot be converted to " + what);
}

}  // namespace

Eigen::MatrixXd camera_conversion_weights(const colour::Camera& camera, const colour::Spectrum& light_spd,
                                          const std::vector<double>& grid_nm) {
  // [PaperVI, Eq 4–5] with white_value = 1: β_k = Σ Q_k I β Δλ / Σ Q_k I Δλ.
  return colour::camera_weights(camera, light_spd, grid_nm, 1.0, true);
}

Eigen::MatrixXd xyz_conversion_weights(const colour::Spectrum& light_spd, colour::Observer observer,
                                       const std::vector<double>& grid_nm) {
  // [CIE015:2018, Eq 7.1–7.2] through the colour module's weights; column i is the XYZ of a
  // unit value at λ_i.
  const colour::TristimulusWeights tw(light_spd, observer, grid_nm);
  Eigen::MatrixXd w(3, static_cast<Eigen::Index>(grid_nm.size()));
  std::vector<double> unit(grid_nm.size(), 0.0);
  for (std::size_t i = 0; i < grid_nm.size(); ++i) {
    unit[i] = 1.0;
    const colour::XYZ xyz = tw(unit.data());
    unit[i] = 0.0;
    const auto col = static_cast<Eigen::Index>(i);
    w(0, col) = xyz.X / 100.0;
    w(1, col) = xyz.Y / 100.0;
    w(2, col) = xyz.Z / 100.0;
  }
  return w;
}

ChannelReference to_camera_channels(const ReferenceTable& table, const colour::Camera& camera,
                                    const colour::Spectrum& light_spd) {
  require_spectral(table, "camera channels");
  const ReferenceTable beta = to_radiance_factor(table);
  return apply_weights(beta, camera_conversion_weights(camera, light_spd, beta.wavelength_nm),
                       camera.channels, "camera '" + camera.name + "' channels by [PaperVI, Eq 5]");
}

ChannelReference to_xyz_channels(const ReferenceTable& table, const colour::Spectrum& light_spd,
                                 colour::Observer observer) {
  require_spectral(table, "CIE XYZ");
  const ReferenceTable beta = to_radiance_factor(table);
  return apply_weights(beta, xyz_conversion_weights(light_spd, observer, beta.wavelength_nm), {"X", "Y", "Z"},
                       "CIE XYZ/100 (" + colour::observer_name(observer) + ")");
}

ChannelReference as_channels(const ReferenceTable& table) {
  const ReferenceTable beta = to_radiance_factor(table);
  ChannelReference out;
  for (std::size_t b = 0; b < beta.band_count(); ++b)
    out.channels.push_back(beta.spectral() ? "nm" + format_number(beta.wavelength_nm[b]) : beta.bands[b]);
  out.theta_i_deg = beta.theta_i_deg;
  out.theta_r_deg = beta.theta_r_deg;
  out.value = beta.value;
  out.u_value = beta.u_value;
  out.conversion = beta.spectral() ? "spectral bands" : "channels as given";
  return out;
}

colour::Spectrum irradiance_from_intensity(const colour::Spectrum& intensity, double cos_theta_i,
                                           double distance_mm) {
  const double d_m = distance_mm * 1e-3;
  // [PaperIII, Eq 6]: E = I cos θ_i / d².
  return colour::scaled(intensity, std::max(0.0, cos_theta_i) / (d_m * d_m));
}

colour::Spectrum intensity_from_tile(const colour::Spectrum& tile_radiance,
                                     const colour::Spectrum& tile_factor, double cos_theta_i,
                                     double distance_mm) {
  if (!(cos_theta_i > 0.0) || !(distance_mm > 0.0))
    throw InputError("reference tile", 0, "geometry", "the tile must face the light (cos θ_i > 0, d > 0)");
  const double d_m = distance_mm * 1e-3;
  colour::Spectrum out = tile_radiance;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double beta = tile_factor.at(out.wavelength_nm[i]);
    if (!(beta > 0.0))
      throw InputError(
          "reference tile", 0, "radiance_factor",
          "the tile's radiance factor is not positive at " + format_number(out.wavelength_nm[i]) + " nm");
    // L = β E / π and E = I cos θ_i / d² [PaperIII, Eq 6] give I = π L d² / (β cos θ_i).
    out.value[i] = kPi * tile_radiance.value[i] * d_m * d_m / (beta * cos_theta_i);
  }
  return out;
}

std::vector<double> camera_coefficient(const colour::Camera& camera, const std::vector<double>& tile_signal,
                                       const colour::Spectrum& tile_radiance) {
  if (tile_signal.size() != camera.channel_count())
    throw InputError("reference tile", 0, "signal", "one camera signal per channel is needed");
  // [PaperIII, Eq 12] without g: Σ L Q_k Δλ; Eq 10–11: g_k = C_k / that.
  const std::vector<double> unit = colour::camera_signal(camera, tile_radiance);
  std::vector<double> g(unit.size());
  for (std::size_t k = 0; k < unit.size(); ++k) {
    if (!(unit[k] > 0.0))
      throw InputError("reference tile", 0, camera.channels[k],
                       "the tile's radiance gives no signal in this channel");
    g[k] = tile_signal[k] / unit[k];
  }
  return g;
}

std::vector<double> predicted_camera_signal(const colour::Camera& camera, const std::vector<double>& g,
                                            const colour::Spectrum& radiance_factor,
                                            const colour::Spectrum& irradiance) {
  // L(λ) = β(λ) E(λ) / π on the irradiance's grid.
  colour::Spectrum radiance = colour::multiply(irradiance, radiance_factor);
  radiance = colour::scaled(radiance, 1.0 / kPi);
  std::vector<double> c = colour::camera_signal(camera, radiance);  // [PaperIII, Eq 12]
  for (std::size_t k = 0; k < c.size(); ++k) c[k] *= g.at(k);
  return c;
}

}  // namespace photogonio::gonio
