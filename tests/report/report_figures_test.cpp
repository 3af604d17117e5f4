// The report's figures are the run's: the ΔErr_p, ΔE00, ΔE_u'v' and χ²/dof it prints agree with
// summary.md to the digits printed, and its parameters with the FitResult JSONs.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "photogonio/fit/pipeline.h"
#include "photogonio/measure/sample_table.h"
#include "photogonio/report/report.h"
#include "report_fixture.h"
#include "support/test_support.h"

namespace photogonio::report {
namespace {

namespace fs = std::filesystem;

// The text of the report's fit table cell (model, metric).
std::string table_cell(const std::string& html, const std::string& model, const std::string& metric) {
  const auto row = html.find("<tr data-model=\"" + model + "\">");
  if (row == std::string::npos) return "<no row>";
  const auto end = html.find("</tr>", row);
  const std::string open = "data-metric=\"" + metric + "\">";
  const auto at = html.find(open, row);
  if (at == std::string::npos || at > end) return "<no cell>";
  const auto close = html.find("</td>", at);
  return html.substr(at + open.size(), close - at - open.size());
}

// summary.md's cells of a model's row ("| model | cost | ΔErr_p mean % | Err | per channel | ΔE00 |
// ΔE_u'v' | χ²/dof | evaluations | time |").
std::vector<std::string> summary_row(const std::string& md, const std::string& model) {
  std::istringstream in(md);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| " + model + " |", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream ls(line.substr(1));
    std::string c;
    while (std::getline(ls, c, '|')) {
      const auto a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : c.substr(a, b - a + 1));
    }
    return cells;
  }
  return {};
}

// The number printed after `<td>LABEL</td><td>` in the parameter table of `model`.
double printed_parameter(const std::string& html, const std::string& model, const std::string& label) {
  const auto h = html.find("<h3>" + model + "</h3>");
  if (h == std::string::npos) return NAN;
  const std::string key = "<td>" + label + "</td><td>";
  const auto at = html.find(key, h);
  if (at == std::string::npos) return NAN;
  return std::strtod(html.c_str() + at + key.size(), nullptr);
}

TEST(ReportFigures, AgreeWithSummaryMdAndTheFitJsonsThroughTheRunsColourMatrix) {
  const auto source = test::temp_dir("report-figures-source");
  testing::write_synthetic_run(source);
  const auto table = measure::read_sample_table(source / "samples.csv");
  const auto dir = test::temp_dir("report-figures-run");
  measure::write_sample_table(table, dir / "samples.csv");
  const auto matrix = testing::write_colour_calibration(dir);
  fit::PipelineOptions po;
  po.models = {"lambert", "ward"};
  po.optimizer.kind = fit::OptimizerKind::bobyqa;
  po.plots = false;
  po.quiet = true;
  fit::fit_and_report(table, matrix, dir, po, {{"samples", "samples.csv"}});
  ReportOptions ro;
  ro.render = false;
  write_report(dir, dir / "report.html", ro);
  const std::string html = test::read_text(dir / "report.html");
  const std::string md = test::read_text(dir / "summary.md");
  for (const std::string model : {"lambert", "ward"}) {
    const auto row = summary_row(md, model);
    ASSERT_EQ(row.size(), 4u + table.channel_count() + 5u) << model;
    EXPECT_EQ(table_cell(html, model, "delta_err_p_mean"), row[2]) << model;
    for (std::size_t c = 0; c < table.channel_count(); ++c)
      EXPECT_EQ(table_cell(html, model, "delta_err_p_" + table.channels[c]), row[4 + c]) << model;
    EXPECT_EQ(table_cell(html, model, "de00_mean"), row[4 + table.channel_count()]) << model;
    EXPECT_EQ(table_cell(html, model, "duv_mean"), row[5 + table.channel_count()]) << model;
    EXPECT_EQ(table_cell(html, model, "chi2_per_dof"), row[6 + table.channel_count()]) << model;
    // The FitResult JSON: every parameter's value to the 4 significant digits printed.
    const auto fit = test::read_json(dir / ("FIT_" + model + ".json"));
    for (const auto& p : fit.at("parameters")) {
      if (p.at("status") != "free") continue;
      const double value = p.at("value").get<double>();
      const double shown = printed_parameter(html, model, p.at("label").get<std::string>());
      EXPECT_NEAR(shown, value, 5e-4 * std::abs(value)) << model << " " << p.at("label");
    }
    const auto& all = fit.at("all").at("metrics");
    EXPECT_NEAR(std::stod(table_cell(html, model, "duv_mean")), all.at("delta_uv").at("mean").get<double>(),
                5e-4 * all.at("delta_uv").at("mean").get<double>());
    EXPECT_NEAR(std::stod(table_cell(html, model, "delta_err_p_mean")),
                all.at("delta_err_p_mean_pct").get<double>(),
                5e-4 * all.at("delta_err_p_mean_pct").get<double>());
  }
  // The figures are those of the run's M̂: they change when the page takes the channels as sRGB.
  fs::remove(dir / "camera_to_xyz.json");
  write_report(dir, dir / "srgb.html", ro);
  const std::string srgb = test::read_text(dir / "srgb.html");
  EXPECT_NE(table_cell(srgb, "ward", "duv_mean"), table_cell(html, "ward", "duv_mean"));
  EXPECT_NE(srgb.find("linear sRGB"), std::string::npos);
}

}  // namespace
}  // namespace photogonio::report
