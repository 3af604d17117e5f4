#pragma once
// Environment light: radiance from every direction, held as an equirectangular (lat-long) map
// in the world frame (+Y up) and importance-sampled by a piecewise-constant 2D distribution
// [Pharr2023, §12.5.2]. Map coordinates of a unit direction d:
//   θ = acos(d_y) (0 = straight up), φ = atan2(d_x, −d_z) ∈ (−π, π],
//   u = (φ + π) / 2π (column), v = θ / π (row 0 at the top);
// the centre of the map (u = 0.5) is the −Z direction: behind the object as the camera (on +Z)
// sees it.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace photogonio::render {

class Environment {
 public:
  // `radiance` holds width × height × channels values, row-major, channels interleaved.
  Environment(int width, int height, int channels, std::vector<float> radiance, std::string description);

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  const std::string& description() const { return description_; }

  // Radiance arriving from direction d (pointing away from the receiver), channel c.
  void radiance(const Eigen::Vector3d& d, double* out) const;
  // Draws a direction with density pdf (1/sr, solid angle); false if the map is black.
  bool sample(double u1, double u2, Eigen::Vector3d& d, double& pdf) const;
  double pdf(const Eigen::Vector3d& d) const;
  // true when every pixel holds the same radiance in every channel (a uniform environment): the
  // integrator then draws light directions cosine-weighted about the normal, which is exact
  // importance sampling of L cos θ, instead of over the whole sphere, half of it below the surface.
  bool constant() const { return constant_; }
  // Irradiance E = ∫ L cos θ dω on a surface with unit normal n (channel c), unshadowed,
  // summed over the map's pixels.
  std::vector<double> irradiance(const Eigen::Vector3d& n) const;
  // Multiplies every radiance by `factor`.
  void scale(double factor);

 private:
  void build_distribution();
  std::size_t pixel_of(const Eigen::Vector3d& d) const;

  int width_, height_, channels_;
  std::vector<float> radiance_;
  std::string description_;
  std::vector<double> marginal_cdf_;     // height + 1
  std::vector<double> conditional_cdf_;  // height × (width + 1)
  std::vector<double> row_weight_;       // Σ over the row of the pixel weights
  double total_weight_ = 0.0;
  bool constant_ = false;
};

// The same radiance L in every direction (the furnace test).
Environment uniform_environment(int channels, double radiance);
// A procedural photo studio: a neutral gradient (bright above, darker floor) with three soft
// rectangular light boxes — a key box upper left in front, a fill box to the right and a rim
// box behind and above — whose radiances are documented in docs/render.md.
Environment studio_environment(int channels, int width = 512, int height = 256);
// An HDR map from an OpenEXR (.exr) or Radiance RGBE (.hdr) file in lat-long layout, read
// through OpenCV imgcodecs (BGR turned into RGB). InputError names the file when it cannot
// be read, is not 2:1, has NaN/negative values or is all black.
Environment load_environment(const std::filesystem::path& path, int channels);

}  // namespace photogonio::render
