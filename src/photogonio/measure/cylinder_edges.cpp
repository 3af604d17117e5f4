#include "photogonio/measure/cylinder_edges.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "photogonio/core/statistics.h"

namespace photogonio::measure {
namespace {

// The profile's peak: the largest mean of 5 neighbouring finite columns (robust to one hot
// column).
double profile_peak(const std::vector<double>& v) {
  double best = 0.0;
  for (std::size_t i = 2; i + 2 < v.size(); ++i) {
    double s = 0.0;
    bool ok = true;
    for (std::size_t k = i - 2; k <= i + 2; ++k) {
      ok = ok && std::isfinite(v[k]);
      s += v[k];
    }
    if (ok) best = std::max(best, s / 5.0);
  }
  return best;
}

}  // namespace

std::optional<double> measure_silhouette(const std::vector<double>& profile_in, geometry::EdgeSide side) {
  // Work on the profile seen from the outside: index 0 is the image border of `side`.
  std::vector<double> v = profile_in;
  if (side == geometry::EdgeSide::kRight) std::reverse(v.begin(), v.end());
  const int n = static_cast<int>(v.size());
  const double peak = profile_peak(v);
  if (!(peak > 0.0) || n < 40) return std::nullopt;
  // The first column clearly above the background, with the next three too.
  int k = -1;
  for (int i = 0; i + 3 < n; ++i) {
    bool up = true;
    for (int j = i; j <= i + 3; ++j) up = up && std::isfinite(v[j]) && v[j] > 0.05 * peak;
    if (up) {
      k = i;
      break;
    }
  }
  if (k < 8 || k + 12 >= n) return std::nullopt;  // no dark background outside the cylinder
  std::vector<double> outside;
  for (int i = std::max(0, k - 24); i <= k - 4; ++i) {
    if (!std::isfinite(v[i])) return std::nullopt;
    outside.push_back(v[i]);
  }
  const double background = upper_median(outside);
  // The inside level, a line through the columns beyond the step, extrapolated to it.
  const int fit_begin = k + 3, fit_end = k + 10;  // inclusive
  Eigen::MatrixXd a(fit_end - fit_begin + 1, 2);
  Eigen::VectorXd b(fit_end - fit_begin + 1);
  for (int i = fit_begin; i <= fit_end; ++i) {
    if (!std::isfinite(v[i])) return std::nullopt;
    a(i - fit_begin, 0) = 1.0;
    a(i - fit_begin, 1) = i - k;
    b(i - fit_begin) = v[i] - background;
  }
  const Eigen::Vector2d line = a.colPivHouseholderQr().solve(b);
  const auto inside = [&](int i) { return line(0) + line(1) * (i - k); };
  if (!(inside(k) > 0.04 * peak) || !(background < 0.25 * inside(k))) return std::nullopt;
  // The step's pixels k−3 … k+2 (k+2 fully inside, k−3 fully outside): the covered length
  // lies at their inner end.
  double covered = 0.0;
  for (int i = k - 3; i <= k + 2; ++i) {
    if (!std::isfinite(v[i])) return std::nullopt;
    covered += std::clamp((v[i] - background) / inside(i), 0.0, 1.0);
  }
  const double edge = (k + 2 + 0.5) - covered;  // in outside-first columns
  return side == geometry::EdgeSide::kLeft ? edge : (n - 1) - edge;
}

std::optional<double> measure_terminator(const std::vector<double>& profile_in, bool lit_on_left,
                                         double near_column_px) {
  // Work with the lit part on the left: the ramp falls towards larger indices.
  std::vector<double> v = profile_in;
  const int n = static_cast<int>(v.size());
  double near = near_column_px;
  if (!lit_on_left) {
    std::reverse(v.begin(), v.end());
    near = (n - 1) - near;
  }
  const double peak = profile_peak(v);
  if (!(peak > 0.0) || n < 40) return std::nullopt;
  // Dark columns (below 1 % of the peak) whose left neighbour is bright: where ramps end; take
  // the one nearest the prediction.
  int z = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 1; i < n; ++i) {
    if (!(std::isfinite(v[i]) && std::isfinite(v[i - 1]))) continue;
    if (v[i] < 0.01 * peak && v[i - 1] >= 0.01 * peak && std::abs(i - near) < best) {
      best = std::abs(i - near);
      z = i;
    }
  }
  if (z < 0) return std::nullopt;
  // Beyond it the cylinder stays dark for a while (a shadow, not a step to the background: the
  // ramp must be gradual, checked below).
  for (int i = z; i < std::min(n, z + 5); ++i)
    if (!std::isfinite(v[i]) || v[i] > 0.05 * peak) return std::nullopt;
  std::vector<double> xs, ys;
  for (int i = z - 1; i >= 0 && std::isfinite(v[i]) && v[i] < 0.15 * peak; --i) {
    if (v[i] > 0.01 * peak) {
      xs.push_back(i - z);
      ys.push_back(v[i] / peak);
    }
  }
  const int m = static_cast<int>(xs.size());
  if (m < 6) return std::nullopt;  // a step, or a ramp too short to extrapolate
  Eigen::MatrixXd a(m, 3);
  Eigen::VectorXd b(m);
  for (int i = 0; i < m; ++i) {
    a(i, 0) = 1.0;
    a(i, 1) = xs[static_cast<std::size_t>(i)];
    a(i, 2) = xs[static_cast<std::size_t>(i)] * xs[static_cast<std::size_t>(i)];
    b(i) = ys[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector3d q = a.colPivHouseholderQr().solve(b);
  // The root of q0 + q1 x + q2 x² nearest the ramp's end (x = 0), by Newton from the linear root.
  if (!(q(1) < 0.0)) return std::nullopt;
  double x = -q(0) / q(1);
  for (int it = 0; it < 30; ++it) {
    const double f = q(0) + q(1) * x + q(2) * x * x, df = q(1) + 2.0 * q(2) * x;
    if (!(std::abs(df) > 0.0)) break;
    x -= f / df;
  }
  const double span = -xs.back();
  if (!std::isfinite(x) || x < -span || x > 0.5 * span + 2.0) return std::nullopt;
  const double col = z + x;
  return lit_on_left ? col : (n - 1) - col;
}

}  // namespace photogonio::measure
