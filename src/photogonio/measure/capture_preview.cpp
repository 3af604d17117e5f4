#include "photogonio/measure/capture_preview.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "photogonio/core/csv.h"

namespace photogonio::measure {

namespace {

// Colours (RGB).
const cv::Scalar kSample(255, 150, 0);
const cv::Scalar kReference(0, 200, 255);
const cv::Scalar kColumns(60, 220, 60);
const cv::Scalar kMeasured(255, 255, 0);
const cv::Scalar kPredicted(255, 0, 255);
const cv::Scalar kText(235, 235, 235);

constexpr int kTitleHeight = 26;

// The image tone-mapped to 8-bit RGB: scaled by the 99.5th percentile of its samples, gamma 1/2.2.
cv::Mat tone_map(const imaging::Image& im) {
  std::vector<float> v(im.data.begin(), im.data.end());
  float top = 1.0f;
  if (!v.empty()) {
    const std::size_t k = static_cast<std::size_t>(0.995 * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    top = std::max(v[k], 1e-6f);
  }
  cv::Mat out(im.height, im.width, CV_8UC3);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const int ch = im.channels >= 3 ? c : 0;
        const double t = std::clamp(static_cast<double>(im.at(x, y, ch)) / top, 0.0, 1.0);
        out.at<cv::Vec3b>(y, x)[c] = static_cast<unsigned char>(std::lround(255.0 * std::pow(t, 1.0 / 2.2)));
      }
  return out;
}

void dashed_vertical(cv::Mat& m, int x, int y0, int y1, const cv::Scalar& colour) {
  for (int y = y0; y < y1; y += 8) cv::line(m, {x, y}, {x, std::min(y + 4, y1)}, colour, 1);
}

void text(cv::Mat& m, const std::string& s, cv::Point at, double scale = 0.45) {
  cv::putText(m, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, kText, 1, cv::LINE_AA);
}

std::string band_label(const RowBand& b) {
  return "[" + std::to_string(b.begin) + "," + std::to_string(b.end) + ")";
}

}  // namespace

imaging::Image capture_preview(const CaptureInitResult& r, const PreviewOptions& o) {
  std::vector<cv::Mat> panels;
  for (const auto& d : r.lights) {
    // The cylinder's columns and a margin of 3 % of them each side.
    // Source columns [first, end); the picture is binned by k.
    const int k = std::max(1, d.picture_bin);
    const int margin = std::max(4, (r.cylinder_end - r.cylinder_first) * 3 / 100);
    const int first = std::max(0, r.cylinder_first - margin);
    const int end = std::min(d.picture.width * k, std::max(r.cylinder_end + margin, first + k));
    const int binned_first = first / k;
    const int binned_end = std::min(d.picture.width, std::max(binned_first + 1, (end + k - 1) / k));
    imaging::Image im(binned_end - binned_first, d.picture.height, d.picture.channels);
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        for (int c = 0; c < im.channels; ++c) im.at(x, y, c) = d.picture.at(x + binned_first, y, c);
    const double sx = static_cast<double>(o.panel_width_px) / im.width;
    const double sy = std::max(sx, static_cast<double>(o.min_panel_height_px) / im.height);
    const int pw = std::max(1, static_cast<int>(std::lround(im.width * sx)));
    const int ph = std::max(1, static_cast<int>(std::lround(im.height * sy)));
    cv::Mat picture;
    cv::resize(tone_map(im), picture, {pw, ph}, 0, 0,
               sx < 1.0 && sy < 1.0 ? cv::INTER_AREA : cv::INTER_NEAREST);
    cv::Mat panel(ph + kTitleHeight, pw, CV_8UC3, cv::Scalar(30, 30, 30));
    picture.copyTo(panel(cv::Rect(0, kTitleHeight, pw, ph)));
    auto px = [&](double column) {
      return static_cast<int>(std::lround(((column + 0.5) / k - binned_first) * pw / im.width));
    };
    auto py = [&](double row) {
      return kTitleHeight + static_cast<int>(std::lround(row / k * ph / im.height));
    };
    // Strips: their first and end rows.
    for (const auto& [band, colour] :
         {std::pair{r.sample_rows, kSample}, std::pair{r.reference_rows, kReference}}) {
      cv::rectangle(panel, {0, py(band.begin)}, {pw - 1, std::max(py(band.begin), py(band.end) - 1)}, colour,
                    1);
    }
    // The columns written.
    const int x0 = px(r.column_begin - 0.5), x1 = px(r.column_end - 0.5);
    cv::line(panel, {x0, kTitleHeight}, {x0, kTitleHeight + ph - 1}, kColumns, 1);
    cv::line(panel, {x1, kTitleHeight}, {x1, kTitleHeight + ph - 1}, kColumns, 1);
    // Edges: predicted dashed over the whole height, measured solid over the reference strip
    // and a little beyond.
    const int ey0 = std::max(kTitleHeight, py(r.reference_rows.begin) - 12);
    const int ey1 = std::min(kTitleHeight + ph - 1, py(r.reference_rows.end) + 12);
    for (double p : {d.edges.silhouette_predicted, d.edges.terminator_predicted})
      if (std::isfinite(p)) dashed_vertical(panel, px(p), kTitleHeight, kTitleHeight + ph, kPredicted);
    for (double m : {d.edges.silhouette_measured, d.edges.terminator_measured})
      if (std::isfinite(m)) cv::line(panel, {px(m), ey0}, {px(m), ey1}, kMeasured, 2);
    text(panel,
         d.id + "   " + d.image.filename().string() + "   " + format_number(d.exposure_s) + " s   columns " +
             std::to_string(first) + "-" + std::to_string(end - 1) +
             (sy > sx * 1.05 ? "   (rows stretched x" + format_number(std::round(10.0 * sy / sx) / 10.0) + ")"
                             : ""),
         {6, 18});
    panels.push_back(panel);
  }
  // The legend.
  int width = 0;
  for (const auto& p : panels) width = std::max(width, p.cols);
  width = std::max(width, 760);
  cv::Mat legend(64, width, CV_8UC3, cv::Scalar(30, 30, 30));
  auto swatch = [&](int x, int y, const cv::Scalar& c, const std::string& s, bool dashed = false) {
    if (dashed)
      for (int k = 0; k < 24; k += 8) cv::line(legend, {x + k, y - 4}, {x + k + 4, y - 4}, c, 2);
    else
      cv::line(legend, {x, y - 4}, {x + 24, y - 4}, c, 2);
    text(legend, s, {x + 30, y});
  };
  swatch(6, 22, kSample, "sample rows " + band_label(r.sample_rows));
  swatch(250, 22, kReference, "reference rows " + band_label(r.reference_rows));
  swatch(520, 22, kColumns, "columns " + band_label({r.column_begin, r.column_end}));
  swatch(6, 48, kMeasured, "measured silhouette / terminator");
  swatch(400, 48, kPredicted, "predicted by the setup", true);

  int height = legend.rows;
  for (const auto& p : panels) height += p.rows + 4;
  cv::Mat sheet(height, width, CV_8UC3, cv::Scalar(10, 10, 10));
  int y = 0;
  for (const auto& p : panels) {
    p.copyTo(sheet(cv::Rect(0, y, p.cols, p.rows)));
    y += p.rows + 4;
  }
  legend.copyTo(sheet(cv::Rect(0, y, legend.cols, legend.rows)));

  imaging::Image out(sheet.cols, sheet.rows, 3);
  for (int yy = 0; yy < sheet.rows; ++yy)
    for (int x = 0; x < sheet.cols; ++x)
      for (int c = 0; c < 3; ++c) out.at(x, yy, c) = sheet.at<cv::Vec3b>(yy, x)[c];
  out.meta.linear = false;
  out.meta.channel_names = {"r", "g", "b"};
  return out;
}

}  // namespace photogonio::measure
