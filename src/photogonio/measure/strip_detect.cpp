#include "photogonio/measure/strip_detect.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "photogonio/core/error.h"
#include "photogonio/core/statistics.h"

namespace photogonio::measure {

namespace {

// The channels' mean at (x, y).
double grey(const imaging::Image& im, int x, int y) {
  double s = 0.0;
  for (int c = 0; c < im.channels; ++c) s += im.at(x, y, c);
  return s / im.channels;
}

}  // namespace

DetectedBands detect_bands(const imaging::Image& image, int column_begin, int column_end,
                           const StripDetectOptions& options) {
  column_begin = std::max(column_begin, 0);
  column_end = std::min(column_end, image.width);
  if (column_end - column_begin < 3)
    throw InputError(
        image.meta.source, 0, "",
        "no columns to find the strips in (the setup's cylinder covers none of the image's columns)");
  const int h = image.height;
  DetectedBands out;
  out.row_signal.resize(static_cast<std::size_t>(h));
  std::vector<double> values(static_cast<std::size_t>(column_end - column_begin));
  std::vector<double> prev(values.size()), cur(values.size());
  for (int y = 0; y < h; ++y) {
    for (int x = column_begin; x < column_end; ++x)
      cur[static_cast<std::size_t>(x - column_begin)] = grey(image, x, y);
    out.row_signal[static_cast<std::size_t>(y)] = upper_median(cur);
    if (y > 0) {
      // Relative steps of the columns where either row holds a signal above the noise floor.
      std::vector<double> steps;
      steps.reserve(cur.size());
      for (std::size_t k = 0; k < cur.size(); ++k) {
        const double m = std::max(prev[k], cur[k]);
        if (m > 1e-6) steps.push_back(std::abs(cur[k] - prev[k]) / m);
      }
      out.edge_step.push_back(steps.size() < 3 ? 0.0 : upper_median(steps));
    }
    std::swap(prev, cur);
  }
  out.edge_threshold =
      std::max(options.min_edge_step,
               options.noise_factor * (out.edge_step.empty() ? 0.0 : upper_median(out.edge_step)));
  auto edge = [&](int boundary) {
    return out.edge_step[static_cast<std::size_t>(boundary)] > out.edge_threshold;
  };
  // A row is inside a band when neither boundary next to it is an edge.
  std::vector<RowBand> runs;
  int start = -1;
  for (int y = 0; y <= h; ++y) {
    const bool inside = y < h && (y == 0 || !edge(y - 1)) && (y == h - 1 || !edge(y));
    if (inside && start < 0) start = y;
    if (!inside && start >= 0) {
      if (y - start >= options.min_band_rows) runs.push_back({start, y});
      start = -1;
    }
  }
  double brightest = 0.0;
  std::vector<double> band_signal;
  for (const auto& r : runs) {
    std::vector<double> s(out.row_signal.begin() + r.begin, out.row_signal.begin() + r.end);
    band_signal.push_back(s.empty() ? 0.0 : upper_median(s));
    brightest = std::max(brightest, band_signal.back());
  }
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (band_signal[i] > options.min_band_signal_fraction * brightest && band_signal[i] > 0.0)
      out.bands.push_back(runs[i]);
  return out;
}

std::pair<RowBand, RowBand> bands_nearest(const DetectedBands& found, double centre_row,
                                          const std::string& source) {
  if (found.bands.size() < 2)
    throw InputError(
        source, 0, "",
        "found " + std::to_string(found.bands.size()) +
            " uniform band(s) of rows, not the two strips (sample and reference white) the capture "
            "needs: are both strips in the picture, lit, and apart by a visible edge?");
  auto distance = [&](const RowBand& b) {
    const double first = b.begin, last = b.end - 1;
    if (centre_row >= first && centre_row <= last) return 0.0;
    return std::min(std::abs(centre_row - first), std::abs(centre_row - last));
  };
  std::vector<RowBand> sorted = found.bands;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [&](const RowBand& a, const RowBand& b) { return distance(a) < distance(b); });
  RowBand a = sorted[0], b = sorted[1];
  if (b.begin < a.begin) std::swap(a, b);
  return {a, b};
}

RowBand strip_rows(const RowBand& band, double centre_row, const StripDetectOptions& options,
                   const std::string& source) {
  const int margin =
      std::clamp(static_cast<int>(std::lround(options.margin_fraction * band.count())),
                 options.min_margin_rows, std::max(options.min_margin_rows, options.max_margin_rows));
  RowBand inner{band.begin + margin, band.end - margin};
  if (inner.count() < 1)
    throw InputError(source, 0, "",
                     "the band of rows [" + std::to_string(band.begin) + ", " + std::to_string(band.end) +
                         ") is too narrow to take a strip inside it " + std::to_string(margin) +
                         " rows from its edges");
  const int n = std::min(options.max_strip_rows, inner.count());
  if (centre_row < inner.begin) return {inner.begin, inner.begin + n};
  if (centre_row >= inner.end) return {inner.end - n, inner.end};
  int begin = static_cast<int>(std::lround(centre_row - 0.5 * (n - 1)));
  begin = std::clamp(begin, inner.begin, inner.end - n);
  return {begin, begin + n};
}

RowBand band_intersection(const RowBand& a, const RowBand& b) {
  return {std::max(a.begin, b.begin), std::min(a.end, b.end)};
}

}  // namespace photogonio::measure
