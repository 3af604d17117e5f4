#include "photogonio/render/environment.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/imaging/image_io.h"

namespace photogonio::render {

Environment::Environment(int width, int height, int channels, std::vector<float> radiance,
                         std::string description)
    : width_(width),
      height_(height),
      channels_(channels),
      radiance_(std::move(radiance)),
      description_(std::move(description)) {
  if (width_ <= 0 || height_ <= 0 || channels_ <= 0 ||
      radiance_.size() != static_cast<std::size_t>(width_) * height_ * channels_)
    throw std::invalid_argument("Environment: size mismatch");
  build_distribution();
}

void Environment::build_distribution() {
  constant_ = !radiance_.empty() && std::all_of(radiance_.begin(), radiance_.end(),
                                                [&](float v) { return v == radiance_.front(); });
  // Pixel weight: mean radiance over channels × sin θ (the solid angle of a lat-long pixel).
  conditional_cdf_.assign(static_cast<std::size_t>(height_) * (width_ + 1), 0.0);
  marginal_cdf_.assign(height_ + 1, 0.0);
  row_weight_.assign(height_, 0.0);
  for (int y = 0; y < height_; ++y) {
    const double sin_theta = std::sin(kPi * (y + 0.5) / height_);
    double* cdf = &conditional_cdf_[static_cast<std::size_t>(y) * (width_ + 1)];
    for (int x = 0; x < width_; ++x) {
      double mean = 0.0;
      for (int c = 0; c < channels_; ++c)
        mean += radiance_[(static_cast<std::size_t>(y) * width_ + x) * channels_ + c];
      cdf[x + 1] = cdf[x] + std::max(0.0, mean / channels_) * sin_theta;
    }
    row_weight_[y] = cdf[width_];
    marginal_cdf_[y + 1] = marginal_cdf_[y] + row_weight_[y];
  }
  total_weight_ = marginal_cdf_[height_];
}

std::size_t Environment::pixel_of(const Eigen::Vector3d& d) const {
  const double theta = std::acos(std::clamp(d.y(), -1.0, 1.0));
  const double phi = std::atan2(d.x(), -d.z());
  int x = static_cast<int>((phi + kPi) / (2.0 * kPi) * width_);
  int y = static_cast<int>(theta / kPi * height_);
  x = std::clamp(x, 0, width_ - 1);
  y = std::clamp(y, 0, height_ - 1);
  return static_cast<std::size_t>(y) * width_ + x;
}

void Environment::radiance(const Eigen::Vector3d& d, double* out) const {
  const std::size_t p = constant_ ? 0 : pixel_of(d);
  for (int c = 0; c < channels_; ++c) out[c] = radiance_[p * channels_ + c];
}

namespace {
// Index k with cdf[k] <= u·cdf.back() < cdf[k+1] (skipping zero-width bins), and the offset in it.
int sample_cdf(const double* cdf, int n, double u, double& offset) {
  const double target = u * cdf[n];
  const double* it = std::upper_bound(cdf, cdf + n + 1, target);
  int k = static_cast<int>(it - cdf) - 1;
  k = std::clamp(k, 0, n - 1);
  while (k < n - 1 && cdf[k + 1] - cdf[k] <= 0.0) ++k;
  const double width = cdf[k + 1] - cdf[k];
  offset = width > 0.0 ? std::clamp((target - cdf[k]) / width, 0.0, 1.0) : 0.5;
  return k;
}
}  // namespace

bool Environment::sample(double u1, double u2, Eigen::Vector3d& d, double& pdf_out) const {
  if (!(total_weight_ > 0.0)) return false;
  double dy = 0.0, dx = 0.0;
  const int y = sample_cdf(marginal_cdf_.data(), height_, u1, dy);
  const int x = sample_cdf(&conditional_cdf_[static_cast<std::size_t>(y) * (width_ + 1)], width_, u2, dx);
  const double theta = kPi * (y + dy) / height_;
  const double phi = 2.0 * kPi * (x + dx) / width_ - kPi;
  const double s = std::sin(theta);
  d = Eigen::Vector3d(s * std::sin(phi), std::cos(theta), -s * std::cos(phi));
  if (s <= 0.0) return false;
  pdf_out = pdf(d);
  return pdf_out > 0.0;
}

double Environment::pdf(const Eigen::Vector3d& d) const {
  if (!(total_weight_ > 0.0)) return 0.0;
  const std::size_t p = pixel_of(d);
  const int y = static_cast<int>(p / width_), x = static_cast<int>(p % width_);
  const double* cdf = &conditional_cdf_[static_cast<std::size_t>(y) * (width_ + 1)];
  const double p_pixel = (cdf[x + 1] - cdf[x]) / total_weight_;
  // Density in (u, v) is p_pixel · W · H; dω = 2π² sin θ du dv ([Pharr2023, Eq 12.8] for lat-long
  // maps).
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - d.y() * d.y()));
  if (sin_theta <= 0.0) return 0.0;
  return p_pixel * width_ * height_ / (2.0 * kPi * kPi * sin_theta);
}

std::vector<double> Environment::irradiance(const Eigen::Vector3d& n) const {
  // Midpoint rule over each pixel with k × k sub-samples, so that small maps (the 8 × 4 uniform
  // one) are integrated accurately across the horizon of n.
  const int k = std::max(1, (256 + width_ - 1) / width_);
  std::vector<double> e(channels_, 0.0);
  const double d_theta = kPi / (height_ * k), d_phi = 2.0 * kPi / (width_ * k);
  for (int y = 0; y < height_ * k; ++y) {
    const double theta = (y + 0.5) * d_theta;
    const double s = std::sin(theta);
    for (int x = 0; x < width_ * k; ++x) {
      const double phi = (x + 0.5) * d_phi - kPi;
      const Eigen::Vector3d d(s * std::sin(phi), std::cos(theta), -s * std::cos(phi));
      const double cosine = d.dot(n);
      if (cosine <= 0.0) continue;
      const double w = cosine * s * d_theta * d_phi;
      const std::size_t pixel = static_cast<std::size_t>(y / k) * width_ + static_cast<std::size_t>(x / k);
      for (int c = 0; c < channels_; ++c) e[c] += w * radiance_[pixel * channels_ + c];
    }
  }
  return e;
}

void Environment::scale(double factor) {
  for (auto& v : radiance_) v = static_cast<float>(v * factor);
  build_distribution();
}

Environment uniform_environment(int channels, double radiance) {
  const int w = 8, h = 4;
  return Environment(
      w, h, channels,
      std::vector<float>(static_cast<std::size_t>(w) * h * channels, static_cast<float>(radiance)),
      "uniform radiance " + std::to_string(radiance));
}

namespace {

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// A soft rectangular box light centred on `axis`, half-extents tan(half_width), tan(half_height)
// in its tangent plane, with a soft edge of `edge` (same units) and radiance `level`.
struct SoftBox {
  Eigen::Vector3d axis;
  double half_width, half_height, edge, level;
  double weight(const Eigen::Vector3d& d) const {
    const double c = d.dot(axis);
    if (c <= 0.0) return 0.0;
    Eigen::Vector3d right = Eigen::Vector3d::UnitY().cross(axis);
    if (right.norm() < 1e-9) right = Eigen::Vector3d::UnitX();
    right.normalize();
    const Eigen::Vector3d up = axis.cross(right);
    const double a = std::abs(d.dot(right) / c), b = std::abs(d.dot(up) / c);
    return level * (1.0 - smoothstep(half_width - edge, half_width + edge, a)) *
           (1.0 - smoothstep(half_height - edge, half_height + edge, b));
  }
};

}  // namespace

Environment studio_environment(int channels, int width, int height) {
  const SoftBox boxes[] = {
      {Eigen::Vector3d(-0.55, 0.55, 0.63).normalized(), 0.32, 0.22, 0.04, 6.0},  // key
      {Eigen::Vector3d(0.85, 0.2, 0.48).normalized(), 0.18, 0.34, 0.05, 2.0},    // fill
      {Eigen::Vector3d(0.1, 0.75, -0.65).normalized(), 0.4, 0.08, 0.03, 4.0},    // rim strip
  };
  std::vector<float> map(static_cast<std::size_t>(width) * height * channels);
  for (int y = 0; y < height; ++y) {
    const double theta = kPi * (y + 0.5) / height;
    for (int x = 0; x < width; ++x) {
      const double phi = 2.0 * kPi * (x + 0.5) / width - kPi;
      const Eigen::Vector3d d(std::sin(theta) * std::sin(phi), std::cos(theta),
                              -std::sin(theta) * std::cos(phi));
      // Gradient: 0.5 at the zenith down to 0.2 at the horizon; a 0.05 floor below.
      double value = d.y() >= 0.0 ? 0.2 + 0.3 * d.y() : 0.05 + 0.15 * std::max(0.0, 1.0 + 4.0 * d.y());
      for (const auto& box : boxes) value += box.weight(d);
      for (int c = 0; c < channels; ++c)
        map[(static_cast<std::size_t>(y) * width + x) * channels + c] = static_cast<float>(value);
    }
  }
  return Environment(width, height, channels, std::move(map), "studio (procedural: gradient + 3 soft boxes)");
}

Environment load_environment(const std::filesystem::path& path, int channels) {
  const std::string p = path.string();
  if (!std::filesystem::exists(path)) throw InputError(p, 0, "", "environment map not found");
  imaging::Image img;
  try {
    img = imaging::read_image(path);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (an environment map: OpenEXR .exr or Radiance .hdr expected)");
  }
  if (img.width != 2 * img.height)
    throw InputError(p, 0, "",
                     "an equirectangular map must be twice as wide as high, got " +
                         std::to_string(img.width) + "x" + std::to_string(img.height));
  const int src_c = img.channels;
  if (src_c != 1 && src_c != 3 && src_c != 4) throw InputError(p, 0, "", "1, 3 or 4 channels expected");
  std::vector<float> map(static_cast<std::size_t>(img.width) * img.height * channels);
  double total = 0.0;
  for (int y = 0; y < img.height; ++y) {
    const float* row = img.row(y);
    for (int x = 0; x < img.width; ++x) {
      float rgb[3];
      for (int k = 0; k < 3; ++k) rgb[k] = src_c == 1 ? row[x] : row[x * src_c + k];
      for (float v : rgb)
        if (!std::isfinite(v) || v < 0.0f)
          throw InputError(
              p, 0, "",
              "pixel (" + std::to_string(x) + "," + std::to_string(y) + ") is negative or not finite");
      float* out = &map[(static_cast<std::size_t>(y) * img.width + x) * channels];
      if (channels == 3) {
        for (int k = 0; k < 3; ++k) out[k] = rgb[k];
      } else {
        // Not three channels: every channel sees the map's mean of R, G, B.
        const float grey = (rgb[0] + rgb[1] + rgb[2]) / 3.0f;
        for (int k = 0; k < channels; ++k) out[k] = grey;
      }
      total += rgb[0] + rgb[1] + rgb[2];
    }
  }
  if (!(total > 0.0)) throw InputError(p, 0, "", "the environment map is black");
  return Environment(img.width, img.height, channels, std::move(map), "map " + path.filename().string());
}

}  // namespace photogonio::render
