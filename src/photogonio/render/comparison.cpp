#include "photogonio/render/comparison.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "photogonio/colour/difference.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"

namespace photogonio::render {

DeltaEImage delta_e_image(const RenderImage& a, const RenderImage& b, const ColourTransform& t,
                          double white_level) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    throw ComputeError("delta_e_image: renders differ in size or channels");
  const auto la = to_lab(a, t, white_level), lb = to_lab(b, t, white_level);
  DeltaEImage d;
  d.width = a.width;
  d.height = a.height;
  d.delta_e.assign(la.size(), 0.0f);
  std::vector<double> values;
  for (std::size_t p = 0; p < la.size(); ++p) {
    if (!a.object[p] && !b.object[p]) continue;
    const double de = colour::delta_e_2000(la[p], lb[p]);
    d.delta_e[p] = static_cast<float>(de);
    values.push_back(de);
  }
  d.pixels = values.size();
  if (!values.empty()) {
    double sum = 0.0;
    for (double v : values) sum += v;
    d.mean = sum / static_cast<double>(values.size());
    std::sort(values.begin(), values.end());
    d.median = values[values.size() / 2];
    d.p95 = values[std::min(values.size() - 1,
                            static_cast<std::size_t>(0.95 * static_cast<double>(values.size())))];
    d.max = values.back();
  }
  return d;
}

std::vector<std::uint8_t> delta_e_colour(const DeltaEImage& d, double max_de) {
  cv::Mat grey(d.height, d.width, CV_8UC1);
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x)
      grey.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(std::lround(
          255.0 * std::clamp(d.delta_e[static_cast<std::size_t>(y) * d.width + x] / max_de, 0.0, 1.0)));
  cv::Mat bgr, rgb;
  cv::applyColorMap(grey, bgr, cv::COLORMAP_INFERNO);
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return {rgb.data, rgb.data + rgb.total() * 3};
}

ComparisonResult compare_renders(
    const std::vector<ComparisonEntry>& entries,
    const std::function<Scene(std::shared_ptr<const Reflectance>)>& make_scene_for,
    const RenderOptions& options) {
  if (entries.size() < 2)
    throw InputError("compare", 0, "", "a comparison needs the ground truth and at least one fit");
  ComparisonResult r;
  for (const auto& e : entries) {
    r.labels.push_back(e.label);
    r.renders.push_back(render(make_scene_for(e.material), options));
  }
  return r;
}

namespace {

cv::Mat as_mat(int w, int h, int channels, const std::vector<std::uint8_t>& rgb) {
  cv::Mat m(h, w, channels == 1 ? CV_8UC1 : CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat out;
  if (channels == 1)
    cv::cvtColor(m, out, cv::COLOR_GRAY2RGB);
  else
    out = m.clone();
  return out;
}

void label(cv::Mat& tile, const std::string& text) {
  const double scale = std::max(0.35, tile.cols / 420.0);
  const int thickness = std::max(1, static_cast<int>(scale * 1.5));
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
  const cv::Point origin{6, static_cast<int>(18 * scale + 4)};
  // A dark box under the text, so that it reads on a bright render or ΔE map.
  cv::rectangle(tile, {origin.x - 3, origin.y - size.height - 3},
                {origin.x + size.width + 3, origin.y + baseline + 1}, {0, 0, 0}, cv::FILLED);
  cv::putText(tile, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, {255, 255, 255}, thickness, cv::LINE_AA);
}

}  // namespace

nlohmann::json write_comparison(const std::filesystem::path& dir, const ComparisonResult& result,
                                const ColourTransform& colour, const DisplayOptions& display,
                                double white_level, double max_de, const nlohmann::json& metadata) {
  nlohmann::json summary = metadata;
  summary["white_level"] = white_level;
  summary["delta_e_colour_scale_max"] = max_de;
  summary["fits"] = nlohmann::json::array();
  std::vector<cv::Mat> top, bottom;
  const int k = colour.output_channels();
  const auto& truth = result.renders.front();
  for (std::size_t i = 0; i < result.renders.size(); ++i) {
    const auto& img = result.renders[i];
    nlohmann::json meta = metadata;
    meta["material"] = result.labels[i];
    write_render(dir / (result.labels[i] + ".png"), img, colour, display, meta);
    auto srgb = to_srgb8(to_output_space(img, colour), k, display.exposure, display.tone_map);
    cv::Mat tile = as_mat(img.width, img.height, k, srgb);
    label(tile, i == 0 ? result.labels[i] + " (truth)" : result.labels[i]);
    top.push_back(tile);
    if (i == 0) {
      bottom.push_back(cv::Mat::zeros(img.height, img.width, CV_8UC3));
      label(bottom.back(), "dE00 0.." + std::to_string(static_cast<int>(max_de)));
      continue;
    }
    const DeltaEImage d = delta_e_image(truth, img, colour, white_level);
    const auto de_rgb = delta_e_colour(d, max_de);
    write_text_atomic(dir / ("delta_e_" + result.labels[i] + ".png"),
                      encode_png(d.width, d.height, 3, de_rgb));
    cv::Mat de_tile = as_mat(d.width, d.height, 3, de_rgb);
    char text[64];
    std::snprintf(text, sizeof text, "mean dE00 %.2f", d.mean);
    label(de_tile, text);
    bottom.push_back(de_tile);
    summary["fits"].push_back({{"label", result.labels[i]},
                               {"delta_e00_mean", d.mean},
                               {"delta_e00_median", d.median},
                               {"delta_e00_p95", d.p95},
                               {"delta_e00_max", d.max},
                               {"pixels", d.pixels},
                               {"delta_e_image", "delta_e_" + result.labels[i] + ".png"}});
  }
  cv::Mat row1, row2, grid;
  cv::hconcat(top, row1);
  cv::hconcat(bottom, row2);
  cv::vconcat(row1, row2, grid);
  std::vector<std::uint8_t> bytes(grid.data, grid.data + grid.total() * 3);
  write_text_atomic(dir / "side_by_side.png", encode_png(grid.cols, grid.rows, 3, bytes));
  summary["colour"] = colour.to_json();
  summary["side_by_side"] = "side_by_side.png";
  write_json_atomic(dir / "comparison.json", summary);
  return summary;
}

}  // namespace photogonio::render
