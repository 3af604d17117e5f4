#include "photogonio/fit/pipeline.h"

#include <cmath>
#include <iostream>
#include <sstream>

#include <tbb/parallel_for.h>

#include "photogonio/colour/colour_matrix.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/measure/extract.h"
#include "photogonio/measure/manifest.h"

namespace photogonio::fit {

namespace fs = std::filesystem;

namespace {

std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

PipelineOutput fit_and_report(const measure::SampleTable& table,
                              const std::optional<colour::ColourMatrix>& matrix, const fs::path& dir,
                              const PipelineOptions& o, const nlohmann::json& input) {
  PipelineOutput out;
  std::vector<std::unique_ptr<FitResult>> results(o.models.size());
  std::vector<std::string> errors(o.models.size());
  tbb::parallel_for(std::size_t{0}, o.models.size(), [&](std::size_t i) {
    FitOptions fo;
    fo.model = o.models[i];
    fo.constraints = in_plane_constraints(fo.model);
    fo.cost = o.cost;
    fo.optimizer = o.optimizer;
    fo.train_lights = o.train_lights;
    fo.matrix = matrix;
    try {
      results[i] = std::make_unique<FitResult>(fit_samples(table, fo));
    } catch (const InputError& e) {
      errors[i] = e.what();
    }
  });
  for (std::size_t i = 0; i < o.models.size(); ++i)
    if (!errors[i].empty()) throw InputError("model '" + o.models[i] + "': " + errors[i]);

  std::vector<std::string> head{
      "model", "cost", "cost_value", "evaluations", "time_s", "delta_err_p_mean_pct", "err"};
  for (const auto& c : table.channels) head.push_back("delta_err_p_" + c + "_pct");
  for (const auto& x :
       {"test_delta_err_p_mean_pct", "de00_mean", "de00_max", "duv_mean", "chi2_per_dof", "ill_conditioned"})
    head.emplace_back(x);
  CsvWriter csv(head);
  csv.comment(
      "photogonio run: one row per fitted model; metrics on every usable sample (test: lights not trained "
      "on)");
  std::ostringstream md;
  md << "| model | cost (" << cost_name(o.cost) << ") | ΔErr_p mean % | Err | ";
  for (const auto& c : table.channels) md << "ΔErr_p " << c << " % | ";
  md << "ΔE00 mean | ΔE_u'v' mean | χ²/dof | evaluations | time s |\n|";
  for (std::size_t k = 0; k < 9 + table.channels.size(); ++k) md << "---|";
  md << "\n";
  for (std::size_t i = 0; i < o.models.size(); ++i) {
    const FitResult& r = *results[i];
    const fs::path name = "FIT_" + o.models[i] + ".json";
    write_json_atomic(dir / name, fit_result_json(r, {{"input", input}, {"provenance", o.provenance}}));
    out.fits.push_back(name);
    const auto& a = r.all;
    std::vector<std::string> row{o.models[i],
                                 cost_name(o.cost),
                                 format_number(r.cost_value),
                                 std::to_string(r.optimization.evaluations),
                                 num(r.time_s),
                                 num(a.delta_err_p_mean),
                                 num(a.err)};
    for (double v : a.delta_err_p) row.push_back(num(v));
    row.push_back(r.test.samples ? num(r.test.delta_err_p_mean) : "");
    row.push_back(a.colour ? num(a.colour->de00_mean) : "");
    row.push_back(a.colour ? num(a.colour->de00_max) : "");
    row.push_back(a.colour ? num(a.colour->duv_mean) : "");
    row.push_back(a.chi2_per_dof ? num(*a.chi2_per_dof) : "");
    row.push_back(r.ill_conditioned ? "1" : "0");
    csv.row(row);
    md << "| " << o.models[i] << " | " << num(r.cost_value) << " | " << num(a.delta_err_p_mean) << " | "
       << num(a.err) << " | ";
    for (double v : a.delta_err_p) md << num(v) << " | ";
    md << (a.colour ? num(a.colour->de00_mean) : "–") << " | " << (a.colour ? num(a.colour->duv_mean) : "–")
       << " | " << (a.chi2_per_dof ? num(*a.chi2_per_dof) : "–") << " | " << r.optimization.evaluations
       << " | " << num(r.time_s, 3) << " |\n";
    if (o.plots) {
      const auto plots = plot_fit(table, *r.model, dir, o.models[i], out.warnings);
      out.plots.insert(out.plots.end(), plots.begin(), plots.end());
    }
  }
  out.summary_csv = "summary.csv";
  out.summary_md = "summary.md";
  write_text_atomic(dir / out.summary_csv, csv.str());
  write_text_atomic(dir / out.summary_md,
                    "# Fits\n\nMetrics on every usable sample (docs/fit.md defines them).\n\n" + md.str());
  return out;
}

PipelineOutput run_pipeline(const fs::path& manifest_path, const fs::path& dir, const PipelineOptions& o) {
  const measure::Manifest manifest = measure::load_manifest(manifest_path);
  measure::ExtractOptions eo;
  eo.column_stride = o.column_stride;
  measure::ExtractSummary summary;
  const measure::SampleTable table = measure::extract(manifest, eo, &summary);
  std::optional<colour::ColourMatrix> matrix;
  if (manifest.camera)
    matrix = colour::fit_matrix_from_sensitivities(*manifest.camera, colour::Observer::cie1931_2deg);
  else
    matrix = matrix_from_table(table);
  const fs::path samples = "samples.csv";
  measure::write_sample_table(table, dir / samples);
  if (!o.quiet)
    std::cerr << "extracted " << summary.samples << " samples (" << summary.usable << " usable) from "
              << manifest_path.string() << "\n";
  PipelineOutput out =
      fit_and_report(table, matrix, dir, o,
                     {{"manifest", manifest_path.string()},
                      {"samples", samples.string()},
                      {"samples_provenance", table.metadata.value("provenance", nlohmann::json())}});
  out.samples_csv = samples;
  if (matrix) write_json_atomic(dir / "camera_to_xyz.json", colour::matrix_json(*matrix));
  return out;
}

}  // namespace photogonio::fit
